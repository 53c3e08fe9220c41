// From wear histograms to profiles: smoothing keeps the volume, the volume removed from a wheel
// (solid of revolution) and from a rail (prism) equals the accumulated wear volume, and an
// excessive wear step is detected or rolled back.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/contact/WheelsetGeometry.h"
#include "railwear/wear/ProfileWear.h"

using namespace railwear;

namespace {

// Volume [m³ per unit spread] between two profiles of the same surface, from the closed
// polygon old → new (reversed): area and its centroid height.
struct Between {
    double area, centroidZ;
};
// Both curves are sampled every 10 µm of arc, so that chords cut off no more than nanometres.
Between between(const Profile& before, const Profile& after) {
    constexpr int n = 20000;
    std::vector<Eigen::Vector2d> ring;
    for (int i = 0; i <= n; ++i) ring.push_back(before.position(before.length() * i / n));
    for (int i = n; i >= 0; --i) ring.push_back(after.position(after.length() * i / n));
    double a = 0.0, cz = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Eigen::Vector2d& p = ring[i];
        const Eigen::Vector2d& q = ring[(i + 1) % ring.size()];
        const double cross = p.x() * q.y() - q.x() * p.y();
        a += 0.5 * cross;
        cz += (p.y() + q.y()) * cross / 6.0;
    }
    return {std::abs(a), cz / a};
}

// Gaussian bumps of worn volume: (arc centre, width, volume) [m, m, m³].
WearHistogram bumps(double arcLength, const std::vector<std::array<double, 3>>& b) {
    WearHistogram h(arcLength, 1e-3);
    for (std::size_t i = 0; i < h.bins(); ++i)
        for (const auto& [c, w, v] : b)
            h.add(h.centre(i), v * h.width() * std::exp(-0.5 * std::pow((h.centre(i) - c) / w, 2)) /
                                   (w * std::sqrt(2.0 * M_PI)));
    return h;
}

}  // namespace

TEST(WearDistribution, SmoothingKeepsTheVolume) {
    const WearHistogram h = bumps(0.14, {{0.075, 0.004, 2e-9}, {0.030, 0.0015, 0.5e-9}});
    const WearDistribution d(h);
    double integral = 0.0;
    const int n = 14000;
    for (int i = 0; i < n; ++i) integral += d.density((i + 0.5) * 0.14 / n) * 0.14 / n;
    EXPECT_NEAR(integral / h.total(), 1.0, 1e-5);
    EXPECT_DOUBLE_EQ(d.total(), h.total());
    // A smooth bump is kept, widened by the smoothing kernel: with knots 2 mm apart its standard
    // deviation is about 1.6 mm, which lowers the peak of a 4 mm bump by the factor
    // 4/√(4² + 1.6²) = 0.93.
    const double peak = 2e-9 / (0.004 * std::sqrt(2.0 * M_PI));
    EXPECT_NEAR(d.density(0.075) / peak, 0.93, 0.01);
    // Far from the bumps only their own faint tails, no ringing (a least-squares fit rang at
    // 1e-5 of the peak).
    EXPECT_LT(d.density(0.110), 1e-12 * peak);
}

TEST(WearDistribution, ANarrowBandStaysOneHump) {
    // Two bins' worth of wear (a flange band of the full sample): the smoothed wear rises to one
    // peak and falls to zero on either side. A least-squares fit rings into negative lobes and
    // positive ones beyond; with the negative ones cut to zero, every step carved the same
    // steps into the flank, which after 870 steps of the full sample had grown into an
    // overhang (a degenerate profile, rolled back at every step).
    const WearHistogram h = bumps(0.14, {{0.040, 0.0007, 1e-9}});
    const WearDistribution d(h);
    double previous = 0.0;
    bool falling = false;
    for (double s = 0.020; s < 0.060; s += 0.1e-3) {
        const double f = d.density(s);
        ASSERT_GE(f, 0.0) << "at arc " << s;
        if (f < previous) falling = true;
        if (falling) {
            ASSERT_LE(f, previous) << "a second hump at arc " << s * 1e3 << " mm";
        }
        previous = f;
    }
    EXPECT_TRUE(falling);
}

