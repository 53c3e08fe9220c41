// Rail alignment: a measured rail in its instrument's coordinates (turned and shifted against
// the reference) is put back onto the reference by the unworn field side of its head, so that
// W1–W4 read the wear and not the instrument.

#include <gtest/gtest.h>

#include <cmath>

#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/wear/ControlParameters.h"
#include "railwear/wear/ProfileWear.h"
#include "railwear/wear/RailAlignment.h"

using namespace railwear;

namespace {

// The profile as an instrument tilted by `angle` and set off by `offset` would give it.
Profile measuredAs(const Profile& p, double angle, const Eigen::Vector2d& offset) {
    return aligned(p, RailAlignment{angle, offset});
}

// 60E1 worn on the crown (0.6 mm, σ 8 mm) and the gauge corner (2 mm, σ 4 mm along the arc):
// nothing field-side of y = 25 mm.
Profile worn60E1() {
    const Profile rail = make60E1();
    const double top = *rail.arcAtLateral(0.0), corner = *rail.arcAtLateral(-33e-3);
    return wearRailByGaussians(rail, {{top, 0.6e-3, 8e-3}, {corner, 2e-3, 4e-3}}, 0.5e-3).profile;
}

}  // namespace

TEST(RailAlignment, ANewRailMeasuredTurnedAndShiftedComesBackOntoItsReference) {
    const Profile reference = make60E1();
    const Profile measured = measuredAs(reference, 8e-3, {0.9e-3, -1.4e-3});
    // Unaligned, the instrument's 1.4 mm and 8 mrad read as wear.
    EXPECT_GT(std::abs(railControlParameters(measured, reference).W1), 1e-3);
    const RailAlignment a = alignRail(measured, reference);
    EXPECT_NEAR(a.rotation, -8e-3, 1e-7);
    EXPECT_LT(a.rms, 1e-6);
    const RailControlParameters p = railControlParameters(aligned(measured, a), reference);
    for (double w : {p.W1, p.W2, p.W3, p.W4}) EXPECT_NEAR(w, 0.0, 2e-6);
}

TEST(RailAlignment, AWornRailReadsItsOwnWearWhereverTheInstrumentStood) {
    const Profile reference = make60E1(), worn = worn60E1();
    const RailControlParameters truth = railControlParameters(worn, reference);
    ASSERT_GT(truth.W1, 0.4e-3);  // the crown and the corner are worn
    ASSERT_GT(truth.W3, 1e-3);
    const Profile measured = measuredAs(worn, -12e-3, {-2.0e-3, 3.0e-3});
    const RailControlParameters p = railControlParameters(aligned(measured, alignRail(measured, reference)), reference);
    EXPECT_NEAR(p.W1, truth.W1, 3e-6);
    EXPECT_NEAR(p.W2, truth.W2, 3e-6);
    EXPECT_NEAR(p.W3, truth.W3, 3e-6);
    EXPECT_NEAR(p.W4, truth.W4, 3e-6);
}

TEST(RailAlignment, AMeasurementThatMissesTheFieldSideIsAnError) {
    const Profile reference = make60E1();
    std::vector<Eigen::Vector2d> gaugeHalf;
    for (const Eigen::Vector2d& q : reference.points())
        if (q.x() < 15e-3) gaugeHalf.push_back(q);
    const Profile measured(ProfileKind::Rail, gaugeHalf, "gauge half");
    try {
        alignRail(measured, reference);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("does not cover the alignment window"), std::string::npos) << e.what();
    }
}
