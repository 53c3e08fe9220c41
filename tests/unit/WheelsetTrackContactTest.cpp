// A wheelset's contact on the track in Ground coordinates: the pose relative to a canted,
// curving track frame is recovered exactly, each wheel is looked up against its own displaced
// rail, rails rolled by the cross-level with the wheelset give the level contact turned, and
// leaving the table or the section is a clear error.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <utility>

#include "PatchSums.h"
#include "TestData.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/track/WheelsetTrackContact.h"

using namespace railwear;

namespace {

// A curve after 10 m of tangent: transitions, a 100 m arc of the radius, cant and widening.
CurveParameters curve(double radius, double cant, double widening, double transition) {
    CurveParameters c;
    c.leadTangent = 10.0;
    c.entryTransition = transition;
    c.arc = 100.0;
    c.radius = radius;
    c.cant = cant;
    c.exitTransition = transition;
    c.gaugeWidening = widening;
    return c;
}

std::shared_ptr<Track> cantedCurve(Irregularities irregularities = {}) {
    const CurveParameters c = curve(-500.0, 0.150, 0.004, 40.0);
    const Profile rail = make60E1();
    return std::make_shared<Track>(Track{TrackLayout::curves({c}, 250.0),
                                         Rails{rail, rail, {1.435, 0.014, 1.0 / 40}, {}},
                                         std::move(irregularities), TrackModel::RigidRails, {}});
}

// Ground transform of a wheelset at `pose` relative to the track frame at s.
std::pair<Eigen::Matrix3d, Eigen::Vector3d> inGround(const Track& t, double s, const WheelsetPose& pose) {
    const TrackPoint p = t.layout.at(s);
    const Eigen::Matrix3d R = p.rotation() * (Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()) *
                                              Eigen::AngleAxisd(pose.roll, Eigen::Vector3d::UnitX()) *
                                              Eigen::AngleAxisd(1.234, Eigen::Vector3d::UnitY()))  // spin
                                                 .toRotationMatrix();
    return {R, p.origin() + p.rotation() * Eigen::Vector3d(0.0, pose.y, pose.z)};
}

}  // namespace

TEST(WheelsetTrackContact, PoseInACantedCurveRoundTrips) {
    const auto track = cantedCurve();
    const WheelsetPose pose{2.5e-3, 0.4571, -1.5e-3, 4e-3};
    for (double s : {5.0, 30.0, 100.0, 170.0}) {
        const auto [R, p] = inGround(*track, s, pose);
        const TrackPlacement placed = placeOnTrack(track->layout, R, p, s + 0.5);
        EXPECT_NEAR(placed.s, s, 1e-8);
        EXPECT_NEAR(placed.pose.y, pose.y, 1e-9);
        EXPECT_NEAR(placed.pose.z, pose.z, 1e-9);
        EXPECT_NEAR(placed.pose.roll, pose.roll, 1e-12);
        EXPECT_NEAR(placed.pose.yaw, pose.yaw, 1e-12);
        EXPECT_NEAR(placeOnTrack(track->layout, R, p, NAN).s, s, 1e-8);  // without a guess
    }
}

