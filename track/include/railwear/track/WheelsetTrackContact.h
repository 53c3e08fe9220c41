#pragma once
/// @file
/// The wheel-rail contact of one wheelset on a track section, in Ground coordinates: where the
/// wheelset is relative to the track (station, track frame, pose), the contact points of each
/// wheel on its rail — displaced by that rail's irregularity and half the gauge widening — from
/// a contact table, and the patches and loads from WheelRailContact. This is everything a
/// multibody force element needs, without the multibody code: the Simbody adapter
/// (WheelRailForce) only converts types and applies the loads.
///
/// Wheelset body frame: origin at the axle centre, y along the axle towards the left wheel
/// (left when running towards increasing s), x forward. Ground z up (see TrackLayout.h).
/// The track is treated as straight over the few centimetres around each contact point.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "railwear/contact/ContactTable.h"
#include "railwear/contact/WheelRailContact.h"
#include "railwear/track/Track.h"

namespace railwear {

/// Where a wheelset is relative to the track.
struct TrackPlacement {
    double s = 0.0;                                         ///< station of the axle centre [m]
    TrackPoint point;                                       ///< the track frame at s
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); ///< R_GT, track frame in Ground
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();       ///< track frame origin in Ground [m]
    WheelsetPose pose;  ///< axle centre and axle direction relative to the track frame
};

/// Places a wheelset (axle frame R_GB, p_GB in Ground) on the track; the projection starts
/// from `guess` [m] (e.g. the last station), or searches the whole section if it is NaN.
/// @throws Error if the wheelset is beyond either end of the section.
TrackPlacement placeOnTrack(const TrackLayout& layout, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& position, double guess);

/// A frame in Ground: rotation and origin.
struct Frame {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

/// The wheelset's pose (axle frame R_GB, p_GB in Ground) relative to a frame whose x axis runs
/// along the track: lateral y, height z, roll and yaw as in WheelsetGeometry.h.
WheelsetPose poseRelativeTo(const Frame& frame, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& position);

/// The position-level contact state of a wheelset: for each side the pose relative to that
/// side's (displaced) rail and the contact points there. Holds no heap memory of its own, so it
/// can be copied into a Simbody cache entry; its separation views point into the contact
/// table and stay valid until the table is rebuilt or replaced (setWheelProfilesFrom).
struct WheelsetTrackGeometry {
    TrackPlacement placement;
    std::array<WheelsetPose, 2> railPose;       ///< pose relative to the rail of each side
    /// Axes of each side's rail frame in the track frame, rolled by the cross-level; the
    /// patches' loads are in these axes.
    std::array<Eigen::Matrix3d, 2> railAxes{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
    std::array<WheelsetContact, 2> contact;     ///< contact[k].side(k) holds side k's points
};

/// Force and moment about the axle centre, Ground axes [N, N·m].
struct SpatialLoad {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

/// The usual wheel-rail force quantities of one wheel, from the rail onto the wheel in the side
/// frame (y to the field side) of the design track (not rolled by the cross-level): Q the
/// vertical wheel load, Y the lateral force that the wheel puts on the rail, positive towards
/// the field side (flange contact), and the creep forces (in the patches' own axes).
struct WheelForces {
    double Q = 0.0, Y = 0.0;         ///< [N]
    double creepLongitudinal = 0.0;  ///< Σ F_x of the patches [N]
    double creepLateral = 0.0;       ///< Σ F_η of the patches [N]
    double spinMoment = 0.0;         ///< Σ M_z [N·m]
    int patches = 0;
};

struct WheelsetLoads {
    std::array<SpatialLoad, 2> wheel;        ///< on each wheel (the rail gets the opposite)
    std::array<WheelForces, 2> forces;
    double frictionalPower = 0.0;  ///< Σ over the patches [W]
    double dampingPower = 0.0;     ///< normal damping [W]
};

class WheelsetTrackContact {
public:
    /// Contact table defaults for dynamics: ±30 mm every 0.1 mm, yaw up to 40 mrad.
    static ContactTable::Options defaultTableOptions();

