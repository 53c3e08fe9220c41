#pragma once
/// @file
/// The wear depth of a worn profile, measured as the profile update applies it (ProfileWear.h):
/// along the reference profile's outward normal. At a reference point p(s) with normal n(s), the
/// depth is (p − q)·n where q is the worn profile's point on the normal line through p. Along a
/// near-vertical flange or gauge face this differs from comparing heights at equal lateral
/// position, which misses most of the face's wear.

#include <optional>
#include <vector>

#include "railwear/contact/Profile.h"

namespace railwear {

struct DepthSample {
    double arc = 0.0;    ///< on the reference profile [m]
    double depth = 0.0;  ///< [m], positive where material was removed
};

/// The depth every `spacing` of the reference's arc, from its first point to its last. Points
/// where the worn profile does not cross the normal line within 15 mm of the reference are left
/// out (the worn profile ends before it, or the wear there is comparable to the radius of
/// curvature).
std::vector<DepthSample> wearDepth(const Profile& reference, const Profile& worn, double spacing = 0.5e-3);

}  // namespace railwear
