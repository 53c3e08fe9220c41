#pragma once
/// @file
/// The wheel-rail contact model of a wheelset: for every contact point of both wheels, the
/// normal problem (Kik-Piotrowski, or Hertz on request) and the tangential problem (FASTSIM),
/// with creepages from the wheelset's rigid-body motion. Conventions of WheelsetGeometry.h and
/// ContactPatch.h; rails at rest (track frame moving with the wheelset's stationing).

#include <Eigen/Core>

#include <array>

#include "railwear/contact/ContactParameters.h"
#include "railwear/contact/ContactPatch.h"
#include "railwear/contact/ContactTable.h"
#include "railwear/contact/FastSim.h"
#include "railwear/contact/KikPiotrowski.h"

namespace railwear {

enum class NormalContactModel { KikPiotrowski, Hertz };

struct ContactModel {
    ElasticMaterial material;
    KikPiotrowskiParameters kikPiotrowski;
    FlexibilityModel flexibility = FlexibilityModel::Kalker;
    MarchStart marchStart = MarchStart::LeadingEdge;
    NormalContactModel normal = NormalContactModel::KikPiotrowski;
};

/// Friction of one rail: on its head (tread contact) and its gauge side (flange contact), as
/// the reference manual's _cfriction_left / _cfriction_left_s. A patch whose contact angle
/// exceeds gaugeSideAngle is on the gauge side.
struct RailFriction {
    double head = 0.3;
    double gaugeSide = 0.3;
    double gaugeSideAngle = 0.35;  ///< [rad], about 20°
    double at(double contactAngle) const { return contactAngle > gaugeSideAngle ? gaugeSide : head; }
};

/// Velocity of the axle centre and angular velocity of the wheelset, track frame.
struct WheelsetMotion {
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         ///< [m/s]
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  ///< [rad/s]
};

/// Creepages (wheel relative to rail, divided by the forward speed), rolling speed and normal
/// approach rate of the wheel at a point of a side frame, given relative to the axle centre.
struct ContactKinematics {
    Creepages creepages;
    double speed = 0.0;         ///< rolling speed |v_x| [m/s]
    double approachRate = 0.0;  ///< rate of interpenetration [m/s]
};
ContactKinematics contactKinematics(const WheelsetMotion& motion, Side side,
                                    const Eigen::Vector3d& pointFromAxle, double contactAngle);

/// The patches of one evaluation, storage reused between evaluations. `detail` says what the
/// solutions fill: a force evaluation of the dynamics needs no element distributions.
struct PatchSet {
    std::array<ContactPatch, 2 * kMaxSidePoints> patches;
    int count = 0;
    PatchDetail detail = PatchDetail::Elements;
};

/// Force and moment on the wheel of one patch in the track frame, applied at the patch's
/// reference point (relative to the axle centre).
struct PatchLoad {
    Eigen::Vector3d point, force, moment;
};
PatchLoad patchLoad(const ContactPatch& patch, const WheelsetPose& pose);

class WheelRailContact {
public:
    explicit WheelRailContact(const ContactModel& model);

    /// Solves every patch of both wheels. `state` holds the contact points of a rigid state near
    /// the actual pose (a contact-table lookup, ContactTable::lookupAligned, or an online
    /// evaluation at `pose` itself); `pose` and `motion` are the wheelset's actual state. No
    /// allocation.
    void solve(const WheelsetContact& state, const WheelsetPose& pose,
               const WheelsetMotion& motion, const std::array<RailFriction, 2>& friction,
               PatchSet& out) const;

    /// Solves the patches of one wheel only, appending to `out` (quasi-static cases load each
    /// wheel separately). `prescribed` replaces the creepages from the motion.
    void solveSide(Side side, const WheelsetContact& state, const WheelsetPose& pose,
                   const WheelsetMotion& motion, const RailFriction& friction, PatchSet& out,
                   const Creepages* prescribed = nullptr) const;

    const ContactModel& model() const { return model_; }

private:
    bool solveNormal(const ContactPoint& point, const Interpenetration& overlap, double rate,
                     ContactPatch& patch) const;

    ContactModel model_;
    KikPiotrowski kikPiotrowski_;
    FastSim fastSim_;
};

}  // namespace railwear
