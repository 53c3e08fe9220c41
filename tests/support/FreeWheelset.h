#pragma once
// A free wheelset (the Manchester benchmark's masses) on a track with gravity and the wheel-rail
// force element, optionally on inertial rails: the model of the force element's tests.

#include <Simbody.h>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "railwear/contact/StandardProfiles.h"
#include "railwear/plugin/Conversions.h"
#include "railwear/plugin/InertialRails.h"
#include "railwear/plugin/RailSystem.h"
#include "railwear/plugin/WheelRailForce.h"

namespace railwear::test {


// Manchester benchmark wheelset (../shared/reference/physics-and-data.md §5a).
constexpr double kMass = 1813.0, kIxx = 1120.0, kIyy = 112.0, kIzz = 1120.0;
constexpr double kR0 = 0.46;

// Wheel whose radius falls by γ per metre outwards from the datum (profile z = γ y).
inline Profile cone(double gamma) {
    std::vector<Eigen::Vector2d> pts;
    for (double y = -0.070; y <= 0.0600001; y += 0.5e-3) pts.emplace_back(y, gamma * y);
    Profile p(ProfileKind::Wheel, pts, "cone");
    p.setFlangeBack(-0.070);
    return p;
}

// Rail head of crown radius ρ, laid upright with its apex 0.75 m from the track centre.
inline Profile crown(double rho) {
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i <= 1200; ++i) {
        const double a = -0.6 + 1.2 * i / 1200;
        pts.emplace_back(rho * std::sin(a), -rho + rho * std::cos(a));
    }
    return Profile(ProfileKind::Rail, pts, "crown");
}

struct TrackSetup {
    TrackLayout layout = TrackLayout::tangent(300.0);
    Profile wheel = cone(0.05), rail = crown(0.010);
    TrackGauge gauge{1.5, 0.0, 0.0};  // the apexes 0.75 m from the centre
    double friction = 0.3;
    InertialRailParameters inertialRail;
    Irregularities irregularities;
};

// S1002 wheels on 60E1 rails at 1:40 on standard gauge.
inline TrackSetup s1002On60E1() {
    TrackSetup t;
    t.wheel = makeS1002();
    t.rail = make60E1();
    t.gauge = {1.435, 0.014, 1.0 / 40};
    return t;
}

inline ContactModel model(double damping) {
    ContactModel m;
    m.kikPiotrowski.dampingRatio = damping;
    return m;
}

// A free wheelset on a track with gravity and the force element.
struct FreeWheelset : RailSystem {
    std::shared_ptr<Track> track;
    std::shared_ptr<WheelsetTrackContact> contact;
    SimTK::MobilizedBody::Free wheelset;
    WheelRailForce force;

    std::optional<TrackFollower> follower;  // carries the inertial rails
    InertialRailBodies rails;

    // On inertial rails, if asked, carried along from station `railStart` at `railSpeed`.
    FreeWheelset(const TrackSetup& t, const ContactModel& m, bool inertialRails = false,
                 double railStart = 0.0, double railSpeed = 0.0) {
        track = std::make_shared<Track>(Track{t.layout, Rails{t.rail, t.rail, t.gauge, {}}, t.irregularities,
                                              inertialRails ? TrackModel::InertialRails : TrackModel::RigidRails,
                                              t.inertialRail});
        for (RailFriction& f : track->rails.friction) f.head = f.gaugeSide = t.friction;
        contact = std::make_shared<WheelsetTrackContact>(track, t.wheel, t.wheel,
                                                         WheelsetDimensions{1.360, 0.070, kR0}, m);
        const SimTK::Body::Rigid body(SimTK::MassProperties(
            kMass, SimTK::Vec3(0), SimTK::Inertia(kIxx, kIyy, kIzz)));
        wheelset = SimTK::MobilizedBody::Free(matter.updGround(), body);
        if (inertialRails) {
            follower.emplace(matter, track, railStart, railSpeed);
            rails = addInertialRails(forces, gravity, *follower, *track);
            force = WheelRailForce(forces, wheelset, contact, &rails);
        } else {
            force = WheelRailForce(forces, wheelset, contact);
        }
        system.realizeTopology();
    }

    // Places the wheelset at `pose` relative to the track frame at station s, with velocity and
    // angular velocity given in track axes.
    void place(SimTK::State& state, double s, const WheelsetPose& pose, const Eigen::Vector3d& velocity,
               const Eigen::Vector3d& angularVelocity) const {
        const TrackPoint p = track->layout.at(s);
        const Eigen::Matrix3d R_GT = p.rotation();
        const Eigen::Matrix3d R = R_GT * (Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(pose.roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
        const Eigen::Vector3d x = p.origin() + R_GT * Eigen::Vector3d(0.0, pose.y, pose.z);
        wheelset.setQToFitTransform(state, SimTK::Transform(toSimTK(R), toSimTK(x)));
        wheelset.setUToFitVelocity(state, SimTK::SpatialVec(toSimTK(Eigen::Vector3d(R_GT * angularVelocity)),
                                                            toSimTK(Eigen::Vector3d(R_GT * velocity))));
    }

    // At station s, lateral y and yaw relative to the track, on the rigid-contact pose raised by
    // `lift`, moving at `speed` with the wheels spinning at `spin` times the rolling speed.
    SimTK::State start(double s, double y, double yaw, double speed, double spin = 1.0,
                       double lift = 0.0) const {
        SimTK::State state = system.getDefaultState();
        ContactWorkspace ws;
        WheelsetPose pose = contact->geometry().solveRigid(y, yaw, std::nullopt, ws);
        pose.z += lift;
        // On rails rolled by a cross-level, rolled with them about the track centre.
        const double roll = track->railRoll(s);
        pose = {std::cos(roll) * pose.y - std::sin(roll) * pose.z, std::sin(roll) * pose.y + std::cos(roll) * pose.z,
                pose.roll + roll, pose.yaw};
        // Spin about the axle, plus the track's turning rate in curves.
        const Eigen::Vector3d axle(-std::sin(yaw), std::cos(yaw), 0.0);
        const Eigen::Vector3d w = spin * speed / kR0 * axle +
                                  Eigen::Vector3d(0.0, 0.0, speed * track->layout.at(s).curvature);
        place(state, s, pose, {speed, 0.0, 0.0}, w);
        system.prescribe(state);  // the followers' motion
        return state;
    }
};

struct Sample {
    double t, s, y, energy, work, q;
};

// Integrates and samples every `interval` seconds.
inline std::vector<Sample> run(FreeWheelset& w, const SimTK::State& initial, double duration,
                        double interval, double accuracy = 1e-6) {
    SimTK::RungeKuttaMersonIntegrator integrator(w.system);
    integrator.setAccuracy(accuracy);
    SimTK::TimeStepper stepper(w.system, integrator);
    stepper.initialize(initial);
    std::vector<Sample> out;
    for (double t = interval; t <= duration + 1e-12; t += interval) {
        stepper.stepTo(t);
        const SimTK::State& s = integrator.getState();
        w.system.realize(s, SimTK::Stage::Dynamics);
        const WheelsetTrackGeometry& g = w.force.getGeometry(s);
        const WheelsetLoads& loads = w.force.getLoads(s);
        out.push_back({s.getTime(), g.placement.s, g.placement.pose.y, w.system.calcEnergy(s),
                       w.force.getDissipatedEnergy(s), loads.forces[0].Q + loads.forces[1].Q});
    }
    return out;
}

}  // namespace railwear::test