    /// Builds the contact geometry and table from the wheels and the track's rails. The track is
    /// shared read-only (several wheelsets, threads) and must outlive this object.
    WheelsetTrackContact(std::shared_ptr<const Track> track, const Profile& leftWheel,
                         const Profile& rightWheel, const WheelsetDimensions& dimensions,
                         const ContactModel& model,
                         const ContactTable::Options& table = defaultTableOptions());

    /// The wheels, table (a copy) and contact model of `like` on another section whose track
    /// lays the same rails (profiles, gauge, inclination): one table serves sections that differ
    /// only in layout, irregularities or friction. Rails that like has in use since
    /// setRailProfiles (worn) come along as they are. @throws Error if the rails differ.
    WheelsetTrackContact(std::shared_ptr<const Track> track, const WheelsetTrackContact& like);

    /// Whether `other` has the same table for the same wheels: the same rails (as in use, after
    /// any setRailProfiles) and rail mountings, wheel mountings, dimensions, gauge and table
    /// options. Layout, irregularities, friction and the contact model do not enter a table.
    bool sharesRailsWith(const WheelsetTrackContact& other) const;
    /// Takes the wheel profiles and the table of `other`, which shares this one's rails: the
    /// same as setWheelProfiles with other's profiles, with a copy of its table instead of a
    /// rebuild. Notes on other's table the yaw rows this section's look-ups needed, so that its
    /// next rebuild computes them at once. @throws Error if the rails differ.
    void setWheelProfilesFrom(const WheelsetTrackContact& other);

    /// Replace a worn profile and rebuild the table (mountings stay those of the new profiles).
    void setWheelProfile(Side side, const Profile& profile);
    /// Both wheels at once, one table rebuild.
    void setWheelProfiles(const Profile& left, const Profile& right);
    /// The wheels have worn since the table was built (to `left` and `right` from the
    /// geometry's profiles): the table carries the wear to first order until its next
    /// rebuild (UntabledWear.h). Not while the table is in use.
    void setUntabledWear(UntabledWear left, UntabledWear right) {
        table_.setUntabledWear(std::move(left), std::move(right));
    }
    void setRailProfile(Side side, const Profile& profile);
    /// Both rails at once, one table rebuild (mountings stay those of the track's rails).
    void setRailProfiles(const Profile& left, const Profile& right);

    /// Whether a wheel of the located wheelset is climbing its rail: its pose within `margin`
    /// [m] of the end of the contact table. Describes it (side, lateral position) if so — an
    /// integrator that cannot go on there has met a derailment.
    std::optional<std::string> climbing(const WheelsetTrackGeometry& g, double margin = 0.5e-3) const;

    const Track& track() const { return *track_; }
    const WheelsetContactGeometry& geometry() const { return geometry_; }
    const ContactTable& table() const { return table_; }
    const WheelRailContact& model() const { return contact_; }

    /// Position level. `railFrames` (optional, inertial rails): for each side the rail's
    /// displacement relative to the track frame (identity when undisplaced), applied to the track
    /// frame at the wheelset's station; the side's pose is then taken relative to that. @throws Error if a wheel is outside the table's
    /// lateral range (about to derail) or the wheelset beyond the section.
    void locate(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position, double guess,
                WheelsetTrackGeometry& out, const std::array<Frame, 2>* railFrames = nullptr) const;

    /// Velocity level: the patches of both wheels and their loads. `velocity`, `angularVelocity`:
    /// the wheelset's, Ground [m/s, rad/s]. `railMotion` (optional): for each side, the velocity
    /// of that rail's material as a rigid motion about the axle centre, Ground axes (inertial
    /// rails); null for rails at rest. No allocation.
    void solve(const WheelsetTrackGeometry& geometry, const Eigen::Vector3d& velocity,
               const Eigen::Vector3d& angularVelocity, PatchSet& patches, WheelsetLoads& loads,
               const std::array<WheelsetMotion, 2>* railMotion = nullptr) const;

private:
    std::shared_ptr<const Track> track_;
    WheelsetContactGeometry geometry_;
    ContactTable table_;
    WheelRailContact contact_;
};

}  // namespace railwear