TEST(WheelsetTrackContact, EachWheelMeetsItsOwnDisplacedRail) {
    // The left rail displaced 1 mm to the left and 0.5 mm down, the right one 1 mm up.
    const std::string path = test::scratchFile("irregularities-constant.csv");
    {
        std::ofstream f(path);
        f << "s_m,left_lateral_mm,left_vertical_mm,right_lateral_mm,right_vertical_mm\n";
        for (int i = 0; i <= 250; ++i) f << i << ",1.0,-0.5,0.0,1.0\n";
    }
    const auto track = cantedCurve(Irregularities::read(path));
    const Profile wheel = makeS1002();
    const WheelsetTrackContact contact(track, wheel, wheel, {1.360, 0.070, 0.46}, ContactModel{});
    const WheelsetPose pose{2e-3, 0.46, 0.0, 0.0};
    const double s = 100.0;  // in the arc: widening 4 mm
    const auto [R, p] = inGround(*track, s, pose);
    WheelsetTrackGeometry g;
    contact.locate(R, p, s, g);
    // Each rail shifted laterally by its irregularity and half the widening, both by the level
    // (0.25 mm), rolled by the cross-level (-1.5 mm over the cant base) about the track centre.
    const double roll = -1.5e-3 / cantBase(track->rails.gauge), level = 0.25e-3;
    const double lateral[2] = {1e-3 + 2e-3, -2e-3};
    for (int k = 0; k < 2; ++k) {
        const double dy = pose.y - lateral[k], dz = pose.z - level;
        EXPECT_NEAR(g.railPose[k].y, std::cos(roll) * dy + std::sin(roll) * dz, 1e-9) << k;
        EXPECT_NEAR(g.railPose[k].z, -std::sin(roll) * dy + std::cos(roll) * dz, 1e-9) << k;
        EXPECT_NEAR(g.railPose[k].roll, -roll, 1e-12) << k;
    }
    // The left contact is the table's where the left wheel lies across the left rail.
    WheelsetContact direct;
    ASSERT_TRUE(contact.table().lookupAligned(g.railPose[0], 0.46, direct));
    const SideContact& left = g.contact[0].side(Side::Left);
    ASSERT_EQ(left.count, direct.side(Side::Left).count);
    EXPECT_NEAR(left.points[0].geometry.railLateral, direct.side(Side::Left).points[0].geometry.railLateral, 1e-9);
}

TEST(WheelsetTrackContact, AWheelsetRolledWithTheCrossLevelSeesLevelRails) {
    // 6 mm of cross-level: the rails and a wheelset rolled with them about the track centre are
    // the level case turned rigidly about the track's x axis — the same contact, the loads turned.
    const std::string path = test::scratchFile("irregularities-crosslevel.csv");
    {
        std::ofstream f(path);
        f << "s_m,left_lateral_mm,left_vertical_mm,right_lateral_mm,right_vertical_mm\n";
        for (int i = 0; i <= 250; ++i) f << i << ",0.0,3.0,0.0,-3.0\n";
    }
    const auto level = cantedCurve(), canted = cantedCurve(Irregularities::read(path));
    const Profile wheel = makeS1002();
    const WheelsetDimensions dims{1.360, 0.070, 0.46};
    const WheelsetTrackContact flat(level, wheel, wheel, dims, ContactModel{}), rolled(canted, wheel, wheel, dims, ContactModel{});
    const double s = 5.0;  // on the tangent
    WheelsetPose pose{3e-3, 0.46, 0.0, 1e-3};
    WheelsetTrackGeometry g0, g1;
    {
        WheelsetContact c;
        ASSERT_TRUE(flat.table().lookup(pose.y, pose.yaw, c));
        pose.z = c.pose.z - 0.1e-3;  // 0.1 mm into both rails
        pose.roll = c.pose.roll;
    }
    const auto [R0, p0] = inGround(*level, s, pose);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(6e-3 / cantBase(level->rails.gauge), Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d track = level->layout.at(s).rotation();
    const Eigen::Vector3d centre = level->layout.at(s).origin();
    const Eigen::Matrix3d R1 = track * turn * track.transpose() * R0;
    const Eigen::Vector3d p1 = centre + track * turn * track.transpose() * (p0 - centre);
    flat.locate(R0, p0, s, g0);
    rolled.locate(R1, p1, s, g1);
    for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(g1.railPose[k].y, g0.railPose[k].y, 1e-10) << k;
        EXPECT_NEAR(g1.railPose[k].z, g0.railPose[k].z, 1e-10) << k;
        EXPECT_NEAR(g1.railPose[k].roll, g0.railPose[k].roll, 1e-12) << k;
    }
    const double v = 20.0;
    PatchSet a, b;
    WheelsetLoads la, lb;
    flat.solve(g0, track * Eigen::Vector3d(v, 0, 0), R0.col(1) * (v / 0.46), a, la);
    rolled.solve(g1, track * Eigen::Vector3d(v, 0, 0), R1.col(1) * (v / 0.46), b, lb);
    ASSERT_EQ(a.count, b.count);
    ASSERT_GE(a.count, 2);
    for (int i = 0; i < a.count; ++i) EXPECT_NEAR(b.patches[i].normalForce, a.patches[i].normalForce, 1e-6 * a.patches[i].normalForce);
    for (int k = 0; k < 2; ++k) {
        const Eigen::Vector3d expected = track * turn * track.transpose() * la.wheel[k].force;
        EXPECT_LT((lb.wheel[k].force - expected).norm(), 1e-6 * expected.norm()) << k;
    }
    EXPECT_GT(la.wheel[0].force.norm(), 1e3);  // loaded: kN
}

