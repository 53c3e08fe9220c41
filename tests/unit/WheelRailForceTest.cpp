// The Simbody wheel-rail force element against closed forms and its own conservation laws:
// Klingel's kinematic wavelength of a conical wheelset, steady curving of a free wheelset
// (pure-rolling radius difference), energy conservation without friction, frictional work
// equal to the energy lost with friction, and the quasi-static contact solution at a fixed pose.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <memory>

#include "railwear/contact/Conicity.h"
#include "railwear/contact/QuasiStaticContact.h"
#include "railwear/contact/StandardProfiles.h"
#include "FreeWheelset.h"
#include "TestData.h"
#include "railwear/plugin/ContactReporter.h"

using namespace railwear;

namespace {

using namespace railwear::test;

// Mean distance between alternate zero crossings of y − mean(y), over whole periods.
double wavelength(const std::vector<Sample>& samples, double from) {
    double mean = 0.0;
    int n = 0;
    for (const Sample& x : samples)
        if (x.s >= from) mean += x.y, ++n;
    mean /= n;
    std::vector<double> crossings;
    for (std::size_t i = 1; i < samples.size(); ++i) {
        const double a = samples[i - 1].y - mean, b = samples[i].y - mean;
        if (samples[i - 1].s >= from && a * b < 0.0)
            crossings.push_back(samples[i - 1].s + (samples[i].s - samples[i - 1].s) * a / (a - b));
    }
    if (crossings.size() < 3) return NAN;
    const std::size_t half = (crossings.size() - 1) / 2 * 2;  // whole periods
    return (crossings[half] - crossings[0]) / (half / 2.0);
}

}  // namespace

TEST(WheelRailForce, KlingelWavelengthOfAConicalWheelset) {
    const TrackSetup t;
    FreeWheelset w(t, model(1e-3));  // some normal damping settles the initial bounce
    const std::vector<Sample> samples = run(w, w.start(5.0, 2e-3, 0.0, 5.0), 9.0, 2e-3);
    const double measured = wavelength(samples, 10.0);
    // Klingel: 2π·√(r0·b/γ) with b = 0.75 m.
    const double klingel = 2.0 * M_PI * std::sqrt(kR0 * 0.75 / 0.05);
    EXPECT_NEAR(measured / klingel, 1.0, 0.02) << "measured " << measured << " m, Klingel " << klingel << " m";
}

TEST(WheelRailForce, FreeWheelsetCurvesWithThePureRollingRadiusDifference) {
    TrackSetup t;
    CurveParameters c;
    c.leadTangent = 5.0;
    c.entryTransition = 20.0;
    c.arc = 270.0;
    c.radius = 2000.0;  // to the left: the wheelset shifts to the right (outer) rail
    c.exitTransition = 5.0;
    t.layout = TrackLayout::curves({c}, 300.0);
    FreeWheelset w(t, model(1e-3));
    const std::vector<Sample> samples = run(w, w.start(40.0, 0.0, 0.0, 5.0), 10.0, 2e-3);
    double sum = 0.0;
    int n = 0;
    // Mean over whole kinematic periods after the start.
    const double lambda = wavelength(samples, 45.0);
    ASSERT_TRUE(std::isfinite(lambda));
    for (const Sample& x : samples)
        if (x.s >= 45.0 && x.s < 45.0 + 2.0 * lambda) sum += x.y, ++n;
    const double y = sum / n;
    ContactWorkspace ws;
    WheelsetContact state;
    const WheelsetFunctions f = wheelsetFunctions(w.contact->geometry(), y, ws, state);
    const double expected = -2.0 * kR0 * 0.75 / c.radius;  // the right wheel runs on the larger radius
    EXPECT_NEAR(f.rollingRadiusDifference / expected, 1.0, 0.05)
        << "mean y " << 1e3 * y << " mm, Δr " << f.rollingRadiusDifference << " m";
}

// Frictionless and undamped, the contact force is elastic: the energy comes back after each
// bounce, on level rails and on rails rolled by 8 mm of cross-level (whose contact forces must
// turn with them).
class EnergyIsConserved : public ::testing::TestWithParam<double> {};

