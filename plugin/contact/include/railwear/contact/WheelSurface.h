#pragma once
/// @file
/// A wheel profile mounted on its axle (WheelsetGeometry.h), sampled along the arc with the
/// quantities the contact-locus computation needs at every sample.

#include <vector>

#include "railwear/contact/WheelsetGeometry.h"

namespace railwear {

class WheelSurface {
public:
    /// Four values, so that the locus loop's vectoriser can take the array apart (a group of
    /// accesses whose size is a power of 2); the arcs are a separate array.
    struct Sample {
        double axial;    ///< a: distance from the wheelset centre along the axle [m]
        double radius;   ///< r [m]
        double ty, tz;   ///< unit profile tangent (dy/ds, dz/ds)
    };

    WheelSurface(Profile profile, const WheelMounting& mounting, double spacing);

    const Profile& profile() const { return profile_; }
    const WheelMounting& mounting() const { return mounting_; }
    const std::vector<Sample>& samples() const { return samples_; }
    /// Arc coordinate of each sample [m].
    const std::vector<double>& arcs() const { return arcs_; }
    double radiusAt(double s) const { return mounting_.radiusAtZero - profile_.position(s).y(); }

private:
    Profile profile_;
    WheelMounting mounting_;
    std::vector<Sample> samples_;
    std::vector<double> arcs_;
};

}  // namespace railwear