TEST(WheelsetTrackContact, LeavingTheTableOrTheSectionIsAnError) {
    const auto track = cantedCurve();
    const Profile wheel = makeS1002();
    const WheelsetTrackContact contact(track, wheel, wheel, {1.360, 0.070, 0.46}, ContactModel{});
    WheelsetTrackGeometry g;
    const auto [R, p] = inGround(*track, 100.0, {35e-3, 0.46, 0.0, 0.0});
    try {
        contact.locate(R, p, 100.0, g);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("beyond the contact table"), std::string::npos) << e.what();
    }
    const Eigen::Vector3d beyond(-3.0, 0.0, 0.46);
    EXPECT_THROW(contact.locate(Eigen::Matrix3d::Identity(), beyond, 0.0, g), Error);
}

TEST(WheelsetTrackContact, AWheelsetFlangingInAWidenedCurveIsOnTheTable) {
    // GOST 10791 wheels on R65 rails, 1520 mm track widened by 10 mm in a 350 m curve to the
    // right: flanging on the outer (left) rail with 3 mm of flange wear, the wheelset lies
    // 21 mm off the inner rail's centred position. The table must reach it (at ±20 mm the
    // full wheel-wear sample stopped at 12,000 km with a "climbing" wheel that was flanging).
    const CurveParameters c = curve(-350.0, 0.100, 0.010, 50.0);
    const Profile rail = makeR65(), wheel = makeGostWagonWheel();
    const auto track = std::make_shared<Track>(Track{TrackLayout::curves({c}, 250.0),
                                                     Rails{rail, rail, {1.520, 0.013, 1.0 / 20}, {}},
                                                     Irregularities{}, TrackModel::RigidRails, {}});
    const WheelsetTrackContact contact(track, wheel, wheel, {1.440, 0.070, 0.475}, ContactModel{});
    // First flange contact of the left wheel, relative to its rail.
    WheelsetContact rigid;
    double flange = 0.0;
    for (double y = 0.0; y < 15e-3 && flange == 0.0; y += 0.1e-3) {
        ASSERT_TRUE(contact.table().lookup(y, 0.0, rigid));
        const SideContact& left = rigid.side(Side::Left);
        for (int k = 0; k < left.count; ++k)
            if (left.points[k].geometry.contactAngle > 0.8 && left.points[k].geometry.gap < 1e-6) flange = y;
    }
    ASSERT_GT(flange, 5e-3);
    ASSERT_TRUE(contact.table().lookup(flange, 0.0, rigid));
    WheelsetPose pose = rigid.pose;
    pose.y += 5e-3 + 3e-3;  // the left rail lies 5 mm to the left; 3 mm further, as a worn flange lets it
    const double s = 100.0;   // in the arc
    const auto [R, p] = inGround(*track, s, pose);
    WheelsetTrackGeometry g;
    ASSERT_NO_THROW(contact.locate(R, p, s, g));
    EXPECT_GT(g.railPose[1].y, 20.5e-3);
    EXPECT_FALSE(contact.climbing(g).has_value()) << *contact.climbing(g);
}

