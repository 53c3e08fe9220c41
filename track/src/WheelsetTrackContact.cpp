#include "railwear/track/WheelsetTrackContact.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "railwear/contact/Error.h"

namespace railwear {
namespace {

std::string mm(double metres) { return std::to_string(1e3 * metres) + " mm"; }

}  // namespace

TrackPlacement placeOnTrack(const TrackLayout& layout, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& position, double guess) {
    TrackPlacement p;
    const TrackProjection projection = std::isfinite(guess) ? layout.project(position.head<2>(), guess)
                                                            : layout.project(position.head<2>());
    p.s = projection.s;
    p.point = layout.at(p.s);
    p.rotation = p.point.rotation();
    p.origin = p.point.origin();
    const Eigen::Vector3d local = p.rotation.transpose() * (position - p.origin);
    // The projection is exact inside the section; a remaining offset along the track means the
    // wheelset has run off one of its ends.
    if (std::abs(local.x()) > 1e-6)
        throw Error("the wheelset at station " + std::to_string(p.s + local.x()) +
                    " m is outside the track section [0, " + std::to_string(layout.length()) + "] m");
    p.pose = poseRelativeTo({p.rotation, p.origin}, rotation, position);
    return p;
}

WheelsetPose poseRelativeTo(const Frame& frame, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& position) {
    const Eigen::Vector3d local = frame.rotation.transpose() * (position - frame.origin);
    // Axle direction in the frame: Rz(yaw)·Rx(roll)·e_y.
    const Eigen::Vector3d axle = frame.rotation.transpose() * rotation.col(1);
    WheelsetPose pose;
    pose.y = local.y();
    pose.z = local.z();
    pose.roll = std::asin(std::clamp(axle.z(), -1.0, 1.0));
    pose.yaw = std::atan2(-axle.x(), axle.y());
    return pose;
}

ContactTable::Options WheelsetTrackContact::defaultTableOptions() {
    ContactTable::Options o;
    // ±30 mm. Each wheel is looked up against its own rail, and in a widened curve the rails
    // lie apart by the widening: a wheelset flanging on the outer rail lies the flangeway plus
    // the whole widening off the inner rail's centred position — on 1520 mm track with 10 mm of
    // widening 10 + 10 mm with new wheels, and 9 mm more with flanges worn to Sd's limit.
    // Nodes every 0.05 mm. On worn wheels, where the contact runs fast across conformal treads
    // and flanges, the blended rigid state puts the frictional power of 2.6 % of the poses more
    // than 2 % off an online evaluation (0.34 % on average); with nodes every 0.1 mm 7 % (0.9 %,
    // up to 40 % on a flange), and tables rebuilt at every wear step then read 5 % more tread
    // wear than tables carrying the wear, 1.4 % less at 0.05 mm (README, "Wheel wear").
    o.lateralRange = 30e-3;
    o.lateralNodes = 1201;
    o.yawNodes = {0.0, 0.005, 0.010, 0.020, 0.040};
    return o;
}

WheelsetTrackContact::WheelsetTrackContact(std::shared_ptr<const Track> track,
                                           const Profile& leftWheel, const Profile& rightWheel,
                                           const WheelsetDimensions& dimensions,
                                           const ContactModel& model,
                                           const ContactTable::Options& table)
    : track_(std::move(track)),
      geometry_(leftWheel, rightWheel, track_->rails.left, track_->rails.right, dimensions,
                track_->rails.gauge),
      table_(geometry_, table),
      contact_(model) {}

WheelsetTrackContact::WheelsetTrackContact(std::shared_ptr<const Track> track,
                                           const WheelsetTrackContact& like)
    : track_(std::move(track)), geometry_(like.geometry_), table_(like.table_), contact_(like.contact_) {
    // Like's rails may have worn since its section was laid (setRailProfiles, which keeps the
    // new rails' mounting): this section takes them as they are.
    if (!like.track_->rails.laysSameAs(track_->rails))
        throw Error("a contact table is shared only by sections that lay the same rails at the same gauge and inclination");
}

bool WheelsetTrackContact::sharesRailsWith(const WheelsetTrackContact& other) const {
    return geometry_.sharesRailsWith(other.geometry_) && table_.options() == other.table_.options();
}

void WheelsetTrackContact::setWheelProfilesFrom(const WheelsetTrackContact& other) {
    if (!sharesRailsWith(other))
        throw Error("wheel profiles and their table are taken only from a wheelset with the same rails, wheel "
                    "mountings, dimensions, gauge and table options");
    other.table_.noteNeedsOf(table_);  // this section's look-ups: other's next rebuild computes them
    geometry_ = other.geometry_;
    table_ = other.table_;
}

void WheelsetTrackContact::setWheelProfile(Side side, const Profile& profile) {
    geometry_.setWheelProfile(side, profile);
    table_.rebuild(geometry_);
}

void WheelsetTrackContact::setWheelProfiles(const Profile& left, const Profile& right) {
    geometry_.setWheelProfile(Side::Left, left);
    geometry_.setWheelProfile(Side::Right, right);
    table_.rebuild(geometry_);
}

void WheelsetTrackContact::setRailProfiles(const Profile& left, const Profile& right) {
    geometry_.setRailProfile(Side::Left, left);
    geometry_.setRailProfile(Side::Right, right);
    table_.rebuild(geometry_);
}

void WheelsetTrackContact::setRailProfile(Side side, const Profile& profile) {
    geometry_.setRailProfile(side, profile);
    table_.rebuild(geometry_);
}

void WheelsetTrackContact::locate(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position,
                                  double guess, WheelsetTrackGeometry& out,
                                  const std::array<Frame, 2>* railFrames) const {
    out.placement = placeOnTrack(track_->layout, rotation, position, guess);
    const TrackPlacement& p = out.placement;
    // The rails as the irregularities displace them: each shifted by its lateral deviation and
    // both by the level, rolled as a pair by the cross-level about the track centre, as cant
    // rolls the track frame. The contact table is of level rails: a wheelset following the
    // rails' roll must see them level, or its roll relative to them (r·φ of lateral motion at
    // the wheel's tread and flange) would be lost.
    const RailDeviation left = track_->railDeviation(Side::Left, p.s), right = track_->railDeviation(Side::Right, p.s);
    const Eigen::Matrix3d roll = Eigen::AngleAxisd(track_->railRoll(p.s), Eigen::Vector3d::UnitX()).toRotationMatrix();
    const double level = 0.5 * (left.vertical + right.vertical);
    for (Side side : {Side::Left, Side::Right}) {
        const int k = static_cast<int>(side);
        Frame rail{roll, Eigen::Vector3d(0.0, (side == Side::Left ? left : right).lateral, level)};
        out.railAxes[k] = roll;
        if (railFrames) {  // an inertial rail's own displacement from its carrier comes first
            // (its loads stay in the irregular rails' axes: turned by the rail body's own roll
            // as well, the undamped rails' energy test drifted 0.3 % instead of 0.05 %)
            const Frame& shift = (*railFrames)[k];
            rail = {shift.rotation * rail.rotation, shift.origin + shift.rotation * rail.origin};
        }
        WheelsetPose& pose = out.railPose[k];
        pose = poseRelativeTo({p.rotation * rail.rotation, p.origin + p.rotation * rail.origin}, rotation, position);
        // Against a rail that rolls on its own, the wheelset's roll relative to it departs from
        // the rigid one by milliradians: the table entry is the one where the wheel lies across
        // the rail as the rolled wheel does.
        if (!table_.lookupAligned(geometry_, pose, geometry_.dimensions().nominalRadius, out.contact[k]))
            throw Error("at station " + std::to_string(out.placement.s) + " m the wheelset is " +
                        mm(pose.y) + " off the " + toString(side) +
                        " rail's centred position at yaw " + std::to_string(1e3 * pose.yaw) +
                        " mrad and rolled " + std::to_string(1e3 * pose.roll) +
                        " mrad relative to it, which puts the wheel across the rail beyond the contact table (" +
                        mm(table_.lateralMin()) + " to " + mm(table_.lateralMax()) +
                        " at zero yaw): the wheel is climbing or off the rail");
    }
}

void WheelsetTrackContact::solve(const WheelsetTrackGeometry& g, const Eigen::Vector3d& velocity,
                                 const Eigen::Vector3d& angularVelocity, PatchSet& patches,
                                 WheelsetLoads& loads,
                                 const std::array<WheelsetMotion, 2>* railMotion) const {
    const Eigen::Matrix3d& toGround = g.placement.rotation;
    patches.count = 0;
    loads = WheelsetLoads{};
    for (Side side : {Side::Left, Side::Right}) {
        const int k = static_cast<int>(side);
        // Creepages are of the wheel relative to the rail material, in the rail frame's axes.
        const Eigen::Matrix3d toRail = (toGround * g.railAxes[k]).transpose();
        WheelsetMotion motion{toRail * velocity, toRail * angularVelocity};
        if (railMotion) {
            motion.velocity -= toRail * (*railMotion)[k].velocity;
            motion.angularVelocity -= toRail * (*railMotion)[k].angularVelocity;
        }
        const int first = patches.count;
        contact_.solveSide(side, g.contact[k], g.railPose[k], motion, track_->rails.frictionOf(side),
                           patches);
        Eigen::Vector3d trackForce = Eigen::Vector3d::Zero();
        WheelForces& f = loads.forces[k];
        for (int i = first; i < patches.count; ++i) {
            const ContactPatch& patch = patches.patches[i];
            const PatchLoad l = patchLoad(patch, g.railPose[k]);
            const Eigen::Matrix3d& axes = g.railAxes[k];  // rail frame → track frame
            const Eigen::Vector3d force = axes * l.force;
            trackForce += force;
            loads.wheel[k].force += toGround * force;
            loads.wheel[k].moment += toGround * (axes * (l.moment + l.point.cross(l.force)));
            f.creepLongitudinal += patch.forceX;
            f.creepLateral += patch.forceEta;
            f.spinMoment += patch.spinMoment;
            loads.frictionalPower += patch.frictionalPower;
            loads.dampingPower += patch.dampingPower;
        }
        f.patches = patches.count - first;
        f.Q = trackForce.z();
        f.Y = side == Side::Left ? -trackForce.y() : trackForce.y();
    }
}

std::optional<std::string> WheelsetTrackContact::climbing(const WheelsetTrackGeometry& g, double margin) const {
    for (Side side : {Side::Left, Side::Right}) {
        // The wheelset's lateral position relative to the rail, or where the wheel lies across
        // it (the aligned table position, see locate), whichever is further out.
        const int k = static_cast<int>(side);
        const double pose = g.railPose[k].y, across = g.contact[k].pose.y;
        const double y = std::abs(across) > std::abs(pose) ? across : pose;
        // A wheel rides up its rail when displaced towards it: the left wheel at y > 0, the right
        // one at y < 0 (the other way it runs out onto its tread, where the table ends first for
        // the other wheel).
        const double end = side == Side::Left ? table_.lateralMax() : table_.lateralMin();
        if (std::abs(y) > std::abs(end) - margin && y * end > 0.0)
            return "the " + std::string(toString(side)) + " wheel is climbing its rail at station " +
                   std::to_string(g.placement.s) + " m (" + mm(y) + " off its rail's centred position; the contact table ends at " +
                   mm(end) + ")";
    }
    return std::nullopt;
}

}  // namespace railwear
