#include "railwear/contact/WheelSurface.h"

#include <cmath>

namespace railwear {

WheelSurface::WheelSurface(Profile profile, const WheelMounting& mounting, double spacing)
    : profile_(std::move(profile)), mounting_(mounting) {
    const int n = static_cast<int>(std::ceil(profile_.length() / spacing)) + 1;
    samples_.resize(n);
    arcs_.resize(n);
    for (int i = 0; i < n; ++i) {
        const double s = profile_.length() * i / (n - 1);
        const Eigen::Vector2d p = profile_.position(s), t = profile_.tangent(s);
        samples_[i] = {mounting_.axialOffset + p.x(), mounting_.radiusAtZero - p.y(), t.x(), t.y()};
        arcs_[i] = s;
    }
}

}  // namespace railwear
