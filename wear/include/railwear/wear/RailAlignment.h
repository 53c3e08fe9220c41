#pragma once
/// @file
/// Aligning a measured rail profile to its reference (new) profile before W1–W4 are taken.
/// A measured profile comes in its instrument's coordinates: the gauge's origin and tilt differ
/// from the reference's by a small rotation and a shift, and W1–W4 (ControlParameters.h) of the
/// raw profile would read that as wear. Wear is measured after the parts of the head that wheels
/// do not touch coincide: by default the field-side shoulder, face and underside of the head,
/// lateral y ≥ 28 mm (profile coordinates: upright, head axis at y = 0, gauge side at negative
/// y; metres), which on 60E1 and R65 constrain height, lateral position and tilt together. A rail
/// worn there (a field-side lip on the low rail of a curve) needs another window.
///
/// The fit is point-to-line ICP: the reference's points in the window are matched with their
/// nearest points on the moved measured profile (a polyline), and the rotation about the
/// window's centroid and the shift that minimise the squared normal distances are solved, until
/// they no longer change.

#include "railwear/contact/Profile.h"

namespace railwear {

struct RailAlignmentOptions {
    double windowFrom = 28e-3;  ///< the reference's points at lateral y ≥ this take part [m]
    /// Window points further than this from the measured profile are left out of a step
    /// (a gap in the measurement) [m]; the fit fails if fewer than half remain.
    double reach = 1e-3;
};

/// The rigid motion that puts the measured profile onto the reference: a point p of the measured
/// profile goes to R(rotation)·p + shift.
struct RailAlignment {
    double rotation = 0.0;                           ///< [rad], positive anticlockwise in (y, z)
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();  ///< [m]
    double rms = 0.0;   ///< normal distance left in the window [m]
    int points = 0;     ///< window points used
};

/// @throws Error if the measured profile does not cover the window
RailAlignment alignRail(const Profile& measured, const Profile& reference, const RailAlignmentOptions& options = {});

/// The rail `profile` moved by `alignment` (same kind and name).
Profile aligned(const Profile& profile, const RailAlignment& alignment);

}  // namespace railwear
