#include "railwear/contact/UntabledWear.h"

#include <algorithm>
#include <cmath>

#include "railwear/contact/Error.h"

namespace railwear {

UntabledWear::UntabledWear(const Profile& tabled, const Profile& current, double step) {
    if (!(step > 0.0)) throw Error("untabled wear: the sample step must be positive");
    const int n = std::max(2, static_cast<int>(std::ceil(tabled.length() / step)) + 1);
    const double h = tabled.length() / (n - 1);
    inverseStep_ = 1.0 / h;
    depth_.resize(n);
    radial_.resize(n);
    // The worn profile is re-parametrised along its own arc, which stretches by micrometres:
    // the foot of the normal is found by Newton's method from the proportional arc.
    const double stretch = current.length() / tabled.length();
    for (int i = 0; i < n; ++i) {
        const double s = i * h;
        const Eigen::Vector2d p = tabled.position(s), t = tabled.tangent(s), normal = tabled.normal(s);
        double u = s * stretch;
        for (int iteration = 0; iteration < 8; ++iteration) {
            const double du = (current.position(u) - p).dot(t) / current.tangent(u).dot(t);
            u = std::clamp(u - du, 0.0, current.length());
            if (std::abs(du) < 1e-9) break;  // the depth moves by du times its slope: nothing
        }
        depth_[i] = -(current.position(u) - p).dot(normal);
        radial_[i] = -depth_[i] * normal.y();
    }
}

}  // namespace railwear
