// Standard profiles against the published dimensions their definitions must reproduce.

#include <gtest/gtest.h>

#include <cmath>

#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"

using namespace railwear;

namespace {

// Lateral position [mm] where the surface crosses height z [mm] between y0 and y1 [mm].
double crossing(const Profile& p, double zMm, double y0, double y1) {
    double a = y0 * 1e-3, b = y1 * 1e-3;
    const double z = zMm * 1e-3;
    const double fa = *p.heightAt(a) - z;
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        if (((*p.heightAt(m) - z) < 0) == (fa < 0)) a = m;
        else b = m;
    }
    return 0.5 * (a + b) * 1e3;
}

double heightMm(const Profile& p, double yMm) { return *p.heightAt(yMm * 1e-3) * 1e3; }

}  // namespace

TEST(S1002, SectionsJoinContinuously) {
    const auto& b = s1002Boundaries();
    for (int k = 0; k + 1 < 8; ++k) {
        const double s = b[k + 1];
        EXPECT_NEAR(s1002Height(s, k), s1002Height(s, k + 1), 1e-3) << "boundary S = " << s;
    }
}

TEST(S1002, FlangeHeightThicknessAndSteepness) {
    const Profile w = makeS1002();
    ASSERT_TRUE(w.flangeBack().has_value());
    EXPECT_DOUBLE_EQ(*w.flangeBack(), -0.070);
    // Flange tip 28 mm below the tread datum (EN 13715 nominal).
    double zMin = 0.0;
    for (const auto& p : w.points()) zMin = std::min(zMin, p.y());
    EXPECT_NEAR(zMin * 1e3, -28.000, 1e-3);
    EXPECT_NEAR(heightMm(w, 0.0), 0.0, 1e-6);
    // Sd: 10 mm from the datum level towards the tip, measured from the flange back.
    const double sdPoint = crossing(w, -10.0, -55.0, -26.0);
    EXPECT_NEAR(sdPoint + 70.0, 32.500, 0.002);
    // qR: the flank point 2 mm above the tip level, relative to the Sd point.
    const double qrPoint = crossing(w, -26.0, -55.0, -26.0);
    EXPECT_NEAR(sdPoint - qrPoint, 10.794, 0.002);
    // Tread slope at the tape circle ≈ 1:30 (0.0336).
    const double slope = (heightMm(w, 0.5) - heightMm(w, -0.5)) / 1.0;
    EXPECT_NEAR(slope, 0.0336, 2e-4);
}

TEST(Rail60E1, HeadWidthAndGaugePoint) {
    const Profile r = make60E1();
    EXPECT_NEAR(heightMm(r, 0.0), 0.0, 1e-9);
    // R300 crown: z(y) = -300 + sqrt(300² - y²) up to y = 10.228.
    EXPECT_NEAR(heightMm(r, 8.0), -300.0 + std::sqrt(300.0 * 300.0 - 64.0), 1e-4);
    // R13 ends (side slope 1:20 begins) at y = ±36.0 mm, 14.3 mm down: head width 72.0 mm.
    EXPECT_NEAR(2.0 * crossing(r, -14.3, 30.0, 36.2), 72.0, 0.05);
    // Gauge point, 14 mm below the top: 35.98 mm from the axis.
    EXPECT_NEAR(crossing(r, -14.0, 30.0, 36.5), 35.98, 0.02);
}

TEST(RailUic60, TheBenchmarkFilesChainBesides60E1) {
    // The UIC 60 of the common point files: R300 to ±10.5 mm, R80 (centre at ±7.7 mm, 80.135 mm
    // down, the file's fitted arcs) to ±25.988 mm, the R13 meeting the 1:20 side at ±36.0 mm.
    const Profile u = makeUic60(), e = make60E1();
    for (double y : {0.0, 5.0, 10.0}) EXPECT_NEAR(heightMm(u, y), heightMm(e, y), 1e-6) << "y = " << y;
    EXPECT_NEAR(heightMm(u, 10.4), -300.0 + std::sqrt(300.0 * 300.0 - 10.4 * 10.4), 1e-4);
    const double cx = 7.7, cz = -80.1348;  // from the benchmark file
    EXPECT_NEAR(heightMm(u, 20.0), cz + std::sqrt(80.0 * 80.0 - (20.0 - cx) * (20.0 - cx)), 2e-3);
    EXPECT_NEAR(2.0 * crossing(u, -14.3, 30.0, 36.2), 72.0, 0.05);
    // On the shoulder it stands about 39 µm above 60E1.
    EXPECT_NEAR(heightMm(u, 26.0) - heightMm(e, 26.0), 0.039, 0.004);
}

TEST(RailR65, ChainMeetsTheStandardsConstructionPoints) {
    const Profile r = makeR65();
    // Crown heights (R500 / R80 / R15) from the solved construction.
    const std::vector<std::pair<double, double>> crown{
        {5.0, -0.0250}, {10.0, -0.1000}, {15.0, -0.3559}, {20.0, -0.9277}, {24.543, -1.7271},
        {28.0, -2.8916}, {32.0, -5.6886}, {35.0, -9.8422}, {36.0, -12.5085}};
    for (const auto& [y, z] : crown) EXPECT_NEAR(heightMm(r, y), z, 2e-3) << "y = " << y;
    // Head half-widths at depth (the 13 mm value sets the 1520 mm gauge point).
    EXPECT_NEAR(crossing(r, -13.0, 30.0, 36.4), 36.1239, 2e-3);
    EXPECT_NEAR(crossing(r, -5.0, 25.0, 36.0), 31.2452, 2e-3);
    // Below the R15 end (36.5, -15.67) the 1:20 side face widens downwards to 74.585 mm at
    // its lower end (37.2926, -31.5217), where the R5 corner begins.
    EXPECT_NEAR(crossing(r, -15.67, 30.0, 36.8), 36.5000, 2e-3);
    EXPECT_NEAR(2.0 * crossing(r, -31.5217, 36.0, 37.297), 74.585, 5e-3);
}

TEST(GostWagonWheel, FlangeHeightAndThicknessHoldByConstruction) {
    const Profile w = makeGostWagonWheel();
    double zMin = 0.0;
    for (const auto& p : w.points()) zMin = std::min(zMin, p.y());
    EXPECT_NEAR(zMin * 1e3, -28.0, 1e-3);
    // 33 mm thick at 18 mm above the tip, from the flange back at -70 mm.
    EXPECT_NEAR(crossing(w, -10.0, -55.0, -30.0) + 70.0, 33.0, 2e-3);
    EXPECT_NEAR(heightMm(w, 0.0), 0.0, 1e-6);
    // Tread slopes 1:10 at the datum and 1:3.5 towards the outer face.
    EXPECT_NEAR((heightMm(w, 5.0) - heightMm(w, -5.0)) / 10.0, 0.1, 1e-6);
    EXPECT_NEAR((heightMm(w, 58.0) - heightMm(w, 55.0)) / 3.0, 1.0 / 3.5, 1e-6);
    EXPECT_NEAR(w.lateralMax() * 1e3, 60.0, 1e-6);
}

TEST(StandardProfiles, LookupByName) {
    EXPECT_EQ(standardProfile("60E1").name(), "60E1");
    EXPECT_EQ(standardProfile("UIC60").name(), "UIC60");
    EXPECT_THROW(standardProfile("S1003"), Error);
    EXPECT_THROW(loadProfile("S1002", ProfileKind::Rail), Error);
}
