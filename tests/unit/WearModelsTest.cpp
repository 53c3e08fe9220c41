// Wear models on hand-computed elements, the map's region logic at its boundaries, Specht's
// jump exactly at p_cr, the USFD function's anchors, the model registry's errors, and a FASTSIM
// patch booked into a histogram: Archard's volume is k_V times the frictional work.

#include <gtest/gtest.h>

#include <cmath>

#include "railwear/contact/Error.h"
#include "railwear/contact/FastSim.h"
#include "railwear/contact/KikPiotrowski.h"
#include "railwear/wear/ArchardMapWear.h"
#include "railwear/wear/SpechtWear.h"
#include "railwear/wear/UsfdWear.h"
#include "railwear/wear/WearHistogram.h"

using namespace railwear;

namespace {

WearElement element(double p, double tau, double slip, double speed = 20.0) {
    return {p, tau, slip, tau * slip, speed};
}

}  // namespace

TEST(ArchardWear, DepthRateIsKvTimesPowerDensity) {
    const auto m = makeWearModel("archard", {{"k-V", 2e-13}});
    // τ = 200 MPa sliding at 1 cm/s: P = 2 MW/m², depth rate 4e-7 m/s (eq. 16.6).
    EXPECT_DOUBLE_EQ(m->depthRate(element(600e6, 200e6, 0.01)), 2e-13 * 2e6);
    EXPECT_STREQ(m->name(), "archard");
}

TEST(ArchardMapWear, RegionsAtTheirBoundaries) {
    const ArchardMapWear m(resolveWearParameters(ArchardMapWear::parameters(), {{"hardness", 2.5e9}}, "archard-map"));
    using R = ArchardMapWear::Region;
    const double limit = 0.8 * 2.5e9;
    EXPECT_EQ(m.region(limit, 0.1), R::K2);            // p ≤ 0.8 H is not seizure
    EXPECT_EQ(m.region(std::nextafter(limit, 1e12), 0.1), R::K1);
    EXPECT_EQ(m.region(1e9, std::nextafter(0.2, 0.0)), R::K2);
    EXPECT_EQ(m.region(1e9, 0.2), R::K3);              // 0.2 ≤ s ≤ 0.7: severe
    EXPECT_EQ(m.region(1e9, 0.7), R::K3);
    EXPECT_EQ(m.region(1e9, std::nextafter(0.7, 1.0)), R::K4);
    EXPECT_EQ(m.region(3e9, 1.0), R::K1);
    // Eq. 16.7: k·p·|s|/H with k of the element's region.
    EXPECT_DOUBLE_EQ(m.depthRate(element(1e9, 3e8, 0.5)), m.coefficient(R::K3) * 1e9 * 0.5 / 2.5e9);
    EXPECT_DOUBLE_EQ(m.depthRate(element(1e9, 3e8, 0.05)), m.coefficient(R::K2) * 1e9 * 0.05 / 2.5e9);
}

TEST(SpechtWear, JumpsByGammaExactlyAtTheCriticalPower) {
    const auto m = makeWearModel("specht", {{"k-V", 1e-13}, {"p-cr", 5e6}, {"gamma", 8.0}});
    WearElement below{0, 0, 0, std::nextafter(5e6, 0.0), 10.0}, at{0, 0, 0, 5e6, 10.0};
    EXPECT_DOUBLE_EQ(m->depthRate(below), 1e-13 * below.powerDensity);
    EXPECT_DOUBLE_EQ(m->depthRate(at), 8.0 * 1e-13 * 5e6);
}

