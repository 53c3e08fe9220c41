// The linearised modes of a free wheelset in steady rolling against Kalker's linear theory: its
// fast creep-damped modes, where longitudinal creep damps the spin (with the longitudinal
// motion) and creep damps the lateral motion and the yaw, decay at the rates that Kalker's C11
// and C22 give; no mode turns at half the spin rate (as a quaternion's would); and the step
// bound of Runge-Kutta-Merson on the real and imaginary axes.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <limits>

#include "FreeWheelset.h"
#include "railwear/contact/KalkerCoefficients.h"
#include "railwear/plugin/LinearisedModes.h"

using namespace railwear;
using namespace railwear::test;

namespace {

// The mode that wheelset mobility `k` (Free: ω_x, ω_y, ω_z, v_x, v_y, v_z) carries most of.
const LinearisedMode& carriedBy(const std::vector<LinearisedMode>& modes, int k) {
    const LinearisedMode* best = nullptr;
    double most = 0.0;
    for (const LinearisedMode& m : modes)
        for (const ModeShare& s : m.shape)
            if (s.mobility == k && s.share > most) best = &m, most = s.share;
    if (!best) throw std::runtime_error("no mode carried by mobility " + std::to_string(k));
    return *best;
}

}  // namespace

TEST(LinearisedModes, FastWheelsetModesFollowKalkersCreepCoefficients) {
    // The Manchester wheelset, S1002 on 60E1 at 1:40, centred, rolling at 20 m/s on its weight;
    // friction high enough that no element slips, the linear theory's premise (at μ = 0.3 the
    // spin creepage of the contact angle leaves part of each patch slipping, and the
    // modes decay 8 % slower).
    const ContactModel contactModel = model(1e-3);
    TrackSetup track = s1002On60E1();
    track.friction = 5.0;
    FreeWheelset w(track, contactModel);
    const double speed = 20.0;
    SimTK::RungeKuttaMersonIntegrator integrator(w.system);
    integrator.setAccuracy(1e-6);
    SimTK::TimeStepper stepper(w.system, integrator);
    stepper.initialize(w.start(5.0, 0.0, 0.0, speed));
    stepper.stepTo(0.3);  // the drop onto the rails has decayed
    const SimTK::State& state = integrator.getState();
    w.system.realize(state, SimTK::Stage::Velocity);

    // f11 = G·a·b·C11 and f22 = G·a·b·C22 of each wheel's patch (its equivalent ellipse), at its
    // rolling radius and its lateral distance b from the axle centre.
    PatchSet patches;
    w.force.calcPatches(state, patches);
    ASSERT_EQ(patches.count, 2);
    const ElasticMaterial& steel = contactModel.material;
    double f11 = 0.0, f22 = 0.0, yawDamping = 0.0, radius = 0.0;
    for (int i = 0; i < patches.count; ++i) {
        const ContactPatch& p = patches.patches[i];
        ASSERT_EQ(p.slipElements, 0);
        const CreepCoefficients c = kalkerCoefficients(p.equivalentA / p.equivalentB, steel.poissonRatio);
        const double gab = steel.shearModulus() * p.equivalentA * p.equivalentB, f = gab * c.c11;
        const double b = std::abs(patchLoad(p, w.force.getGeometry(state).railPose[static_cast<int>(p.side)]).point.y());
        f11 += f;
        f22 += gab * c.c22;
        yawDamping += f * b * b;
        radius += 0.5 * p.rollingRadius;
    }

    const std::vector<LinearisedMode> modes = linearisedModes(w.system, state);
    // Spin and longitudinal motion: I_y·Ω̇ = −r·ΣFx, m·v̇ = ΣFx, ΣFx = −f11·(v − r·Ω)/V: decay
    // rate (f11/V)·(1/m + r²/I_y); the pitch inertia alone would give 23 % less.
    const double spinRate = -f11 / speed * (1.0 / kMass + radius * radius / kIyy);
    const LinearisedMode& spin = carriedBy(modes, 1);
    EXPECT_NEAR(spin.eigenvalue.real() / spinRate, 1.0, 0.01);
    EXPECT_NEAR(spin.eigenvalue.imag(), 0.0, 1e-6 * std::abs(spin.eigenvalue));
    // Lateral motion and yaw: creep forces −f22·ẏ/V on the mass and moments −f11·b²·ψ̇/V on I_z;
    // the two modes couple (the yaw angle enters the lateral creepage) into a pair whose decay
    // rates sum to those of the two alone (the trace), 1.6 % more here.
    const double lateralRate = -f22 / (kMass * speed), yawRate = -yawDamping / (kIzz * speed);
    double pairSum = 0.0;
    for (const LinearisedMode& m : modes)
        if (m.eigenvalue.real() < 0.1 * yawRate && !m.shape.empty() && (m.shape[0].mobility == 2 || m.shape[0].mobility == 4))
            pairSum += m.eigenvalue.imag() > 0.0 ? 2.0 * m.eigenvalue.real() : m.eigenvalue.real();
    EXPECT_NEAR(pairSum / (lateralRate + yawRate), 1.0, 0.03);
    const double halfSpin = 0.5 * speed / radius;
    for (const LinearisedMode& m : modes) EXPECT_GT(std::abs(m.eigenvalue.imag() - halfSpin), 0.02 * halfSpin);
    std::printf("spin %.1f 1/s (Kalker %.1f), lateral and yaw %.1f 1/s (Kalker %.1f); Merson's stable step %.3f ms\n",
                spin.eigenvalue.real(), spinRate, pairSum, lateralRate + yawRate, 1e3 * mersonStableStep(spin.eigenvalue));
}

TEST(LinearisedModes, MersonsStepBoundOnTheAxes) {
    // |R(z)| = 1 for R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 + z⁵/144 at z = −3.548 and ±3.464i.
    EXPECT_NEAR(mersonStableStep({-1000.0, 0.0}), 3.548e-3, 2e-6);
    EXPECT_NEAR(mersonStableStep({0.0, 100.0}), 3.464e-2, 2e-5);
    EXPECT_EQ(mersonStableStep({1.0, 5.0}), std::numeric_limits<double>::infinity());
    EXPECT_EQ(mersonStableStep({0.0, 0.0}), std::numeric_limits<double>::infinity());
}
