// The friction damper (regularised Coulomb friction of wedges, side bearers, centre bowls):
// the hysteresis loop of a slowly cycled contact is 2·φ·N wide, and a mass on a spring with
// friction loses 4·F/k of amplitude per cycle, as Coulomb friction does.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "railwear/plugin/RailSystem.h"
#include "railwear/vehicles/FrictionDamper.h"

using namespace railwear;

namespace {

// A block on a vertical slider from Ground with a spring, and the friction damper between them
// whose normal force N0 is carried by a second element across the slider (along x, where the
// block cannot move), so that it stays constant. The damper acts at the normal element's
// stations (the origins), or at `damperStation` on both (the block does not rotate, so it slides
// alike there).
struct Block : RailSystem {
    SimTK::MobilizedBody::Slider block;
    SuspensionElement spring, normal;
    FrictionDamper friction;

    Block(double mass, double stiffness, double preload, double phi, std::optional<double> amplitude,
          const SimTK::Vec3& damperStation = SimTK::Vec3(0)) {
        const SimTK::Transform vertical(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));  // slider x → z
        block = SimTK::MobilizedBody::Slider(matter.updGround(), vertical,
                                             SimTK::Body::Rigid(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::Inertia(1))),
                                             vertical);
        gravity.setDefaultBodyIsExcluded(block.getMobilizedBodyIndex(), true);
        std::array<AxisCharacteristic, 3> axes{}, across{};
        axes[2].stiffness = stiffness;
        across[0].preload = preload;
        spring = SuspensionElement(forces, matter.updGround(), block, SimTK::Vec3(0), SimTK::Vec3(0), axes);
        normal = SuspensionElement(forces, matter.updGround(), block, SimTK::Vec3(0), SimTK::Vec3(0), across);
        FrictionParameters p;
        p.coefficient = phi;
        friction = FrictionDamper(forces, matter.updGround(), block, damperStation, damperStation, normal, 0, p);
        if (amplitude) SimTK::Motion::Sinusoid(block, SimTK::Motion::Position, *amplitude, 2 * SimTK::Pi, 0.0);
        system.realizeTopology();
    }
};

}  // namespace

TEST(FrictionDamper, HysteresisLoopIsTwiceTheFrictionForceWide) {
    // φ = 0.1 on N0 = 20 kN, cycled ±5 mm at 1 Hz: at the middle of the stroke the friction is
    // ±φ·N0 = ±2 kN, the loop 4 kN wide.
    Block b(600.0, 3.88e6, 20e3, 0.1, 5e-3);
    SimTK::RungeKuttaMersonIntegrator integrator(b.system);
    integrator.setAccuracy(1e-6);
    SimTK::TimeStepper stepper(b.system, integrator);
    SimTK::State s = b.system.getDefaultState();
    b.system.prescribe(s);
    stepper.initialize(s);
    double up = 0.0, down = 0.0;
    for (double t = 1e-3; t <= 2.0; t += 1e-3) {
        stepper.stepTo(t);
        if (t < 1.0) continue;  // the second cycle
        const SimTK::State& x = integrator.getState();
        b.system.realize(x, SimTK::Stage::Velocity);
        const double d = b.block.getOneQ(x, 0), v = b.block.getOneU(x, 0);
        if (std::abs(d) < 1e-4) (v > 0 ? up : down) = b.friction.getForce(x)[2];
    }
    EXPECT_NEAR((down - up) / (2.0 * 0.1 * 20e3), 1.0, 0.05) << "up " << up << " N, down " << down << " N";
}

namespace {

// Peaks of the block released at 10 mm (m = 600 kg, k = 3.88 MN/m, φN0 = 0.05·20 kN).
std::vector<double> freePeaks(const SimTK::Vec3& damperStation = SimTK::Vec3(0)) {
    Block b(600.0, 3.88e6, 20e3, 0.05, std::nullopt, damperStation);
    SimTK::State s = b.system.getDefaultState();
    b.block.setOneQ(s, 0, 10e-3);
    SimTK::RungeKuttaMersonIntegrator integrator(b.system);
    integrator.setAccuracy(1e-7);
    SimTK::TimeStepper stepper(b.system, integrator);
    stepper.initialize(s);
    std::vector<double> peaks;
    double previous = 10e-3, before = 10e-3;
    for (double t = 1e-4; t <= 0.3; t += 1e-4) {
        stepper.stepTo(t);
        const double d = b.block.getOneQ(integrator.getState(), 0);
        if (previous > before && previous > d && previous > 0) peaks.push_back(previous);
        before = previous;
        previous = d;
    }
    return peaks;
}

}  // namespace

TEST(FrictionDamper, FreeOscillationLosesFourFOverKPerCycle) {
    // f = 12.8 Hz, F = φN0 = 1 kN: released at 10 mm the amplitude falls by 4F/k = 1.03 mm per
    // cycle.
    const std::vector<double> peaks = freePeaks();
    ASSERT_GE(peaks.size(), 3u);
    const double loss = 4.0 * 0.05 * 20e3 / 3.88e6;
    EXPECT_NEAR((10e-3 - peaks[0]) / loss, 1.0, 0.05) << "first peak " << peaks[0];
    EXPECT_NEAR((peaks[0] - peaks[1]) / loss, 1.0, 0.05);
}

TEST(FrictionDamper, ReadsTheNormalForceAlikeAtItsSpringsStationsAndElsewhere) {
    // At the normal element's own stations the damper reads the normal force from the stations
    // it has read already; elsewhere through the element. The same physics either way.
    const std::vector<double> shared = freePeaks(), apart = freePeaks(SimTK::Vec3(0.2, 0.1, 0.0));
    ASSERT_EQ(shared.size(), apart.size());
    ASSERT_GE(shared.size(), 3u);
    for (std::size_t i = 0; i < shared.size(); ++i) EXPECT_NEAR(shared[i], apart[i], 1e-9) << "peak " << i;
}
