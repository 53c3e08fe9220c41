// Wear recorded from a running simulation: with Archard's law the volume booked to the wheels'
// histograms is k_V times the energy the contacts dissipated, the rails get the same volume,
// and only the wear section counts.

#include <gtest/gtest.h>

#include "FreeWheelset.h"
#include "railwear/plugin/WearRecorder.h"

using namespace railwear;
using namespace railwear::test;

TEST(WearRecorder, ArchardVolumeIsKvTimesDissipatedEnergy) {
    FreeWheelset w(TrackSetup{}, model(0.0));
    const auto archard = makeWearModel("archard", {{"k-V", 1.5e-13}});
    WearRecorder all(w.force, archard.get(), archard.get());
    WearRecorder section(w.force, archard.get(), archard.get(), 1e-3, {5.5, 5.7});
    WearRecorder wheelsOnly(w.force, archard.get(), nullptr);
    w.system.addEventReporter(new ContactReporter(w.force, all, 1e-3));
    w.system.addEventReporter(new ContactReporter(w.force, section, 1e-3));
    w.system.addEventReporter(new ContactReporter(w.force, wheelsOnly, 1e-3));
    w.system.realizeTopology();
    const std::vector<Sample> samples = run(w, w.start(5.0, 1e-3, 5e-3, 10.0, 0.5), 0.1, 0.01, 1e-7);
    const double wheels = all.wheel(Side::Left).total() + all.wheel(Side::Right).total();
    const double rails = all.rail(Side::Left).total() + all.rail(Side::Right).total();
    EXPECT_NEAR(wheels / (1.5e-13 * samples.back().work), 1.0, 0.01);
    EXPECT_NEAR(rails / wheels, 1.0, 1e-12);
    EXPECT_EQ(wheelsOnly.wheel(Side::Left).total(), all.wheel(Side::Left).total());
    EXPECT_EQ(wheelsOnly.rail(Side::Left).total() + wheelsOnly.rail(Side::Right).total(), 0.0);
    // 0.2 m of the 1 m run, with a power that decays slowly: about a fifth of the volume.
    EXPECT_NEAR(section.distance(), 0.2, 0.011);
    const double part = section.wheel(Side::Left).total() + section.wheel(Side::Right).total();
    EXPECT_GT(part, 0.1 * wheels);
    EXPECT_LT(part, 0.3 * wheels);
}
