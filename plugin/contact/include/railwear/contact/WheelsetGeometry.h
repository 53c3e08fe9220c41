#pragma once
/// @file
/// Rigid contact geometry of a wheelset on two rails.
///
/// Frames (SI units):
/// - Track frame: x forward along the track, y to the LEFT, z UP; origin on the track centre
///   line in the plane touching both rail tops.
/// - Side frame of a rail/wheel pair: the track frame for the left side, the track frame
///   mirrored in y for the right side, so that y_side points to that side's field side.
///   Profiles (Profile.h) are placed in side frames; both sides are then computed alike.
/// - Wheelset pose: lateral displacement y and height z of the axle centre in the track
///   frame, roll about x (positive raises the left wheel) and yaw about z (positive turns the
///   leading end to the left). Rotation matrix R = Rz(yaw)·Rx(roll).
///
/// Contact points are local minima of the vertical separation between the wheel's contact
/// locus and the rail. The contact locus is the line on the wheel surface whose normals lie in
/// the track's cross-section plane (the rail is prismatic along x), which for a yawed wheelset
/// lies ahead of or behind the axle: it is found exactly for every wheel profile point from
/// the yaw and roll angles. Several minima per wheel are kept (tread and flange contact).
///
/// Contact angle δ: angle of the contact normal from the vertical, positive when the normal
/// on the wheel (from the rail) leans towards the track centre, as in flange contact.

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "railwear/contact/Profile.h"
#include "railwear/contact/UntabledWear.h"

