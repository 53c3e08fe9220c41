#pragma once
/// @file
/// A rail profile mounted in its side frame (WheelsetGeometry.h), sampled once so that the
/// surface height at any lateral position is a table lookup.

#include <algorithm>
#include <limits>
#include <vector>

#include "railwear/contact/WheelsetGeometry.h"

namespace railwear {

class RailSurface {
public:
    struct Sample {
        double y, z, s;  ///< side-frame position and arc coordinate on the profile [m]
    };

    RailSurface(Profile profile, const RailMounting& mounting);

    const Profile& profile() const { return profile_; }
    const RailMounting& mounting() const { return mounting_; }
    /// Points along the whole profile in the side frame, 0.05 mm apart.
    const std::vector<Sample>& samples() const { return samples_; }

    /// Height z of the top surface (the highest profile point) at side-frame lateral y and
    /// the arc coordinate there. Returns false where the rail has no surface.
    bool surfaceAt(double y, double& z, double& s) const {
        z = heightGrid().at(heights_.data(), y);
        if (!(z == z)) return false;  // NaN: outside, or a position the profile does not cover
        const double u = (y - y0_) * inverseStep_;
        const int k = static_cast<int>(u);
        s = arcs_[k] + (u - k) * (arcs_[k + 1] - arcs_[k]);
        return true;
    }
    /// The grid of the surface heights as plain values, for loops over wheel samples: they take
    /// the heights as a separate restrict pointer (heights()), so that their stores are known not
    /// to alias them, and the branch-free look-up lets them vectorise. Always two nodes or more.
    struct HeightGrid {
        double y0;           ///< lateral position of node 0 [m]
        double inverseStep;  ///< nodes per metre [1/m]
        double end;          ///< the last node's index
        /// The height at y as surfaceAt gives it, NaN where the rail has no surface.
        double at(const double* __restrict heights, double y) const {
            const double u = (y - y0) * inverseStep;
            const double v = std::min(u > 0.0 ? u : 0.0, end);  // NaN → 0
            const int k = std::min(static_cast<int>(v), static_cast<int>(end) - 1);
            const double z = heights[k] + (v - k) * (heights[k + 1] - heights[k]);
            return u >= 0.0 && u < end ? z : std::numeric_limits<double>::quiet_NaN();
        }
    };
    /// The grid of heights() (see HeightGrid).
    HeightGrid heightGrid() const { return {y0_, inverseStep_, static_cast<double>(heights_.size() - 1)}; }
    /// The surface height at each grid node, NaN where the rail has none [m].
    const double* heights() const { return heights_.data(); }
    /// Unit tangent of the profile at arc s, in the side frame.
    Eigen::Vector2d tangent(double s) const { return mounting_.rotate(profile_.tangent(s)); }
    double lateralMin() const { return y0_; }
    double lateralMax() const { return y0_ + (heights_.size() - 1) / inverseStep_; }

private:
    Profile profile_;
    RailMounting mounting_;
    std::vector<Sample> samples_;
    double y0_ = 0.0, inverseStep_ = 1.0;
    std::vector<double> heights_, arcs_;
};

}  // namespace railwear
