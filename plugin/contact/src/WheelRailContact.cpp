#include "railwear/contact/WheelRailContact.h"

#include <Eigen/Geometry>

#include <cmath>

#include "railwear/contact/Error.h"
#include "railwear/contact/HertzContact.h"

namespace railwear {
namespace {

// Reflection of the right side frame: polar vectors flip y, axial vectors x and z.
double mirrorOf(Side side) { return side == Side::Left ? 1.0 : -1.0; }

Eigen::Vector3d toSidePolar(const Eigen::Vector3d& v, Side s) {
    return {v.x(), mirrorOf(s) * v.y(), v.z()};
}
Eigen::Vector3d toSideAxial(const Eigen::Vector3d& w, Side s) {
    return {mirrorOf(s) * w.x(), w.y(), mirrorOf(s) * w.z()};
}

// Patch frame axes in the side frame.
Eigen::Vector3d etaAxis(double delta) { return {0.0, std::cos(delta), std::sin(delta)}; }
Eigen::Vector3d normalAxis(double delta) { return {0.0, -std::sin(delta), std::cos(delta)}; }

// A point of the undeformed wheel surface relative to the axle centre, side frame: at side
// lateral y, on the wheel circle of radius r. The wheel point (0, a, −r) of the rolled axle
// lies at (a cosφ + r sinφ, a sinφ − r cosφ); its creepages are those of the wheel material,
// so the point is not taken on the (penetrated) rail surface.
Eigen::Vector3d wheelPointFromAxle(Side side, double x, double y, double r, const WheelsetPose& pose) {
    const double ys = mirrorOf(side) * pose.y, roll = mirrorOf(side) * pose.roll;
    const double c = std::cos(roll), s = std::sin(roll);
    const double axial = (y - ys - r * s) / c;
    return {x, y - ys, axial * s - r * c};
}

Eigen::Vector3d referenceFromAxle(const ContactPatch& p, const WheelsetPose& pose) {
    return wheelPointFromAxle(p.side, p.longitudinal, p.lateral, p.rollingRadius, pose);
}

// Where the wheel's rolling radius across a wide patch departs from that of the tangent plane
// (r_ref − (η − η_ref)·sin δ), the wheel surface moves at a different speed: a longitudinal
// creepage ω_axle·(r_plane − r)/V on top of the rigid-plane field.
void setConformalCreepage(ContactPatch& p, const WheelsetMotion& motion, Side side) {
    const double rate = toSideAxial(motion.angularVelocity, side).y() / std::abs(motion.velocity.x());
    const double s = std::sin(p.contactAngle);
    for (int j = 0; j < p.strips; ++j) {
        const double plane = p.rollingRadius - (p.stripEta[j] - p.referenceEta) * s;
        p.stripCreepOffset[j] = rate * (plane - p.stripRadius[j]);
    }
}

}  // namespace

ContactKinematics contactKinematics(const WheelsetMotion& motion, Side side,
                                    const Eigen::Vector3d& pointFromAxle, double delta) {
    const Eigen::Vector3d v = toSidePolar(motion.velocity, side);
    const Eigen::Vector3d w = toSideAxial(motion.angularVelocity, side);
    const Eigen::Vector3d u = v + w.cross(pointFromAxle);  // wheel material at the point
    ContactKinematics k;
    k.speed = std::abs(motion.velocity.x());
    if (k.speed <= 0.0) throw Error("rolling contact needs a forward speed");
    k.creepages.xi = u.x() / k.speed;
    k.creepages.eta = u.dot(etaAxis(delta)) / k.speed;
    k.creepages.phi = w.dot(normalAxis(delta)) / k.speed;
    k.approachRate = -u.dot(normalAxis(delta));
    return k;
}

PatchLoad patchLoad(const ContactPatch& p, const WheelsetPose& pose) {
    const double d = p.contactAngle;
    Eigen::Vector3d f = p.normalForce * normalAxis(d) + p.forceEta * etaAxis(d);
    f.x() += p.forceX;
    const Eigen::Vector3d m = p.spinMoment * normalAxis(d);
    // Back to the track frame (the moment is an axial vector).
    return {toSidePolar(referenceFromAxle(p, pose), p.side), toSidePolar(f, p.side),
            toSideAxial(m, p.side)};
}

WheelRailContact::WheelRailContact(const ContactModel& model)
    : model_(model),
      kikPiotrowski_(model.material, model.kikPiotrowski),
      fastSim_(model.material, model.flexibility, model.marchStart) {}

bool WheelRailContact::solveNormal(const ContactPoint& point, const Interpenetration& overlap,
                                   double rate, ContactPatch& patch) const {
    if (model_.normal == NormalContactModel::KikPiotrowski)
        return kikPiotrowski_.solve(point, overlap, rate, patch);
    // Hertz: curvatures from the contact geometry at the point. Across the patch the
    // separation grows as B·η²; along it, the wheel's rolling circle seen along the normal.
    // The wheel's wear since its table was built takes the point back by its depth.
    const SeparationView& h = point.separation;
    const auto [depth, radial] = h.wearAt(point.geometry.wheelArc);
    const double approach = overlap.atPoint - depth, radius = point.geometry.rollingRadius - radial;
    if (h.sourceCount() == 0 || approach <= 0.0) return false;
    const double e = std::min({0.5e-3, -h.lower(), h.upper()});
    const double b = (h.at(e).h + h.at(-e).h - 2.0 * h.at(0.0).h) / (2.0 * e * e);
    const double a = std::cos(point.geometry.contactAngle) / (2.0 * radius);
    const HertzSolution s = hertzFromApproach(a, b, approach, model_.material);
    const auto& kp = model_.kikPiotrowski;
    makeHertzPatch(s.a, s.b, s.normalForce, s.maxPressure, kp.minStrips, kp.elementsPerStrip, patch);
    patch.point = 0;
    patch.contactAngle = point.geometry.contactAngle;
    patch.railArc = point.geometry.railArc;
    patch.wheelArc = point.geometry.wheelArc;
    patch.rollingRadius = radius;
    patch.approach = approach;
    patch.virtualPenetration = approach;
    const double sinAngle = std::sin(patch.contactAngle);
    for (int j = 0; j < patch.strips; ++j) {
        const SeparationNode n = h.at(patch.stripEta[j]);
        patch.stripWheelArc[j] = n.wheelArc;
        patch.stripRailArc[j] = n.railArc;
        // Hertz's half-spaces roll as the tangent plane: no conformal creepage.
        patch.stripRadius[j] = patch.rollingRadius - (patch.stripEta[j] - patch.referenceEta) * sinAngle;
    }
    const double damping = kp.dampingRatio * 1.5 * s.normalForce / approach * rate;
    patch.normalForce = std::max(0.0, s.normalForce + damping);
    patch.dampingPower = (patch.normalForce - s.normalForce) * rate;
    patch.pressureScale *= patch.normalForce / s.normalForce;
    return true;
}

void WheelRailContact::solveSide(Side side, const WheelsetContact& state, const WheelsetPose& pose,
                                 const WheelsetMotion& motion, const RailFriction& friction,
                                 PatchSet& out, const Creepages* prescribed) const {
    const SideContact& sc = state.side(side);
    for (int k = 0; k < sc.count && out.count < static_cast<int>(out.patches.size()); ++k) {
        const ContactPoint& point = sc.points[k];
        const Interpenetration overlap = penetration(state, side, k, pose);
        if (overlap.atPoint + std::abs(overlap.slope) * 0.05 <= 0.0) continue;  // clearly apart
        ContactPatch& patch = out.patches[out.count];
        patch.side = side;
        patch.longitudinal = point.geometry.longitudinal;
        patch.lateral = point.geometry.lateral;
        patch.vertical = point.geometry.vertical;
        // Approach rate at the contact point itself, before the patch is known.
        const Eigen::Vector3d atPoint =
            wheelPointFromAxle(side, point.geometry.longitudinal, point.geometry.lateral,
                               point.geometry.rollingRadius, pose);
        const double rate =
            contactKinematics(motion, side, atPoint, point.geometry.contactAngle).approachRate;
        if (!solveNormal(point, overlap, rate, patch)) continue;
        patch.point = k;
        // Reference point: η0 along the tangent of the contact point; the patch frame's normal
        // is the rail's at the patch (KikPiotrowski::solve).
        const double d = point.geometry.contactAngle, angle = patch.contactAngle;
        patch.lateral += patch.referenceEta * std::cos(d);
        patch.vertical += patch.referenceEta * std::sin(d);
        const ContactKinematics kin =
            contactKinematics(motion, side, referenceFromAxle(patch, pose), angle);
        setConformalCreepage(patch, motion, side);
        fastSim_.solve(patch, prescribed ? *prescribed : kin.creepages, friction.at(angle), kin.speed, out.detail);
        ++out.count;
    }
}

void WheelRailContact::solve(const WheelsetContact& state, const WheelsetPose& pose,
                             const WheelsetMotion& motion,
                             const std::array<RailFriction, 2>& friction, PatchSet& out) const {
    out.count = 0;
    solveSide(Side::Left, state, pose, motion, friction[0], out);
    solveSide(Side::Right, state, pose, motion, friction[1], out);
}

}  // namespace railwear