TEST(WheelsetTrackContact, AWheelAtTheEndOfTheTableIsClimbing) {
    // Centred the wheelset is not climbing; 0.2 mm inside the table's end it is, on the side
    // it is displaced to (y < 0: to the right, so the right wheel rides up).
    const auto track = cantedCurve();
    const Profile wheel = makeS1002();
    const WheelsetTrackContact contact(track, wheel, wheel, {1.360, 0.070, 0.46}, ContactModel{});
    // The same after a rebuild that left the rows' outer segments for later: locating a wheelset
    // builds its table out far enough to find the ends it is near.
    WheelsetTrackContact rebuilt(track, wheel, wheel, {1.360, 0.070, 0.46}, ContactModel{});
    rebuilt.setWheelProfiles(wheel, wheel);
    for (const WheelsetTrackContact* c : {&contact, &std::as_const(rebuilt)}) {
        WheelsetTrackGeometry g;
        auto at = [&](double y) {
            // At its rigid roll: where the wheel lies across its rail depends on the roll.
            WheelsetContact rigid;
            EXPECT_TRUE(contact.table().lookup(y, 0.0, rigid));
            const auto [R, p] = inGround(*track, 5.0, rigid.pose);  // on the tangent: no widening
            c->locate(R, p, 5.0, g);
            return c->climbing(g);
        };
        EXPECT_FALSE(at(0.0).has_value());
        const auto right = at(contact.table().lateralMin() + 0.2e-3);
        ASSERT_TRUE(right.has_value());
        EXPECT_NE(right->find("right wheel is climbing"), std::string::npos) << *right;
        const auto left = at(contact.table().lateralMax() - 0.2e-3);
        ASSERT_TRUE(left.has_value());
        EXPECT_NE(left->find("left wheel is climbing"), std::string::npos) << *left;
    }
    EXPECT_EQ(rebuilt.table().lateralMin(), contact.table().lateralMin());
    EXPECT_EQ(rebuilt.table().lateralMax(), contact.table().lateralMax());
}

TEST(WheelsetTrackContact, ATableBuiltAsLookUpsNeedItLooksUpAsOneBuiltWhole) {
    // Out to both ends of the table (where a wheel climbs off its rail, at each yaw row its own
    // distance out), at yaws between the rows and rolled off the rigid roll both ways: a table
    // whose rows are built as the look-ups reach them finds what the table built whole finds,
    // bit for bit, also where one of the two yaw rows read ends sooner than the other.
    const auto track = cantedCurve();
    const Profile wheel = makeS1002();
    const WheelsetDimensions dims{1.360, 0.070, 0.46};
    const WheelsetTrackContact whole(track, wheel, wheel, dims, ContactModel{});
    WheelsetTrackContact growing(track, wheel, wheel, dims, ContactModel{});
    growing.setWheelProfiles(wheel, wheel);  // a rebuild no look-up needed more of: the centres
    int found = 0, off = 0;
    for (double yaw : {0.0, 3e-3, 7e-3, 15e-3, -30e-3})
        for (double roll : {-4e-3, 0.0, 4e-3})
            for (double y = -31e-3; y <= 31e-3; y += 0.37e-3) {
                const WheelsetPose pose{y, 0.0, roll, yaw};
                WheelsetContact a, b;
                const bool inA = growing.table().lookupAligned(growing.geometry(), pose, 0.46, a);
                ASSERT_EQ(inA, whole.table().lookupAligned(pose, 0.46, b)) << "y " << y << " yaw " << yaw << " roll " << roll;
                (inA ? found : off)++;
                if (!inA) continue;
                EXPECT_EQ(a.pose.y, b.pose.y);
                EXPECT_EQ(a.pose.roll, b.pose.roll);
                EXPECT_EQ(a.side(Side::Left).count, b.side(Side::Left).count);
            }
    EXPECT_GT(off, 20);  // the ends are reached
    EXPECT_GT(found, 1000);
    EXPECT_EQ(growing.table().lateralMin(), whole.table().lateralMin());
    EXPECT_EQ(growing.table().lateralMax(), whole.table().lateralMax());
}