TEST(WearDistribution, SurfacesNothingTouchedStayWhereTheyAre) {
    // Wear booked on the GOST wheel's flank only (arc 40-64 mm), 50 updates: the flange back
    // (arc < 15 mm, a vertical face) keeps its points exactly. The fit's faint ringing near the
    // profile's end (1e-5 of the peak) moved them 4 nm here, and µm over thousands of coarse
    // steps, until the vertical face tipped over and the run stopped as degenerate.
    const Profile wheel = makeGostWagonWheel();
    Profile p = wheel;
    for (int step = 0; step < 50; ++step) {
        WearHistogram h(p.length(), 1e-3);
        for (std::size_t i = 0; i < h.bins(); ++i)
            if (std::abs(h.centre(i) - 0.052) < 0.012)
                h.add(h.centre(i), 2e-8 * h.width() * std::exp(-0.5 * std::pow((h.centre(i) - 0.052) / 0.003, 2)));
        const WearDistribution d(h);
        ASSERT_EQ(d.density(0.002), 0.0);
        p = wearWheelProfile(p, d, 0.475).profile;
    }
    const std::vector<Eigen::Vector2d>& after = p.points();
    for (std::size_t i = 0; i < wheel.size() && wheel.arcOfPoint(i) < 0.015; ++i)
        EXPECT_NE(std::find(after.begin(), after.end(), wheel.points()[i]), after.end()) << "point " << i << " moved";
}

TEST(ProfileWear, WheelLosesTheAccumulatedVolume) {
    const Profile wheel = makeS1002();
    const double r0 = mountWheel(wheel, WheelsetDimensions{}).radiusAtZero;
    // Wear on the tread (arc ≈ 100 mm) and on the flank (arc ≈ 45 mm), a few µm deep.
    const WearHistogram h = bumps(wheel.length(), {{0.100, 0.008, 1.5e-7}, {0.045, 0.003, 3e-8}});
    const WornProfile worn = wearWheelProfile(wheel, WearDistribution(h), r0);
    const Between b = between(wheel, worn.profile);
    const double removed = 2.0 * M_PI * (r0 - b.centroidZ) * b.area;  // Pappus
    EXPECT_NEAR(removed / h.total(), 1.0, 1e-3);
    EXPECT_NEAR(worn.appliedVolume / h.total(), 1.0, 1e-4);
    EXPECT_NEAR(worn.maxDepth, 1.5e-7 / (0.008 * std::sqrt(2.0 * M_PI)) / (2.0 * M_PI * r0), 0.1e-6);
    EXPECT_TRUE(worn.profile.diagnose().empty());
    EXPECT_EQ(worn.profile.flangeBack(), wheel.flangeBack());
}

TEST(ProfileWear, RailLosesTheAccumulatedVolume) {
    const Profile rail = make60E1();
    const double length = 100.0;
    // Crown and gauge corner wear over a 100 m section.
    const WearHistogram h = bumps(rail.length(), {{0.5 * rail.length(), 0.006, 5e-7}, {0.020, 0.003, 2e-7}});
    const WornProfile worn = wearRailProfile(rail, WearDistribution(h), length);
    const Between b = between(rail, worn.profile);
    EXPECT_NEAR(length * b.area / h.total(), 1.0, 1e-3);
    // The head's underside is multi-valued by nature: no new sections.
    EXPECT_EQ(worn.profile.diagnose().size(), rail.diagnose().size());
    EXPECT_TRUE(worn.rolledBack.empty());
}

TEST(ProfileWear, ExcessiveStepIsDetectedOrRolledBack) {
    const Profile wheel = makeS1002();
    const double r0 = mountWheel(wheel, WheelsetDimensions{}).radiusAtZero;
    // About 3 mm deep over a few millimetres of the steepest flank: it would overhang.
    const WearHistogram h = bumps(wheel.length(), {{0.049, 0.0015, 2.5e-5}, {0.100, 0.008, 1.5e-7}});
    const WearDistribution d(h, 2e-3);
    EXPECT_THROW(wearWheelProfile(wheel, d, r0), Error);
    ProfileWearOptions rollBack;
    rollBack.degeneration = DegenerationPolicy::RollBack;
    const WornProfile worn = wearWheelProfile(wheel, d, r0, rollBack);
    EXPECT_TRUE(worn.profile.diagnose().empty());
    EXPECT_FALSE(worn.rolledBack.empty());
    EXPECT_GT(worn.rolledBackVolume, 0.5 * 2.5e-5);
    EXPECT_NEAR(worn.appliedVolume + worn.rolledBackVolume, h.total(), 1e-4 * h.total());
    // The tread wear away from the flank is still applied.
    EXPECT_NEAR(*worn.profile.heightAt(0.030) - *wheel.heightAt(0.030),
                1.5e-7 * std::exp(-0.5 * std::pow((0.100 - *wheel.arcAtLateral(0.030)) / 0.008, 2)) /
                    (0.008 * std::sqrt(2.0 * M_PI)) / (2.0 * M_PI * (r0 - *wheel.heightAt(0.030))),
                2e-6);
}
