#include "railwear/wear/WearDistribution.h"

#include <Eigen/Dense>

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

// Fine sampling step for the integral of the cut spline, per knot interval.
constexpr int kIntegrationSteps = 64;

}  // namespace

WearDistribution::WearDistribution(const WearHistogram& h, double knotSpacing)
    : arcLength_(h.arcLength()), knot_(knotSpacing > 0.0 ? knotSpacing : 4.0 * h.width()),
      total_(h.total()) {
    if (knot_ < h.width()) throw Error("B-spline knots must be at least one bin width apart", "", 0, "smoothing");
    const int intervals = static_cast<int>(std::ceil(arcLength_ / knot_));
    const int n = intervals + 3;  // basis functions: interval i is spanned by i … i+3
    coefficients_.assign(static_cast<std::size_t>(n), 0.0);
    if (total_ == 0.0) return;

    // Least squares on the bins' densities (the basis sums to one, so the fit keeps the sum of
    // the densities; the cut and the scale below make the integral exact).
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (std::size_t b = 0; b < h.bins(); ++b) {
        const double x = h.centre(b) / knot_;
        const int i = std::min(static_cast<int>(x), intervals - 1);
        double w[4];
        basis(x - i, w);
        const double d = h.volumes()[b] / h.width();
        for (int r = 0; r < 4; ++r) {
            rhs(i + r) += w[r] * d;
            for (int c = 0; c < 4; ++c) normal(i + r, i + c) += w[r] * w[c];
        }
    }
    // A faint ridge keeps functions without data (beyond the profile's ends) at zero.
    normal.diagonal().array() += 1e-9 * normal.diagonal().maxCoeff();
    const Eigen::VectorXd c = normal.ldlt().solve(rhs);
    for (int k = 0; k < n; ++k) coefficients_[static_cast<std::size_t>(k)] = c(k);

    // The fit rings faintly (1e-5 of the peak) where nothing was booked, most near the profile's
    // ends; scaled up over thousands of steps that moves surfaces no wheel or rail touched, and
    // tips a vertical flange back over. Wear is kept where the spline reaches from booked bins:
    // two knot intervals on either side of each.
    reached_.assign(static_cast<std::size_t>(intervals), false);
    for (std::size_t b = 0; b < h.bins(); ++b) {
        if (h.volumes()[b] == 0.0) continue;
        const int i = std::min(static_cast<int>(h.centre(b) / knot_), intervals - 1);
        for (int k = std::max(0, i - 2); k <= std::min(intervals - 1, i + 2); ++k) reached_[static_cast<std::size_t>(k)] = true;
    }
    double integral = 0.0;
    const int steps = intervals * kIntegrationSteps;
    const double step = arcLength_ / steps;
    for (int i = 0; i < steps; ++i) integral += cut((i + 0.5) * step) * step;
    scale_ = integral > 0.0 ? total_ / integral : 0.0;
}

double WearDistribution::cut(double s) const {
    const int intervals = static_cast<int>(reached_.size());
    const int i = std::clamp(static_cast<int>(s / knot_), 0, intervals - 1);
    return reached_[static_cast<std::size_t>(i)] ? std::max(0.0, spline(s)) : 0.0;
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
    return scale_ * cut(s);
}

}  // namespace railwear