TEST_P(EnergyIsConserved, WithoutFrictionAndDamping) {
    TrackSetup t;
    t.friction = 0.0;
    if (GetParam() != 0.0) {
        const std::string path = test::scratchFile("crosslevel-energy.csv");
        {
            std::ofstream f(path);
            f << "s_m,alignment_mm,level_mm,crosslevel_mm,gauge_mm\n";
            for (int i = 0; i <= 300; ++i) f << i << ",0,0," << 1e3 * GetParam() << ",0\n";
        }
        t.irregularities = Irregularities::read(path);
    }
    FreeWheelset w(t, model(0.0));
    const double lift = 0.2e-3;
    const SimTK::State initial = w.start(5.0, 0.0, 0.0, 10.0, 1.0, lift);
    w.system.realize(initial, SimTK::Stage::Dynamics);
    const double e0 = w.system.calcEnergy(initial);
    const std::vector<Sample> samples = run(w, initial, 0.2, 0.5e-3, 1e-8);
    // In flight the energy is kinetic and gravitational only: compare it there.
    int flights = 0, contacts = 0;
    double worst = 0.0;
    for (const Sample& x : samples) {
        if (x.q > 0.0) { ++contacts; continue; }
        ++flights;
        worst = std::max(worst, std::abs(x.energy - e0));
    }
    ASSERT_GT(contacts, 10);
    ASSERT_GT(flights, 10);
    const double exchanged = kMass * 9.81 * lift;
    EXPECT_LT(worst, 1e-3 * exchanged) << "worst drift " << worst << " J of " << exchanged << " J";
}
INSTANTIATE_TEST_SUITE_P(WheelRailForce, EnergyIsConserved, ::testing::Values(0.0, 8e-3));

TEST(WheelRailForce, FrictionalWorkEqualsTheEnergyLost) {
    TrackSetup t;
    FreeWheelset w(t, model(0.0));
    // Sliding at half the rolling speed, yawed: large longitudinal, lateral and spin slip.
    const SimTK::State initial = w.start(5.0, 1e-3, 5e-3, 10.0, 0.5);
    w.system.realize(initial, SimTK::Stage::Dynamics);
    const double e0 = w.system.calcEnergy(initial);
    const std::vector<Sample> samples = run(w, initial, 0.1, 0.01, 1e-7);
    const Sample& end = samples.back();
    const double lost = e0 - end.energy;
    ASSERT_GT(lost, 100.0);
    // What remains is the elastic energy stored in the contacts (about 1 J), not counted in E.
    EXPECT_NEAR(end.work / lost, 1.0, 1e-3) << "work " << end.work << " J, lost " << lost << " J";
}

TEST(WheelRailForce, QuasiStaticPoseGivesTheContactSolution) {
    // S1002 on 60E1 1:40 at a fixed pose and motion: the element's loads on the left wheel
    // against solveQuasiStatic (what `railwear contact` runs) with the online contact search.
    FreeWheelset w(s1002On60E1(), model(0.0));
    for (double y : {0.0, 3.1e-3, 6.3e-3}) {
        QuasiStaticCase c;
        c.side = Side::Left;
        c.y = y;
        c.yaw = 3e-3;
        c.verticalForce = 60e3;
        c.motion.velocity = {10.0, 0.02, 0.0};
        c.motion.angularVelocity = {0.0, 10.0 / kR0 * 0.999, 0.01};
        c.friction = w.track->rails.friction[0];
        ContactWorkspace ws;
        WheelsetContact online;
        PatchSet expected;
        const QuasiStaticResult r = solveQuasiStatic(w.contact->geometry(), w.contact->model(), c, ws, online, expected);

        SimTK::State state = w.system.getDefaultState();
        w.place(state, 5.0, r.pose, c.motion.velocity, c.motion.angularVelocity);
        w.system.realize(state, SimTK::Stage::Dynamics);
        const WheelForces& f = w.force.getLoads(state).forces[0];

        double fx = 0.0, feta = 0.0;
        for (int i = 0; i < expected.count; ++i) fx += expected.patches[i].forceX, feta += expected.patches[i].forceEta;
        EXPECT_NEAR(f.Q / r.verticalForce, 1.0, 0.01) << "y = " << y;
        EXPECT_NEAR(f.creepLongitudinal, fx, 0.01 * std::abs(fx) + 20.0) << "y = " << y;
        EXPECT_NEAR(f.creepLateral, feta, 0.01 * std::abs(feta) + 20.0) << "y = " << y;
    }
}