namespace railwear {

enum class Side { Left = 0, Right = 1 };
inline const char* toString(Side s) { return s == Side::Left ? "left" : "right"; }

/// How the rails are laid.
struct TrackGauge {
    double gauge = 1.435;           ///< distance between the gauge points [m]
    double measuringDepth = 0.014;  ///< gauge points lie within this depth below the rail top [m]
    double inclination = 1.0 / 40;  ///< rail cant towards the track centre, as a slope (1:40)
    bool operator==(const TrackGauge& o) const {
        return gauge == o.gauge && measuringDepth == o.measuringDepth && inclination == o.inclination;
    }
};

struct WheelsetDimensions {
    double backToBack = 1.360;     ///< distance between the flange backs [m]
    double datumDistance = 0.070;  ///< tread datum (tape circle) from the flange back [m]
    double nominalRadius = 0.460;  ///< rolling radius at the tread datum of the new wheel [m]
    bool operator==(const WheelsetDimensions& o) const {
        return backToBack == o.backToBack && datumDistance == o.datumDistance && nominalRadius == o.nominalRadius;
    }
};

/// Placement of a rail profile in its side frame: p_side = R(angle)·p + offset. Fixed for the
/// life of the rail: worn profiles keep the mounting of the new one.
struct RailMounting {
    double angle = 0.0;
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
    Eigen::Vector2d rotate(const Eigen::Vector2d& v) const;
    Eigen::Vector2d toSide(const Eigen::Vector2d& p) const { return rotate(p) + offset; }
    bool operator==(const RailMounting& o) const { return angle == o.angle && offset == o.offset; }
};
/// Inclines the rail, sets its top at z = 0 and its gauge point (innermost point within the
/// measuring depth below the top) at y = gauge/2.
RailMounting mountRail(const Profile& rail, const TrackGauge& gauge);

/// Placement of a wheel profile on its axle: axial distance from the wheelset centre
/// a = axialOffset + y and radius r = radiusAtZero − z for a profile point (y, z).
struct WheelMounting {
    double axialOffset = 0.0;
    double radiusAtZero = 0.0;
    bool operator==(const WheelMounting& o) const {
        return axialOffset == o.axialOffset && radiusAtZero == o.radiusAtZero;
    }
};
/// @throws Error if the profile does not know its flange back.
WheelMounting mountWheel(const Profile& wheel, const WheelsetDimensions& dimensions);

struct WheelsetPose {
    double y = 0.0, z = 0.0, roll = 0.0, yaw = 0.0;
};

/// One sample of the separation between the surfaces around a contact point, in the contact
/// frame (tangent coordinate η along the rail surface in the cross-section, normal distance).
struct SeparationNode {
    double h;          ///< normal separation, relative to its minimum [m]
    double radius;     ///< wheel rolling radius at this η [m]
    double wheelArc;   ///< arc coordinate of the wheel point [m]
    double railArc;    ///< arc coordinate of the rail point [m]
};

/// A separation function sampled at uniform η steps (a weighted blend of up to four sampled
/// functions when it comes from a contact table), with the wheel's wear since the table was
/// built added where it has some (UntabledWear.h).
class SeparationView {
public:
    struct Source {
        const SeparationNode* nodes = nullptr;
        int count = 0;
        double origin = 0.0;  ///< η of node 0 [m]
        double shift = 0.0;   ///< added to η before sampling this source
        double weight = 1.0;
    };
    void clear() {
        count_ = 0;
        wear_ = nullptr;
    }
    void add(const Source& s) { sources_[count_++] = s; }
    /// Wear to add to the separation and take off the radius, at the samples' wheel arcs;
    /// null for none. It must outlive the view (a table's does until its next rebuild).
    void setWear(const UntabledWear* wear) { wear_ = wear; }
    /// That wear's depth and radius decrease at wheel arc s [m]; zero for none.
    std::pair<double, double> wearAt(double s) const { return wear_ ? wear_->at(s) : std::pair(0.0, 0.0); }
    void setStep(double step) {
        step_ = step;
        inverseStep_ = 1.0 / step;
    }
    int sourceCount() const { return count_; }
    const Source& source(int i) const { return sources_[i]; }
    double step() const { return step_; }
    /// η range covered by every source [m].
    double lower() const;
    double upper() const;
    /// Linearly interpolated, blended sample at η (clamped to the range).
    SeparationNode at(double eta) const;
    /// The separation h alone (cheaper where only it is needed).
    double separation(double eta) const;
    /// at() on the n points η_j = first + (j + ½)·spacing, into out[0..n): the same values, one
    /// source at a time (a patch's strips read theirs so).
    void sampleCentres(double first, double spacing, int n, SeparationNode* out) const;

private:
    std::array<Source, 4> sources_{};
    int count_ = 0;
    const UntabledWear* wear_ = nullptr;
    double step_ = 1e-4, inverseStep_ = 1e4;
};

/// Geometry of one contact point (one local minimum of the separation).
struct ContactPointGeometry {
    double gap = 0.0;            ///< vertical separation at this point [m]; < 0: interpenetration
    double contactAngle = 0.0;   ///< δ [rad]
    double railAngleRate = 0.0;  ///< dδ/ds along the rail arc at the point [rad/m]
    double rollingRadius = 0.0;  ///< [m]
    double longitudinal = 0.0;   ///< x of the contact point relative to the axle centre [m]
    double lateral = 0.0;        ///< y of the rail surface point in the side frame [m]
    double vertical = 0.0;       ///< z of the rail surface point in the side frame [m]
    double railArc = 0.0, railLateral = 0.0, railVertical = 0.0;     ///< rail profile coordinates
    double wheelArc = 0.0, wheelLateral = 0.0, wheelVertical = 0.0;  ///< wheel profile coordinates
};

class RailSurface;

struct ContactPoint {
    ContactPointGeometry geometry;
    SeparationView separation;
    /// The rail surface the point lies on, whose normal where the surfaces interpenetrate most
    /// frames the point's patch (KikPiotrowski.h); null: the normal turned by the rail's
    /// curvature at the point, to first order.
    const RailSurface* rail = nullptr;
};

/// Contact points of one wheel that a search keeps (the lowest basins).
constexpr int kMaxContactPoints = 4;
/// Points of one wheel in a contact state: a table blend of four nodes may hold more points than
/// one node, and keeping only the heaviest would switch a loaded patch off and on where two
/// points weigh alike (the sample's worn flange in a jump cell: a 69 kN patch, against a
/// 7 kN one, for 1 µm of motion).
constexpr int kMaxSidePoints = 2 * kMaxContactPoints;

struct SideContact {
    int count = 0;
    std::array<ContactPoint, kMaxSidePoints> points;
    /// The point with the smallest gap (the one touching at a rigid pose), or -1.
    int closest() const;
};

/// Contact points of both wheels at one wheelset pose. Reuse one object between evaluations:
/// it owns the storage of the separation functions it computes.
struct WheelsetContact {
    WheelsetPose pose;
    std::array<SideContact, 2> sides;
    std::vector<SeparationNode> storage;

    SideContact& side(Side s) { return sides[static_cast<int>(s)]; }
    const SideContact& side(Side s) const { return sides[static_cast<int>(s)]; }
};

}  // namespace railwear
