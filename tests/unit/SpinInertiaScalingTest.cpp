// The spin inertia scaling of a wheelset: with k·I_y about the axle and the element's torque, a
// tumbling spinning axisymmetric body turns about its other axes exactly as the true body does (gyroscopic and
// precession moments of the true I_y), while a torque about the axle spins it up k times more
// slowly; without the element the tumbling differs.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <optional>

#include "railwear/plugin/SpinInertiaScaling.h"

using namespace railwear;

namespace {

constexpr double kMass = 1300.0, kIx = 700.0, kIy = 90.0, kFactor = 4.0;  // axisymmetric: I_z = I_x

// A free body without gravity, of true or scaled spin inertia (with or without the element),
// started tumbling and spinning; an optional torque about Ground y.
struct Tumbler {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Free body;

    Tumbler(double factor, bool element, double torque = 0.0) {
        body = SimTK::MobilizedBody::Free(
            matter.updGround(), SimTK::Body::Rigid(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::Inertia(kIx, factor * kIy, kIx))));
        if (element) SpinInertiaScaling(forces, body, (factor - 1.0) * kIy);
        if (torque != 0.0) SimTK::Force::ConstantTorque(forces, body, SimTK::Vec3(0.0, torque, 0.0));
        system.realizeTopology();
    }

    struct Motion {
        SimTK::Vec3 w;  // angular velocity, Ground axes
        SimTK::Rotation R;
    };
    // The motion after `duration` from ω0 (Ground axes, the body upright).
    Motion spin(const SimTK::Vec3& w0, double duration) {
        SimTK::State s = system.getDefaultState();
        body.setUToFitAngularVelocity(s, w0);
        SimTK::RungeKuttaMersonIntegrator integrator(system);
        integrator.setAccuracy(1e-10);
        SimTK::TimeStepper stepper(system, integrator);
        stepper.initialize(s);
        stepper.stepTo(duration);
        return {body.getBodyAngularVelocity(integrator.getState()), body.getBodyRotation(integrator.getState())};
    }
};

}  // namespace

TEST(SpinInertiaScaling, TumblingIsThatOfTheTrueBody) {
    const SimTK::Vec3 w0(0.4, 45.0, -0.3);  // rolling and yawing while spinning
    const Tumbler::Motion truth = Tumbler(1.0, false).spin(w0, 2.0);
    const Tumbler::Motion scaled = Tumbler(kFactor, true).spin(w0, 2.0);
    const Tumbler::Motion bare = Tumbler(kFactor, false).spin(w0, 2.0);
    EXPECT_LT((scaled.w - truth.w).norm(), 1e-6 * w0.norm());
    EXPECT_LT((~truth.R * scaled.R).convertRotationToAngleAxis()[0], 1e-6);  // the same orientation [rad]
    // Without the element the extra inertia's precession moments turn the axle elsewhere.
    EXPECT_GT((bare.R.y() - truth.R.y()).norm(), 1e-2);
}

TEST(SpinInertiaScaling, AxleTorqueSpinsUpKTimesMoreSlowly) {
    const double torque = 900.0, duration = 0.5;  // N·m, s
    const SimTK::Vec3 w = Tumbler(kFactor, true, torque).spin(SimTK::Vec3(0.0, 10.0, 0.0), duration).w;
    EXPECT_NEAR(w[1], 10.0 + torque * duration / (kFactor * kIy), 1e-9);
    EXPECT_NEAR(w[0], 0.0, 1e-12);
    EXPECT_NEAR(w[2], 0.0, 1e-12);
}
