#include "railwear/wear/WearDistribution.h"

#include <algorithm>
#include <cmath>

#include "railwear/contact/Error.h"

namespace railwear {
namespace {

// Uniform cubic B-spline basis: the four weights of the functions that are non-zero at
// fraction u ∈ [0, 1) of a knot interval.
void basis(double u, double w[4]) {
    const double v = 1.0 - u;
    w[0] = v * v * v / 6.0;
    w[1] = (3.0 * u * u * u - 6.0 * u * u + 4.0) / 6.0;
    w[2] = (-3.0 * u * u * u + 3.0 * u * u + 3.0 * u + 1.0) / 6.0;
    w[3] = u * u * u / 6.0;
}

// Fine sampling step for the integral of the spline, per knot interval.
constexpr int kIntegrationSteps = 64;

}  // namespace

WearDistribution::WearDistribution(const WearHistogram& h, double knotSpacing)
    : arcLength_(h.arcLength()), knot_(knotSpacing > 0.0 ? knotSpacing : 2.0 * h.width()),
      total_(h.total()) {
    if (knot_ < h.width()) throw Error("B-spline knots must be at least one bin width apart", "", 0, "smoothing");
    const int intervals = static_cast<int>(std::ceil(arcLength_ / knot_));
    const int n = intervals + 3;  // basis functions: interval i is spanned by i … i+3
    coefficients_.assign(static_cast<std::size_t>(n), 0.0);
    if (total_ == 0.0) return;

    // Schoenberg's variation-diminishing approximation: each coefficient is the bins' density
    // averaged with its basis function as the weight. Unlike a least-squares fit it cannot ring:
    // it is never negative, zero wherever no booked bin is in reach (a cubic's four intervals),
    // and it does not carve a step where a fit's undershoot would be cut to zero (a narrow
    // flange band, fitted and cut at every step, grew a cliff that tipped over after 870
    // steps of the full sample).
    std::vector<double> weights(static_cast<std::size_t>(n), 0.0);
    for (std::size_t b = 0; b < h.bins(); ++b) {
        const double x = h.centre(b) / knot_;
        const int i = std::min(static_cast<int>(x), intervals - 1);
        double w[4];
        basis(x - i, w);
        const double d = h.volumes()[b] / h.width();
        for (int r = 0; r < 4; ++r) {
            coefficients_[static_cast<std::size_t>(i + r)] += w[r] * d;
            weights[static_cast<std::size_t>(i + r)] += w[r];
        }
    }
    for (int k = 0; k < n; ++k)
        if (weights[static_cast<std::size_t>(k)] > 0.0) coefficients_[static_cast<std::size_t>(k)] /= weights[static_cast<std::size_t>(k)];

    // The averages keep the volume to the bins' discretisation; the scale makes it exact.
    double integral = 0.0;
    const int steps = intervals * kIntegrationSteps;
    const double step = arcLength_ / steps;
    for (int i = 0; i < steps; ++i) integral += spline((i + 0.5) * step) * step;
    scale_ = integral > 0.0 ? total_ / integral : 0.0;
}

double WearDistribution::spline(double s) const {
    const int intervals = static_cast<int>(coefficients_.size()) - 3;
    const double x = s / knot_;
    const int i = std::clamp(static_cast<int>(x), 0, intervals - 1);
    double w[4];
    basis(x - i, w);
    double f = 0.0;
    for (int r = 0; r < 4; ++r) f += w[r] * coefficients_[static_cast<std::size_t>(i + r)];
    return f;
}

double WearDistribution::density(double s) const {
    if (s < 0.0 || s > arcLength_ || scale_ == 0.0) return 0.0;
    return scale_ * spline(s);
}

}  // namespace railwear
