// Inertial rails: a wheelset rolling on them presses each rail down by Q/k_v, and with no
// friction and no damping the energy of wheelset and rails together is conserved through
// bounces (action and reaction applied alike).

#include <gtest/gtest.h>

#include "FreeWheelset.h"

using namespace railwear;
using namespace railwear::test;

namespace {

constexpr double kSpeed = 5.0, kStart = 5.0;

// Vertical displacement of a rail body relative to its carrier (its planar mobilizer's q2).
double railSag(const FreeWheelset& w, const SimTK::State& s, int side) {
    return w.rails.rail[side].getOneQ(s, SimTK::MobilizerQIndex(2));
}

}  // namespace

TEST(InertialRails, RailsSinkByTheWheelLoadOverTheStiffness) {
    FreeWheelset w(TrackSetup{}, model(2e-3), true, kStart, kSpeed);
    SimTK::RungeKuttaMersonIntegrator integrator(w.system);
    integrator.setAccuracy(1e-6);
    SimTK::TimeStepper stepper(w.system, integrator);
    stepper.initialize(w.start(kStart, 0.0, 0.0, kSpeed));
    stepper.stepTo(0.5);  // the initial bounce has died out
    const SimTK::State& end = integrator.getState();
    w.system.realize(end, SimTK::Stage::Dynamics);
    const WheelsetLoads& loads = w.force.getLoads(end);
    const double kv = w.track->inertialRail.verticalStiffness;
    for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(-railSag(w, end, k) * kv / loads.forces[k].Q, 1.0, 0.01) << "side " << k;
    EXPECT_NEAR(loads.forces[0].Q + loads.forces[1].Q, kMass * 9.81, 0.005 * kMass * 9.81);
}

TEST(InertialRails, EnergyOfWheelsetAndRailsIsConserved) {
    TrackSetup t;
    t.friction = 0.0;
    // No damping anywhere: the rails' own dampers off too.
    t.inertialRail.lateralDamping = t.inertialRail.verticalDamping = t.inertialRail.rollDamping = 0.0;
    FreeWheelset w(t, model(0.0), true, kStart, 10.0);
    const double lift = 0.2e-3;
    const SimTK::State initial = w.start(kStart, 0.0, 0.0, 10.0, 1.0, lift);
    w.system.realize(initial, SimTK::Stage::Dynamics);
    const double e0 = w.system.calcEnergy(initial);
    double worst = 0.0;
    int contacts = 0;
    for (const Sample& x : run(w, initial, 0.2, 0.5e-3, 1e-8)) {
        if (x.q > 0.0) ++contacts;
        else worst = std::max(worst, std::abs(x.energy - e0));
    }
    ASSERT_GT(contacts, 10);
    EXPECT_LT(worst, 1e-3 * kMass * 9.81 * lift) << worst << " J";
}

TEST(InertialRails, ContactDoesNotDependOnWhereTheCarrierRuns) {
    // In a 300 m curve, rails carried from the wheelset's own station and from 2 m behind it:
    // undisplaced rails are the track either way, so the loads at the same pose are the same
    // (taking the carrier's frame as the rails' would shift them by s²/2R = 6.7 mm and yaw them
    // by s/R = 6.7 mrad).
    TrackSetup t;
    CurveParameters c;
    c.leadTangent = 5.0;
    c.entryTransition = 10.0;
    c.arc = 200.0;
    c.radius = 300.0;
    c.exitTransition = 10.0;
    t.layout = TrackLayout::curves({c}, 300.0, 1.5);
    const double s = 100.0;
    std::array<double, 2> q{}, y{};
    for (int k = 0; k < 2; ++k) {
        FreeWheelset w(t, model(0.0), true, k == 0 ? s : s - 2.0, 0.0);
        const SimTK::State state = w.start(s, 1e-3, 2e-3, kSpeed, 1.0, -20e-6);
        w.system.realize(state, SimTK::Stage::Dynamics);
        q[k] = w.force.getLoads(state).forces[0].Q;
        y[k] = w.force.getLoads(state).forces[0].Y;
    }
    ASSERT_GT(q[0], 1e3);
    EXPECT_NEAR(q[1] / q[0], 1.0, 1e-6);
    EXPECT_NEAR(y[1], y[0], 1e-6 * q[0]);
}
