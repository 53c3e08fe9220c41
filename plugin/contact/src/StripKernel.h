#pragma once
// The strip integral of Kik-Piotrowski's D3 (internal header):
//   F(u) = ∫_0^u j(t) dt,  j(t) = 2√(1 + t²)(K(k) − E(k)),  k² = 1/(1 + t²),
// where a·j(Y/a) = ∫_{−a}^{a} √(a² − x²)/√(x² + Y²) dx, so that the integral over a strip of
// half-length a between lateral offsets Y1 < Y2 from the reference point is a²·(F(Y2/a) − F(Y1/a)).
// F is odd; j has a logarithmic singularity at 0 and decays like π/(2t).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace railwear::detail {

/// F(u) from a table on a uniform grid of s = u/(1 + u) ∈ [0, 1): fine where F bends, covering
/// u < 8191, with the singular start and the logarithmic tail analytic. The evaluation is
/// inline: Kik-Piotrowski calls it twice per strip, as F(y/a) for an offset y and a half-length
/// a, whose s = |y|/(a + |y|) takes one division.
class StripKernel {
public:
    static constexpr int kNodes = 8192;
    StripKernel();

    /// F(y/a), a > 0.
    double operator()(double y, double a) const {
        const double magnitude = std::abs(y);
        return std::copysign(positive(magnitude, a), y);
    }

private:
    // Below this argument F(u) = 2u·ln(4/u) to within u³·ln(1/u) (from K ≈ ln(4/k′), E ≈ 1).
    static constexpr double kSmall = 1e-3;
    static double smallF(double u) { return u > 0.0 ? 2.0 * u * std::log(4.0 / u) : 0.0; }

    // F(y/a) for y ≥ 0.
    double positive(double y, double a) const {
        if (y <= kSmall * a) return smallF(y / a);
        if (y >= lastU_ * a) return values_.back() + 0.5 * std::numbers::pi * std::log(y / (lastU_ * a));
        const double position = y / (a + y) * kNodes;
        // u just below lastU_ can round to the last node: interpolate in the last cell then.
        const int i = std::min(static_cast<int>(position), kNodes - 2);
        const double f = position - i;
        return values_[i] + f * (values_[i + 1] - values_[i]);
    }

    std::vector<double> values_;
    double lastU_ = 0.0;
};

/// The table, built on first use (thread-safe static initialisation).
const StripKernel& stripKernel();

}  // namespace railwear::detail