TEST(WheelsetTrackContact, SectionsLayingTheSameRailsShareOneTable) {
    // A tangent and a canted, widened curve on the same rails: a contact on the curve made from
    // the tangent's, and worn wheels taken over with their table, give the very look-ups of a
    // contact that built its own; worn rails come along with a table. Other rails are refused.
    ContactTable::Options o;
    o.lateralRange = 10e-3;
    o.lateralNodes = 101;
    o.yawNodes = {0.0, 0.010};
    const Profile rail = make60E1(), wheel = makeS1002();
    const WheelsetDimensions dims{1.360, 0.070, 0.46};
    const auto curved = cantedCurve();
    const auto tangent = std::make_shared<Track>(Track{TrackLayout::tangent(250.0), curved->rails, Irregularities{},
                                                       TrackModel::RigidRails, {}});
    std::vector<Eigen::Vector2d> pts = wheel.points();
    for (auto& p : pts)  // the tread 0.3 mm down
        if (p.x() > -0.030) p.y() += 0.3e-3 * std::min(1.0, (p.x() + 0.030) / 0.01);
    Profile worn(ProfileKind::Wheel, pts, "worn");
    worn.setFlangeBack(-0.070);

    WheelsetTrackContact onTangent(tangent, wheel, wheel, dims, ContactModel{}, o);
    WheelsetTrackContact onCurve(curved, onTangent);
    WheelsetTrackContact own(curved, wheel, wheel, dims, ContactModel{}, o);
    auto sameLookups = [&](const WheelsetTrackContact& a, const WheelsetTrackContact& b) {
        for (double y : {-6e-3, 0.0, 2.5e-3, 7e-3})
            for (double yaw : {0.0, 4e-3}) {
                WheelsetContact ca, cb;
                for (const WheelsetTrackContact* c : {&a, &b}) c->table().prepare(c->geometry(), {y, 0.0, 0.0, yaw}, 0.46);
                ASSERT_TRUE(a.table().lookup(y, yaw, ca));
                ASSERT_TRUE(b.table().lookup(y, yaw, cb));
                EXPECT_EQ(ca.pose.roll, cb.pose.roll) << "y " << y << " yaw " << yaw;
                EXPECT_EQ(ca.pose.z, cb.pose.z);
                for (Side s : {Side::Left, Side::Right}) {
                    ASSERT_EQ(ca.side(s).count, cb.side(s).count);
                    for (int k = 0; k < ca.side(s).count; ++k) {
                        const ContactPoint &pa = ca.side(s).points[k], &pb = cb.side(s).points[k];
                        EXPECT_EQ(pa.geometry.rollingRadius, pb.geometry.rollingRadius);
                        // The separation functions come along.
                        for (double eta : {-2e-3, 0.0, 1.5e-3})
                            EXPECT_EQ(pa.separation.separation(eta), pb.separation.separation(eta));
                    }
                }
            }
    };
    sameLookups(onCurve, own);
    EXPECT_TRUE(onCurve.sharesRailsWith(own));

    onTangent.setWheelProfiles(worn, worn);
    onCurve.setWheelProfilesFrom(onTangent);
    own.setWheelProfiles(worn, worn);
    sameLookups(onCurve, own);
    WheelsetContact n, w;
    ASSERT_TRUE(WheelsetTrackContact(curved, wheel, wheel, dims, ContactModel{}, o).table().lookup(0.0, 0.0, n));
    ASSERT_TRUE(onCurve.table().lookup(0.0, 0.0, w));
    EXPECT_LT(w.side(Side::Left).points[0].geometry.rollingRadius, n.side(Side::Left).points[0].geometry.rollingRadius - 0.2e-3);

    // Worn rails come along: a contact made from one whose rails wore (setRailProfiles) looks up
    // as that one does, not as one on the track's new rails.
    std::vector<Eigen::Vector2d> head = rail.points();
    for (auto& p : head) p.y() -= 0.2e-3 * std::exp(-std::pow(p.x() / 0.015, 2));  // the crown 0.2 mm down
    const Profile wornRail(ProfileKind::Rail, head, "worn rail");
    own.setRailProfiles(wornRail, wornRail);
    WheelsetTrackContact fromWorn(tangent, own);
    sameLookups(fromWorn, own);
    WheelsetContact onNew, onWorn;  // the same worn wheels on the new rails, and on the worn ones
    ASSERT_TRUE(onCurve.table().lookup(0.0, 0.0, onNew));
    ASSERT_TRUE(fromWorn.table().lookup(0.0, 0.0, onWorn));
    EXPECT_GT(onNew.pose.z - onWorn.pose.z, 0.1e-3);  // 0.12 mm: the contact lies off the crown

    const auto otherRails = std::make_shared<Track>(Track{TrackLayout::tangent(250.0),
                                                          Rails{makeR65(), rail, curved->rails.gauge, {}},
                                                          Irregularities{}, TrackModel::RigidRails, {}});
    EXPECT_THROW(WheelsetTrackContact(otherRails, onTangent), Error);
    const auto otherGauge = std::make_shared<Track>(Track{TrackLayout::tangent(250.0),
                                                          Rails{rail, rail, {1.440, 0.014, 1.0 / 40}, {}},
                                                          Irregularities{}, TrackModel::RigidRails, {}});
    EXPECT_THROW(WheelsetTrackContact(otherGauge, onTangent), Error);
    WheelsetTrackContact onOther(otherRails, wheel, wheel, dims, ContactModel{}, o);
    EXPECT_FALSE(onOther.sharesRailsWith(onTangent));
    EXPECT_THROW(onOther.setWheelProfilesFrom(onTangent), Error);
}