TEST(WheelRailForce, HertzPatchesHaveNoConformalCreepage) {
    // The rolling wheelset with the Hertz normal model: its patches roll as their tangent plane
    // (ContactPatch::stripCreepOffset is zero), also in a patch set a Kik-Piotrowski solve used.
    FreeWheelset w(s1002On60E1(), model(0.0));
    QuasiStaticCase c;
    c.side = Side::Left;
    c.y = 2e-3;
    c.verticalForce = 60e3;
    c.motion.velocity = {10.0, 0.0, 0.0};
    c.motion.angularVelocity = {0.0, 10.0 / kR0, 0.0};
    c.friction = w.track->rails.friction[0];
    ContactWorkspace ws;
    WheelsetContact online;
    PatchSet patches;
    solveQuasiStatic(w.contact->geometry(), w.contact->model(), c, ws, online, patches);  // Kik-Piotrowski
    ContactModel hertz = w.contact->model().model();
    hertz.normal = NormalContactModel::Hertz;
    solveQuasiStatic(w.contact->geometry(), WheelRailContact(hertz), c, ws, online, patches);
    ASSERT_GT(patches.count, 0);
    for (int i = 0; i < patches.count; ++i)
        for (int j = 0; j < patches.patches[i].strips; ++j) EXPECT_EQ(patches.patches[i].stripCreepOffset[j], 0.0) << j;
}

TEST(WheelRailForce, ObserverSeesTheElementsOfEachSample) {
    // Σ over samples of the element power densities × area × interval is the dissipated energy.
    struct Summing : ContactObserver {
        double energy = 0.0;
        int samples = 0;
        void observe(const SimTK::State&, const WheelRailForce&, const PatchSet& patches,
                     double interval) override {
            ++samples;
            for (int i = 0; i < patches.count; ++i) {
                const ContactPatch& p = patches.patches[i];
                for (int j = 0; j < p.strips; ++j)
                    for (int k = 0; k < p.elementsPerStrip; ++k)
                        energy += p.powerDensity[p.index(j, k)] * p.elementArea(j) * interval;
            }
        }
    };
    TrackSetup t;
    Summing observer;
    FreeWheelset w(t, model(0.0));
    const double interval = 1e-3;
    w.system.addEventReporter(new ContactReporter(w.force, observer, interval));
    w.system.realizeTopology();
    const std::vector<Sample> samples = run(w, w.start(5.0, 1e-3, 5e-3, 10.0, 0.5), 0.1, 0.01, 1e-7);
    EXPECT_EQ(observer.samples, 100);
    // Samples at the end of each interval of a slowly decaying power: within 1 %.
    EXPECT_NEAR(observer.energy / samples.back().work, 1.0, 0.01);
}

TEST(WheelRailForce, SwappedProfilesRebuildTheTable) {
    // Both wheels worn 1 mm on the whole tread (radius 1 mm smaller, same mounting): at the same
    // pose the wheelset no longer touches; 1 mm lower it carries the same loads again, less the
    // 0.14 % that the smaller radius takes off the patch length.
    const TrackSetup t;
    FreeWheelset w(t, model(0.0));
    SimTK::State state = w.start(5.0, 1e-3, 0.0, 10.0, 1.0, -40e-6);
    w.system.realize(state, SimTK::Stage::Dynamics);
    const double q = w.force.getLoads(state).forces[0].Q;
    ASSERT_GT(q, 1e3);
    std::vector<Eigen::Vector2d> worn = t.wheel.points();
    for (Eigen::Vector2d& p : worn) p.y() += 1e-3;
    Profile wornWheel(ProfileKind::Wheel, worn, "worn cone");
    wornWheel.setFlangeBack(t.wheel.flangeBack());
    w.force.setWheelProfile(state, Side::Left, wornWheel);
    w.force.setWheelProfile(state, Side::Right, wornWheel);
    w.system.realize(state, SimTK::Stage::Dynamics);
    EXPECT_EQ(w.force.getLoads(state).forces[0].Q, 0.0);
    SimTK::Transform X = w.wheelset.getBodyTransform(state);
    X.updP()[2] -= 1e-3;
    w.wheelset.setQToFitTransform(state, X);
    w.system.realize(state, SimTK::Stage::Dynamics);
    EXPECT_NEAR(w.force.getLoads(state).forces[0].Q / q, 1.0, 3e-3);
}
