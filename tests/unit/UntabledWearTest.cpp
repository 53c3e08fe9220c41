// Untabled wear: the depth between a tabled wheel profile and a worn one, and a contact table
// that carries it to first order against one rebuilt on the worn profile.

#include <gtest/gtest.h>

#include <cmath>

#include "PatchSums.h"
#include "railwear/contact/ContactTable.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/contact/UntabledWear.h"
#include "railwear/contact/WheelRailContact.h"

using namespace railwear;

namespace {

// The profile worn by depth(y) [m] along its outward normal at every point (y its lateral).
template <class Depth>
Profile worn(const Profile& p, Depth depth) {
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& x = p.points()[i];
        points.push_back(x - depth(x.x()) * p.normal(p.arcOfPoint(i)));
    }
    Profile out(p.kind(), points, p.name() + " worn");
    out.setFlangeBack(p.flangeBack());
    return out;
}

}  // namespace

TEST(UntabledWear, IsZeroAgainstTheSameProfile) {
    const Profile p = makeS1002();
    const UntabledWear w(p, p);
    for (double s = 0.0; s <= p.length(); s += 0.1e-3) {
        EXPECT_LT(std::abs(w.at(s).first), 1e-15) << "s = " << s;
        EXPECT_LT(std::abs(w.at(s).second), 1e-15) << "s = " << s;
    }
}

TEST(UntabledWear, OfAUniformOffsetIsItsDepthAndItsRadialPart) {
    const Profile p = makeS1002();
    const UntabledWear w(p, worn(p, [](double) { return 30e-6; }));
    for (double s = 5e-3; s < p.length() - 5e-3; s += 1.3e-3) {
        const auto [depth, radial] = w.at(s);
        EXPECT_NEAR(depth, 30e-6, 0.02e-6) << "s = " << s;
        // The radius is r0 − z: a surface moved up by d·(−n_z) lies that much nearer the axle.
        EXPECT_NEAR(radial, -30e-6 * p.normal(s).y(), 0.02e-6) << "s = " << s;
    }
}

// S1002 on 60E1 at 1:40, the wheels worn on the tread by a 40 µm bell 20 mm wide: a table
// built on the new wheels with the wear untabled gives the patches of one rebuilt on the worn
// wheels, where the new table alone is 40 µm off in an approach of about 80 µm.
TEST(UntabledWear, TableCarriesItLikeARebuiltTable) {
    const Profile wheel = makeS1002(), rail = make60E1();
    const double datum = *wheel.flangeBack() + 0.070;
    const Profile w = worn(wheel, [&](double y) { return 40e-6 * std::exp(-std::pow((y - datum) / 10e-3, 2)); });
    const WheelsetContactGeometry fresh{wheel, wheel, rail, rail, {1.360, 0.070, 0.46}, {1.435, 0.014, 1.0 / 40}};
    WheelsetContactGeometry rebuiltGeometry = fresh;
    rebuiltGeometry.setWheelProfile(Side::Left, w);
    rebuiltGeometry.setWheelProfile(Side::Right, w);
    const ContactTable::Options options{6e-3, 121, {0.0}, 3e-3};
    const ContactTable untabled{fresh, options}, rebuilt{rebuiltGeometry, options};
    ContactTable carried = untabled;
    carried.setUntabledWear(UntabledWear(wheel, w), UntabledWear(wheel, w));

    const WheelRailContact model{ContactModel{}};
    WheelsetMotion motion;
    motion.velocity = {20.0, 0.02, 0.0};
    motion.angularVelocity = {0.0, 20.0 / 0.46 * (1.0 - 2e-3), 0.0};
    const std::array<RailFriction, 2> friction{};
    for (double y : {-3.1e-3, -1.0e-3, 0.4e-3, 2.6e-3, 4.2e-3}) {
        WheelsetContact state;
        ASSERT_TRUE(rebuilt.lookup(y, 0.0, state));
        WheelsetPose pose = state.pose;
        pose.z -= 80e-6;  // pressed onto the rails
        pose.roll += 0.02e-3;  // 15 µm up on the left wheel
        std::array<PatchSet, 3> out;  // rebuilt, carried, untabled
        const std::array<const ContactTable*, 3> tables{&rebuilt, &carried, &untabled};
        for (int t = 0; t < 3; ++t) {
            ASSERT_TRUE(tables[t]->lookupAligned(pose, 0.46, state));
            model.solve(state, pose, motion, friction, out[t]);
        }
        for (Side side : {Side::Left, Side::Right}) {
            auto sum = [&](const PatchSet& set, double ContactPatch::*field) { return test::sideSum(set, side, field); };
            const double n = sum(out[0], &ContactPatch::normalForce), fx = sum(out[0], &ContactPatch::forceX);
            const std::string at = std::string(toString(side)) + " y = " + std::to_string(y * 1e3) + " mm";
            const double fy = sum(out[0], &ContactPatch::forceEta);
            ASSERT_GT(n, 20e3) << at;
            // Seen: N within 0.1 %, F_x 0.11 % (its creepage through the radius: 40 µm of it is
            // 4 % of F_x), F_η 0.4 % (5.5 % with the patch frame at the tabled point's angle, not
            // turned to the rail's where the worn wheel touches: the spin of a few milliradians);
            // the new table alone is 9–84 % off in N, 6–64 % in F_η.
            EXPECT_NEAR(sum(out[1], &ContactPatch::normalForce), n, 0.0025 * n) << at;
            EXPECT_NEAR(sum(out[1], &ContactPatch::forceX), fx, 0.005 * std::abs(fx)) << at;
            EXPECT_NEAR(sum(out[1], &ContactPatch::forceEta), fy, 0.01 * std::abs(fy)) << at;
            EXPECT_GT(std::abs(sum(out[2], &ContactPatch::normalForce) - n), 0.08 * n) << at << ": the wear matters";
            // The patch frames, turned to the rail's normal where the worn wheel touches: seen within
            // 0.34 mrad of the rebuilt table's, where the new table's are 2.3–9 mrad off.
            auto heaviest = [&](const PatchSet& set) {
                const ContactPatch* best = nullptr;
                for (int k = 0; k < set.count; ++k)
                    if (set.patches[k].side == side && (!best || set.patches[k].normalForce > best->normalForce)) best = &set.patches[k];
                return *best;
            };
            const double angle = heaviest(out[0]).contactAngle;
            EXPECT_NEAR(heaviest(out[1]).contactAngle, angle, 0.5e-3) << at;
            EXPECT_GT(std::abs(heaviest(out[2]).contactAngle - angle), 2e-3) << at << ": the wear turns the patch";
        }
    }
}
