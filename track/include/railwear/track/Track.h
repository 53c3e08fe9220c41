#pragma once
/// @file
/// A track section as a vehicle sees it: the centre line (TrackLayout), the rails laid along it
/// (profiles, inclination, gauge, friction), their irregularities and the track model (rigid or
/// inertial rails). Conventions of TrackLayout.h and WheelsetGeometry.h; SI units.

#include <array>
#include <optional>

#include "railwear/contact/Profile.h"
#include "railwear/contact/WheelRailContact.h"
#include "railwear/contact/WheelsetGeometry.h"
#include "railwear/track/Irregularities.h"
#include "railwear/track/TrackLayout.h"

namespace railwear {

/// The rails of a section: left and right may differ (e.g. a worn high rail in a curve).
struct Rails {
    Profile left, right;
    TrackGauge gauge;                      ///< gauge, its measuring depth, rail inclination
    std::array<RailFriction, 2> friction;  ///< left, right: head and gauge side

    const Profile& profile(Side side) const { return side == Side::Left ? left : right; }
    const RailFriction& frictionOf(Side side) const { return friction[static_cast<int>(side)]; }
    /// Whether `other` lays the same rail profiles at the same gauge and inclination: what a
    /// contact table depends on (friction does not enter it).
    bool laysSameAs(const Rails& other) const {
        return left.points() == other.left.points() && right.points() == other.right.points() && gauge == other.gauge;
    }
};

/// The reference manual's "Inertial rail": under each wheelset, each rail is a body that moves
/// with the wheelset along the track and has lateral, vertical and roll freedom relative to the
/// track frame, held by springs and dampers to ground. The default values are ASSUMED: an
/// effective mass of rail and sleeper share per wheel, with the receptance of ballasted track
/// (about 100 Hz vertically, 60 Hz laterally); replace them by the track's own data.
struct InertialRailParameters {
    double mass = 150.0;                ///< [kg]
    double rollInertia = 5.0;           ///< about the rail's own axis [kg·m²]
    double lateralStiffness = 2.0e7;    ///< [N/m]
    double lateralDamping = 1.5e5;      ///< [N·s/m]
    double verticalStiffness = 6.0e7;   ///< [N/m]
    double verticalDamping = 2.0e5;     ///< [N·s/m]
    double rollStiffness = 1.0e6;       ///< [N·m/rad]
    double rollDamping = 3.0e3;         ///< [N·m·s/rad]
    /// Height of the roll axis below the rail top [m] (about the rail foot).
    double rollAxisDepth = 0.15;
};

enum class TrackModel { RigidRails, InertialRails };

/// The distance over which cant heights turn into angles: between the rail centres, the gauge
/// plus a rail head (70 mm) [m].
inline double cantBase(const TrackGauge& gauge) { return gauge.gauge + 0.07; }

struct Track {
    TrackLayout layout;
    Rails rails;
    Irregularities irregularities;
    TrackModel model = TrackModel::RigidRails;
    InertialRailParameters inertialRail;

    /// Displacement of one rail from its place on a perfect straight track at s: irregularities
    /// plus half the gauge widening, outwards [m].
    RailDeviation railDeviation(Side side, double s) const {
        RailDeviation d = irregularities.rail(side, s);
        const double widening = 0.5 * layout.at(s).gaugeWidening;
        d.lateral += side == Side::Left ? widening : -widening;
        return d;
    }

    /// The rails' roll as a pair at s from the cross-level [rad], positive with the left rail
    /// higher (as cant, over the same base).
    double railRoll(double s) const {
        return irregularities.at(IrregularityChannel::CrossLevel, s) / cantBase(rails.gauge);
    }
};

}  // namespace railwear