TEST(WheelsetTrackContact, TheDefaultTableBlendsBetweenItsNodesNearAnOnlineSearch) {
    // GOST 10791 on R65 at 1:20 (the sample's), pressed 60 µm at poses between the table's nodes
    // out to flange contact, at three yaws: the patches of the table's blended rigid state
    // against those of the online search at the same pose. Seen: the frictional power
    // (the wear's source) within 0.15 % on average, 0.7 % of the wheels more than 2 % off (with
    // nodes every 0.1 mm, the default before, 0.36 % and 3.4 %; on worn wheels on a worn rail in
    // the sample's R350 curve 0.34 % and 2.7 %, against 0.87 % and 7.6 % at 0.1 mm).
    const Profile wheel = makeGostWagonWheel(), rail = makeR65();
    const WheelsetContactGeometry geometry{wheel, wheel, rail, rail, {1.440, 0.070, 0.475}, {1.520, 0.013, 1.0 / 20}};
    const ContactTable table{geometry, WheelsetTrackContact::defaultTableOptions()};
    const WheelRailContact model{ContactModel{}};
    const std::array<RailFriction, 2> friction{};
    WheelsetMotion motion;  // 50 km/h, 0.1 % longitudinal creepage
    motion.velocity = {13.9, 0.0, 0.0};
    motion.angularVelocity = {0.0, 13.9 / 0.475 * (1.0 - 1e-3), 0.0};
    ContactWorkspace ws;
    WheelsetContact online;
    geometry.prepare(online);
    double power = 0.0, error = 0.0;
    int wheels = 0, off = 0;
    for (double yaw : {0.0, -3e-3, -6e-3})
        for (double y = -24e-3; y <= 24e-3; y += 0.2373e-3) {
            WheelsetContact tabled;
            ASSERT_TRUE(table.lookup(y, yaw, tabled));
            WheelsetPose pose = tabled.pose;
            pose.z -= 60e-6;
            PatchSet a, b;
            ASSERT_TRUE(table.lookupAligned(pose, 0.475, tabled));
            model.solve(tabled, pose, motion, friction, a);
            geometry.evaluate(pose, online, ws);
            model.solve(online, pose, motion, friction, b);
            for (Side side : {Side::Left, Side::Right}) {
                const double pa = test::sideSum(a, side, &ContactPatch::frictionalPower);
                const double pb = test::sideSum(b, side, &ContactPatch::frictionalPower);
                ASSERT_GT(pb, 0.0) << "y " << y << " yaw " << yaw;
                power += pb;
                error += std::abs(pa - pb);
                ++wheels;
                if (std::abs(pa - pb) > 0.02 * pb) ++off;
            }
        }
    EXPECT_LT(error / power, 0.0025) << "mean error of the frictional power";
    EXPECT_LT(off, 0.015 * wheels) << off << " of " << wheels;
}
