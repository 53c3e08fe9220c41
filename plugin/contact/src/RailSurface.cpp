#include "railwear/contact/RailSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railwear {
namespace {
constexpr double kSampleSpacing = 0.05e-3;
constexpr double kGridStep = 0.025e-3;
}  // namespace

RailSurface::RailSurface(Profile profile, const RailMounting& mounting)
    : profile_(std::move(profile)), mounting_(mounting) {
    const int n = static_cast<int>(std::ceil(profile_.length() / kSampleSpacing)) + 1;
    samples_.resize(n);
    double yMin = std::numeric_limits<double>::max(), yMax = -yMin;
    for (int i = 0; i < n; ++i) {
        const double s = profile_.length() * i / (n - 1);
        const Eigen::Vector2d p = mounting_.toSide(profile_.position(s));
        samples_[i] = {p.x(), p.y(), s};
        yMin = std::min(yMin, p.x());
        yMax = std::max(yMax, p.x());
    }
    // Upper envelope on a uniform lateral grid: each segment raises the nodes it spans.
    y0_ = yMin;
    inverseStep_ = 1.0 / kGridStep;
    // At least two nodes, so that every look-up has a node on either side (a rail narrower than
    // one grid step ends in a NaN node).
    const auto nodes = std::max<std::size_t>(2, static_cast<std::size_t>(std::floor((yMax - yMin) / kGridStep)) + 1);
    heights_.assign(nodes, std::numeric_limits<double>::quiet_NaN());
    arcs_.assign(nodes, 0.0);
    for (int i = 0; i + 1 < n; ++i) {
        const Sample &a = samples_[i], &b = samples_[i + 1];
        const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
        const auto k0 = static_cast<std::size_t>(std::ceil((lo - y0_) * inverseStep_));
        const auto k1 = std::min(nodes - 1, static_cast<std::size_t>(std::floor((hi - y0_) * inverseStep_)));
        for (std::size_t k = k0; k <= k1; ++k) {
            const double y = y0_ + k * kGridStep;
            const double f = hi > lo ? (y - a.y) / (b.y - a.y) : 0.0;
            const double z = a.z + f * (b.z - a.z);
            if (!(heights_[k] >= z)) {  // also replaces NaN
                heights_[k] = z;
                arcs_[k] = a.s + f * (b.s - a.s);
            }
        }
    }
}

}  // namespace railwear
