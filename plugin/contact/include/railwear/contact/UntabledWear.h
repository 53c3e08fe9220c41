#pragma once
/// @file
/// The wear of a wheel since its contact table was built, for the table to carry to first
/// order instead of being rebuilt.
///
/// A worn wheel's surface has moved into its material by a depth d(s) along the tabled
/// profile's outward normal (s the tabled profile's arc coordinate). To first order in d the
/// contact points and rigid poses stay those of the table, while the normal separation at each
/// point of a separation function grows by d and the rolling radius there shrinks by d·(−n_z)
/// (n the outward normal; the radius is r₀ − z, WheelSurface.h). A table look-up hands the
/// wheel's UntabledWear to the separation views of its points (SeparationView), which apply it
/// where they are sampled: the normal contact finds its patch where the worn surfaces
/// interpenetrate most and turns the patch frame to the rail's normal there (KikPiotrowski.h),
/// which carries the depth's slope too. A basin that the wear opens between tabled points, and
/// the wear's effect on the rigid pose beyond the first-order penetration, wait for a rebuild.

#include <algorithm>
#include <utility>
#include <vector>

#include "railwear/contact/Profile.h"

namespace railwear {

class UntabledWear {
public:
    UntabledWear() = default;
    /// The wear that turned `tabled` into `current` (the same wheel, worn): at every `step` [m]
    /// of tabled's arc, the distance from its point along its inward normal to `current`.
    UntabledWear(const Profile& tabled, const Profile& current, double step = 0.5e-3);

    bool empty() const { return depth_.empty(); }

    /// Depth d [m] and the decrease of the rolling radius [m] at tabled arc s, linearly
    /// interpolated (clamped to the profile).
    std::pair<double, double> at(double s) const {
        const double u = std::clamp(s * inverseStep_, 0.0, depth_.size() - 1.0);
        const std::size_t k = std::min(static_cast<std::size_t>(u), depth_.size() - 2);
        const double f = u - k;
        return {depth_[k] + f * (depth_[k + 1] - depth_[k]), radial_[k] + f * (radial_[k + 1] - radial_[k])};
    }

private:
    double inverseStep_ = 0.0;
    std::vector<double> depth_, radial_;
};

}  // namespace railwear
