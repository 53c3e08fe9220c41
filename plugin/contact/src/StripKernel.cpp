#include "StripKernel.h"

#include <algorithm>
#include <array>

#include "railwear/contact/EllipticIntegrals.h"

namespace railwear::detail {
namespace {

double integrand(double t) {
    const double k = 1.0 / std::sqrt(1.0 + t * t);
    const auto [K, E] = completeEllipticIntegrals(k);
    return 2.0 * std::sqrt(1.0 + t * t) * (K - E);
}

}  // namespace

StripKernel::StripKernel() : values_(kNodes) {
    // 8-point Gauss-Legendre on each cell; the singular start [0, kSmall] analytically.
    static constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290,
                                             0.7966664774136267, 0.9602898564975363};
    static constexpr std::array<double, 4> w{0.3626837833783620, 0.3137066458778873,
                                             0.2223810344533745, 0.1012285362903763};
    double previous = 0.0, total = 0.0;
    for (int i = 0; i < kNodes; ++i) {
        const double s = static_cast<double>(i) / kNodes;
        const double u = s / (1.0 - s);
        if (u <= kSmall) {
            values_[i] = smallF(u);
            previous = u;
            total = values_[i];
            continue;
        }
        const double lo = std::max(previous, kSmall);
        if (previous < kSmall) total = smallF(kSmall);
        const double mid = 0.5 * (lo + u), half = 0.5 * (u - lo);
        double sum = 0.0;
        for (int q = 0; q < 4; ++q)
            sum += w[q] * (integrand(mid - half * x[q]) + integrand(mid + half * x[q]));
        total += half * sum;
        values_[i] = total;
        previous = u;
    }
    lastU_ = previous;
}

const StripKernel& stripKernel() {
    static const StripKernel table;
    return table;
}

}  // namespace railwear::detail
