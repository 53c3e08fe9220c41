// The wear depth along the reference's normal (WearDepth.h): exact for concentric arcs, even
// where the profile is near vertical, and the inverse of the rail profile update (δ = w/(L·h)),
// so that the depth integrated along the profile gives back the worn volume.

#include <gtest/gtest.h>

#include <cmath>

#include "railwear/contact/StandardProfiles.h"
#include "railwear/wear/ProfileWear.h"
#include "railwear/wear/WearDepth.h"

using namespace railwear;

namespace {

// A rail-like arc of radius r about (0, −0.02) from 80° on the gauge side to 80° on the field side.
Profile arc(double r) {
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i <= 320; ++i) {
        const double a = (-80.0 + 0.5 * i) * M_PI / 180.0;
        p.emplace_back(r * std::sin(a), r * std::cos(a) - 0.02);
    }
    return Profile(ProfileKind::Rail, p, "arc");
}

}  // namespace

TEST(WearDepth, ConcentricArcsAreUniformlyDeepEvenWhereSteep) {
    const Profile reference = arc(0.020), worn = arc(0.0195);
    const auto d = wearDepth(reference, worn);
    ASSERT_GT(d.size(), 0.95 * reference.length() / 0.5e-3);
    for (const DepthSample& x : d) EXPECT_NEAR(x.depth, 0.5e-3, 1e-7) << "at arc " << x.arc;
    // At 80° the lateral comparison (height at equal y) would give 0.5 mm / cos 80° ≈ 2.9 mm.
}

TEST(WearDepth, InvertsTheRailProfileUpdateAndGivesBackTheVolume) {
    const Profile rail = makeR65();
    const double length = 1.0;  // [m] of track: tens of micrometres deep
    WearHistogram h(rail.length(), 1e-3);
    for (std::size_t i = 0; i < h.bins(); ++i)
        for (const auto& [c, w, v] : {std::array<double, 3>{0.5 * rail.length(), 0.006, 5e-7}, {0.020, 0.003, 2e-7}})
            h.add(h.centre(i), v * h.width() * std::exp(-0.5 * std::pow((h.centre(i) - c) / w, 2)) /
                                   (w * std::sqrt(2.0 * M_PI)));
    const WearDistribution wear(h);
    const WornProfile worn = wearRailProfile(rail, wear, length);
    const auto d = wearDepth(rail, worn.profile);
    ASSERT_GT(d.size(), 0.99 * rail.length() / 0.5e-3);  // every normal meets the worn rail
    double volume = 0.0, peak = 0.0;
    for (const DepthSample& x : d) {
        EXPECT_NEAR(x.depth, wear.density(x.arc) / length, 2e-7) << "at arc " << x.arc;
        volume += x.depth * 0.5e-3 * length;
        peak = std::max(peak, x.depth);
    }
    EXPECT_GT(peak, 25e-6);
    EXPECT_NEAR(volume / h.total(), 1.0, 5e-3);
}