TEST(UsfdWear, AnchorsAndDepthRate) {
    const UsfdWear m(resolveWearParameters(UsfdWear::parameters(), {}, "usfd"));
    // ../shared/reference/physics-and-data.md §1c [C]: W(5) = 26.5, W(40) = 55, W(100) = 1467.
    EXPECT_NEAR(m.rate(5.0), 26.5, 1e-9);
    EXPECT_NEAR(m.rate(40.0), 55.0, 1e-9);
    EXPECT_NEAR(m.rate(100.0), 1467.0, 1e-9);
    // τ = 100 N/mm², slip 2 m/s at 20 m/s: Tγ/A = 10 N/mm², W = 53 µg/(m·mm²) = 0.053 kg/m³;
    // depth rate W·V/ρ.
    EXPECT_NEAR(m.depthRate(element(1e9, 100e6, 2.0, 20.0)), 0.053 * 20.0 / 7850.0, 1e-15);
}

TEST(WearModels, RegistryErrorsNameWhatIsWrong) {
    try {
        makeWearModel("archard", {{"kv", 1e-13}}, "project.xml", 12);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "project.xml");
        EXPECT_EQ(e.line(), 12);
        EXPECT_EQ(e.field(), "kv");
    }
    EXPECT_THROW(makeWearModel("archard", {{"k-V", -1.0}}), Error);
    EXPECT_THROW(makeWearModel("jendel"), Error);
    EXPECT_EQ(wearModelCatalogue().size(), 4u);
}

TEST(WearHistogram, StretchesOntoAProfileWornLonger) {
    // Booked on a profile of 159.9996 mm (160 bins of 1 mm), applied to it worn to 160.0004 mm
    // (161 bins): every volume stays in its bin, the total exactly, the new last bin empty. (The
    // full wheel-wear sample stopped at 40,000 km on "different binning" before.)
    WearHistogram h(0.1599996, 1e-3);
    for (std::size_t i = 0; i < h.bins(); ++i) h.add(h.centre(i), 1e-9 * (1.0 + i % 7));
    const WearHistogram s = h.stretchedTo(0.1600004);
    ASSERT_EQ(h.bins(), 160u);
    ASSERT_EQ(s.bins(), 161u);
    for (std::size_t i = 0; i < h.bins(); ++i) EXPECT_EQ(s.volumes()[i], h.volumes()[i]) << "bin " << i;
    EXPECT_EQ(s.volumes().back(), 0.0);
    EXPECT_DOUBLE_EQ(s.total(), h.total());
    WearHistogram sum(0.1600004, 1e-3);
    EXPECT_THROW(sum.add(h, 1.0), Error);
    EXPECT_NO_THROW(sum.add(s, 1.0));
}

TEST(WearHistogram, PatchWearIsKvTimesFrictionalWork) {
    ElasticMaterial steel;
    ContactPatch p;
    makeHertzPatch(6e-3, 4e-3, 5e4, 3.0 * 5e4 / (2.0 * M_PI * 6e-3 * 4e-3), 20, 20, p);
    for (int j = 0; j < p.strips; ++j) {
        p.stripWheelArc[j] = 0.060 + p.stripEta[j];
        p.stripRailArc[j] = 0.030 - p.stripEta[j];
    }
    FastSim(steel).solve(p, {2e-3, -1e-3, 0.2}, 0.3, 20.0);
    const auto archard = makeWearModel("archard", {{"k-V", 1.7e-13}});
    WearHistogram wheel(0.15), rail(0.08);
    const double dt = 0.01;
    const double volume = wheel.add(p, *archard, dt, WornSurface::Wheel);
    rail.add(p, *archard, dt, WornSurface::Rail);
    EXPECT_NEAR(volume, 1.7e-13 * p.frictionalPower * dt, 1e-12 * volume);
    EXPECT_NEAR(wheel.total(), volume, 1e-15);
    EXPECT_NEAR(rail.total(), volume, 1e-15);
    // Booked where the patch is: within ±4 mm of 60 mm on the wheel.
    for (std::size_t i = 0; i < wheel.bins(); ++i)
        if (wheel.volumes()[i] > 0.0) {
            EXPECT_NEAR(wheel.centre(i), 0.060, 0.0045) << i;
        }
}
