// Contact table: lookups between nodes agree with the online search, penetration from the
// table agrees with the separation at the actual pose, and a rebuild picks up a new profile.

#include <gtest/gtest.h>

#include <tbb/parallel_for.h>

#include <cmath>

#include "railwear/contact/ContactTable.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/ProfileIO.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/contact/WheelRailContact.h"

using namespace railwear;

namespace {

struct Fixture {
    Profile wheel = makeS1002(), rail = make60E1();
    WheelsetContactGeometry geometry{wheel, wheel, rail, rail, {1.360, 0.070, 0.46}, {1.435, 0.014, 1.0 / 40}};
    ContactTable table{geometry, {15e-3, 401, {0.0, 0.010, 0.020}, 3e-3}};
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

const ContactPoint& closest(const WheelsetContact& c, Side s) {
    const SideContact& sc = c.side(s);
    return sc.points[sc.closest()];
}

void expectAgree(double y, double yaw) {
    Fixture& f = fixture();
    ContactWorkspace ws;
    WheelsetContact online, fromTable;
    const WheelsetPose pose = f.geometry.solveRigid(y, yaw, std::nullopt, ws);
    f.geometry.evaluate(pose, online, ws);
    ASSERT_TRUE(f.table.lookup(y, yaw, fromTable));
    EXPECT_NEAR(fromTable.pose.z, pose.z, 1e-6) << "y = " << y;
    EXPECT_NEAR(fromTable.pose.roll, pose.roll, 5e-6) << "y = " << y;
    for (Side s : {Side::Left, Side::Right}) {
        const auto& a = closest(online, s).geometry;
        const auto& b = closest(fromTable, s).geometry;
        const std::string at = std::string(toString(s)) + " y = " + std::to_string(y * 1e3) +
                               " yaw = " + std::to_string(yaw * 1e3);
        EXPECT_NEAR(b.gap, a.gap, 2e-6) << at;
        EXPECT_NEAR(b.railArc, a.railArc, 0.1e-3) << at;
        EXPECT_NEAR(b.contactAngle, a.contactAngle, 2e-3) << at;
        EXPECT_NEAR(b.rollingRadius, a.rollingRadius, 5e-6) << at;
        EXPECT_NEAR(b.longitudinal, a.longitudinal, 0.05e-3 + 0.02 * std::abs(a.longitudinal)) << at;
        // The blended separation function agrees across the patch region.
        const auto& sa = closest(online, s).separation;
        const auto& sb = closest(fromTable, s).separation;
        for (double eta : {-1.0e-3, -0.3e-3, 0.3e-3, 1.0e-3}) {
            if (eta < std::max(sa.lower(), sb.lower()) || eta > std::min(sa.upper(), sb.upper())) continue;
            EXPECT_NEAR(sb.at(eta).h, sa.at(eta).h, 3e-6) << at << " eta = " << eta;
        }
    }
}

}  // namespace

TEST(ContactTable, LookupBetweenNodesAgreesWithOnlineSearch) {
    // Tread contact on both wheels, away from the contact jumps of S1002/60E1.
    for (double y : {-3.913e-3, -1.2345e-3, 1.7777e-3, 3.3021e-3}) expectAgree(y, 0.0);
    // Flange contact on the left wheel.
    for (double y : {7.654e-3, 9.1234e-3}) expectAgree(y, 0.0);
}

TEST(ContactTable, LookupBetweenYawNodesAgreesWithOnlineSearch) {
    for (double yaw : {0.004, 0.013, -0.017}) {
        expectAgree(2.2e-3, yaw);
        expectAgree(8.1e-3, yaw);
    }
}

TEST(ContactTable, PenetrationMatchesSeparationAtTheActualPose) {
    // Press the wheelset 0.1 mm into the rails and roll it by 20 µrad (a dynamic pose): the
    // table's first-order interpenetration, maximised over the patch, equals the overlap the
    // online search finds at that pose.
    Fixture& f = fixture();
    ContactWorkspace ws;
    for (double y : {2.5e-3, 8.0e-3}) {
        WheelsetContact rigid, actual;
        ASSERT_TRUE(f.table.lookup(y, 0.0, rigid));
        WheelsetPose pose = rigid.pose;
        pose.z -= 0.1e-3;
        pose.roll += 2e-5;
        f.geometry.evaluate(pose, actual, ws);
        for (Side s : {Side::Left, Side::Right}) {
            const int k = rigid.side(s).closest();
            const Interpenetration p = penetration(rigid, s, k, pose);
            const SeparationView& h = rigid.side(s).points[k].separation;
            double overlap = -1.0;
            for (double eta = h.lower(); eta <= h.upper(); eta += 0.01e-3)
                overlap = std::max(overlap, p.atPoint + p.slope * eta - h.at(eta).h);
            const auto& g = closest(actual, s).geometry;
            EXPECT_NEAR(overlap, -g.gap * std::cos(g.contactAngle), 0.5e-6)
                << toString(s) << " y = " << y;
        }
    }
}

// The loads on one wheel at `pose` from a contact state (the table's aligned one, or the online
// search's at that very pose), frictionless: normal force and lateral force, track frame.
struct WheelLoads {
    double normal = 0.0, lateral = 0.0;
};

WheelLoads wheelLoads(Side side, const WheelsetContact& state, const WheelsetPose& pose) {
    ContactModel model;
    model.material.poissonRatio = 0.28;
    model.material.youngsModulus = 2.0 * 82e9 * 1.28;
    const WheelRailContact contact(model);
    RailFriction frictionless;
    frictionless.head = frictionless.gaugeSide = 0.0;
    WheelsetMotion rolling;
    rolling.velocity = {20.0, 0.0, 0.0};
    rolling.angularVelocity = {0.0, 20.0 / 0.46, 0.0};
    PatchSet patches;
    contact.solveSide(side, state, pose, rolling, frictionless, patches);
    WheelLoads l;
    for (int i = 0; i < patches.count; ++i) {
        l.normal += patches.patches[i].normalForce;
        l.lateral += patchLoad(patches.patches[i], pose).force.y();
    }
    return l;
}

TEST(ContactTable, AWheelRolledOffTheRigidRollGetsTheOnlineLoads) {
    // A rail that rolls on its own (inertial rails) leaves the wheel rolled relative to it by a
    // milliradian or more. The wheel is pressed 80 µm into its rail at that roll; the table's
    // aligned state must give the loads of the online search at the same pose. Carried to first
    // order from the table at the wheelset's own y, the roll's r·α = 0.46 mm of lateral motion
    // put the flange loads 36-53 % out at 1 mrad and 8× at 3 mrad; a lever taken as −r instead
    // of the rolled one, 30 % at 3 mrad. (Near y = 6.5 mm, where the contact jumps to the flange
    // between two nodes, the table's linear rigid pose is itself 90 µm out: not tested here.)
    Fixture& f = fixture();
    ContactWorkspace ws;
    struct Case {
        double y, roll, tolerance;
    };
    for (const Case c : {Case{0.0, -1e-3, 0.03}, Case{0.0, 1e-3, 0.03}, Case{2e-3, -1e-3, 0.03},
                         Case{2e-3, 1e-3, 0.03}, Case{4e-3, -1e-3, 0.03}, Case{4e-3, 1e-3, 0.03},
                         Case{5.5e-3, -1e-3, 0.03}, Case{5.5e-3, 1e-3, 0.03},
                         Case{7.5e-3, -1e-3, 0.04}, Case{7.5e-3, 1e-3, 0.04},
                         Case{7.5e-3, -3e-3, 0.04}, Case{7.5e-3, 3e-3, 0.04}}) {
        // The left wheel, and the right one in the mirrored pose (its own y and roll reversed).
        for (Side side : {Side::Left, Side::Right}) {
            const double mirror = side == Side::Left ? 1.0 : -1.0;
            WheelsetContact rigid, online;
            ASSERT_TRUE(f.table.lookup(mirror * c.y, 0.0, rigid));
            WheelsetPose pose = rigid.pose;
            pose.roll += mirror * c.roll;
            f.geometry.evaluate(pose, online, ws);
            pose.z -= closest(online, side).geometry.gap + 80e-6;
            f.geometry.evaluate(pose, online, ws);
            ASSERT_TRUE(f.table.lookupAligned(pose, 0.46, rigid));
            const WheelLoads table = wheelLoads(side, rigid, pose), exact = wheelLoads(side, online, pose);
            const std::string at = std::string(toString(side)) + " wheel, its y = " + std::to_string(1e3 * c.y) +
                                   " mm, roll " + std::to_string(1e3 * c.roll) + " mrad";
            ASSERT_GT(exact.normal, 5e3) << at;
            EXPECT_NEAR(table.normal / exact.normal, 1.0, c.tolerance) << at;
            EXPECT_NEAR(table.lateral, exact.lateral, c.tolerance * std::abs(exact.lateral) + 300.0) << at;
        }
    }
}

TEST(ContactTable, AlignedLookupFindsPositionsNearTheEndOfTheTable) {
    // Rolled 3 mrad towards the flange, a wheel whose aligned position lies inside the table
    // near its end is found (a first step of F/1 overshoots by the slope 1 + r·dφ/dy, about 2
    // there); rolled further, so that it lies beyond, it is not.
    Fixture& f = fixture();
    WheelsetContact c;
    const double end = f.table.lateralMax();
    ASSERT_TRUE(f.table.lookup(end - 0.3e-3, 0.0, c));
    WheelsetPose pose = c.pose;
    pose.y -= 0.46 * 3e-3;  // the same place across the rail, with 3 mrad more roll
    pose.roll += 3e-3;
    ASSERT_TRUE(f.table.lookupAligned(pose, 0.46, c));
    EXPECT_NEAR(c.pose.y, end - 0.3e-3, 1e-6);
    pose.roll += 2e-3;  // 0.9 mm further across
    EXPECT_FALSE(f.table.lookupAligned(pose, 0.46, c));
}

TEST(ContactTable, AlignedLookupIsExactAndContinuousWhereTheContactJumps) {
    // Where the rigid contact jumps to the flange (S1002 on 60E1 near y = 6.4 mm) the rigid roll
    // changes by a large step within a cell. The aligned state must still be the root of
    // y' + r·φ_rigid(y') = y + r·φ, found wherever it lies in the table and moving continuously
    // with the pose. Newton with each cell's own slope cycled between two cells there and left
    // up to 0.35 mm of mismatch in some poses and none in their neighbours (here at y = 7.75 mm,
    // roll −2 mrad, a jump of 0.11 mm in y' for 2 µm of y): in a worn flange's
    // two-point contact that switched a wheel's load between 25 and 650 kN.
    Fixture& f = fixture();
    const double r = 0.46;
    for (double roll : {-2e-3, -1e-3, -0.5e-3, 0.5e-3, 1e-3, 2e-3}) {
        double lastY = NAN;
        for (double y = 4e-3; y <= 9e-3; y += 2e-6) {
            const WheelsetPose pose{y, 0.0, roll, 0.0};
            WheelsetContact c;
            if (!f.table.lookupAligned(pose, r, c)) {
                lastY = NAN;
                continue;
            }
            const std::string at = "y = " + std::to_string(1e3 * y) + " mm, roll " + std::to_string(1e3 * roll) + " mrad";
            ASSERT_NEAR(c.pose.y + r * c.pose.roll, y + r * roll, 1e-9) << at;
            // F increases at least with slope 1 + r·dφ/dy > 0.5: 2 µm of y moves y' by < 4 µm.
            if (!std::isnan(lastY)) {
                ASSERT_LT(std::abs(c.pose.y - lastY), 4e-6) << at;
            }
            lastY = c.pose.y;
        }
    }
}

TEST(ContactTable, LoadsApproachANodeContinuouslyWhereTheContactWandersAcrossAFlatBasin) {
    // Near the centre S1002's contact on 60E1 jumps 10 mm across the crown between the nodes at
    // y = 0.2 and 0.3 mm: one basin, almost flat over 18 mm, whose minimum moved. Matched by the
    // distance of their minima (3 mm) the two nodes' points were two points, each faded in from
    // far apart where the other node lacked it, so that the load of a wheel pressed 80 µm in
    // fell by 8 % 0.5 µm before the node (128.4 against 117.9 kN). Matched by the floors of
    // their basins, they are one. The tread-to-flange band (6.0-6.6 mm), where a flange point
    // truly appears between two nodes, is left out (ContactTable.h, table kinks).
    Fixture& f = fixture();
    for (int n = -100; n <= 100; ++n) {
        const double y = n * 1e-4;
        if (std::abs(y) > 6.0e-3 && std::abs(y) < 6.6e-3) continue;
        double load[2];
        for (int k = 0; k < 2; ++k) {
            WheelsetContact rigid;
            ASSERT_TRUE(f.table.lookup(y - k * 0.5e-6, 0.0, rigid));
            WheelsetPose pose = rigid.pose;
            pose.z -= 80e-6;
            ASSERT_TRUE(f.table.lookupAligned(pose, 0.46, rigid));
            load[k] = wheelLoads(Side::Left, rigid, pose).normal;
        }
        EXPECT_NEAR(load[1] / load[0], 1.0, 0.01) << "node y = " << 1e3 * y << " mm";
    }
}

TEST(ContactTable, OutsideTheRangeIsReported) {
    WheelsetContact c;
    EXPECT_FALSE(fixture().table.lookup(16e-3, 0.0, c));
    EXPECT_TRUE(fixture().table.lookup(-15e-3, 0.0, c));
}

// The fixture's wheelset with its left tread lowered by `depth` (a crude worn wheel), mounted as
// the new one.
WheelsetContactGeometry leftTreadWorn(double depth) {
    const Fixture& f = fixture();
    std::vector<Eigen::Vector2d> pts = f.wheel.points();
    for (auto& p : pts)
        if (p.x() > -0.030) p.y() += depth * std::min(1.0, (p.x() + 0.030) / 0.01);
    Profile worn(ProfileKind::Wheel, pts, "worn");
    worn.setFlangeBack(-0.070);
    WheelsetContactGeometry g = f.geometry;
    g.setWheelProfile(Side::Left, worn);
    return g;
}

TEST(ContactTable, RebuildPicksUpAWornProfile) {
    // Lower the left wheel's tread by 0.5 mm (a crude worn wheel): after a rebuild the table
    // agrees with a table built from scratch for the worn wheelset.
    Fixture& f = fixture();
    const WheelsetContactGeometry g = leftTreadWorn(0.5e-3);
    ContactTable t(f.geometry, f.table.options());
    t.rebuild(g);
    const ContactTable fresh(g, f.table.options());
    WheelsetContact a, b;
    ASSERT_TRUE(t.lookup(1.0e-3, 0.0, a));
    ASSERT_TRUE(fresh.lookup(1.0e-3, 0.0, b));
    EXPECT_DOUBLE_EQ(a.pose.roll, b.pose.roll);
    EXPECT_DOUBLE_EQ(closest(a, Side::Left).geometry.rollingRadius,
                     closest(b, Side::Left).geometry.rollingRadius);
    // The worn left wheel rolls on a smaller radius (mounting kept from the new profile).
    ContactWorkspace ws;
    WheelsetContact n;
    ASSERT_TRUE(f.table.lookup(1.0e-3, 0.0, n));
    EXPECT_LT(closest(a, Side::Left).geometry.rollingRadius,
              closest(n, Side::Left).geometry.rollingRadius - 0.3e-3);
}

TEST(ContactTable, ARebuildLeavesTheRowsNoLookUpNeededForLater) {
    // After a rebuild only the first two yaw rows and those prepare() noted are recomputed; the
    // others wait for prepare(), then agree bit for bit with a table built at once, also when
    // several threads prepare the same row together.
    Fixture& f = fixture();
    const WheelsetContactGeometry g = leftTreadWorn(0.2e-3);
    const ContactTable::Options o{15e-3, 151, {0.0, 0.005, 0.010, 0.020}, 3e-3};
    const ContactTable fresh(g, o);
    ContactTable t(f.geometry, o);
    t.prepare(f.geometry, {2e-3, 0.0, 0.0, 0.007}, 0.46);  // needs the 5 and 10 mrad rows
    t.rebuild(g);
    WheelsetContact a, b;
    auto same = [&](double y, double yaw) {
        ASSERT_TRUE(t.lookup(y, yaw, a));
        ASSERT_TRUE(fresh.lookup(y, yaw, b));
        EXPECT_EQ(a.pose.roll, b.pose.roll) << "y " << y << " yaw " << yaw;
        EXPECT_EQ(closest(a, Side::Left).geometry.rollingRadius, closest(b, Side::Left).geometry.rollingRadius);
        EXPECT_EQ(closest(a, Side::Left).separation.separation(1e-3), closest(b, Side::Left).separation.separation(1e-3));
    };
    same(2e-3, 0.007);  // rebuilt at once
    EXPECT_THROW(t.lookup(2e-3, 0.015, a), Error);  // the 20 mrad row waits
    std::vector<double> rolls(8);
    tbb::parallel_for(0, 8, [&](int k) {
        t.prepare(g, {-4e-3 + k * 1e-3, 0.0, 0.0, 0.015}, 0.46);
        WheelsetContact c;
        if (t.lookup(-4e-3 + k * 1e-3, 0.015, c)) rolls[k] = c.pose.roll;
    });
    for (int k = 0; k < 8; ++k) {
        ASSERT_TRUE(fresh.lookup(-4e-3 + k * 1e-3, 0.015, b));
        EXPECT_EQ(rolls[k], b.pose.roll) << k;
    }
    same(5e-3, 0.018);
    // Needed since the last rebuild: the next one recomputes them at once.
    t.rebuild(g);
    same(-3e-3, 0.015);
}

TEST(ContactTable, ACopyHandsBackOnlyWhatItsOwnLookUpsNeeded) {
    // The wear evolutions rebuild a section's table, hand the needs of its copies back to it
    // (noteNeedsOf) and copy it to them again. A copy that took over its source's needs would
    // hand them back at every rebuild, and a row needed once would be rebuilt for ever.
    Fixture& f = fixture();
    const ContactTable::Options o{15e-3, 151, {0.0, 0.005, 0.010, 0.020}, 3e-3};
    ContactTable source(f.geometry, o);
    ContactTable copy = source;
    copy.prepare(f.geometry, {0.0, 0.0, 0.0, 0.015}, 0.46);  // the 10 and 20 mrad rows
    WheelsetContact c;
    for (int rebuild = 0; rebuild < 3; ++rebuild) {
        source.rebuild(f.geometry);
        source.noteNeedsOf(copy);
        copy = source;
        if (rebuild == 1) {
            EXPECT_TRUE(source.lookup(0.0, 0.015, c)) << "needed by the copy's look-up";
        }
    }
    EXPECT_THROW(source.lookup(0.0, 0.015, c), Error);  // needed by no look-up since
}

TEST(ContactTable, RowsAreBuiltOutwardsAsFarAsLookUpsRead) {
    // A rebuild builds a row only as far out as look-ups read since the previous one (with
    // kReadMargin to spare); prepare() builds the rest segment by segment when a look-up needs
    // it, from several threads at once, bit-equal to a table built whole. A look-up beyond what
    // is built throws (the table's ends: WheelsetTrackContact.AWheelAtTheEndOfTheTableIsClimbing).
    Fixture& f = fixture();
    const WheelsetContactGeometry g = leftTreadWorn(0.2e-3);
    const ContactTable::Options o{30e-3, 601, {0.0, 0.005, 0.010}, 3e-3};  // 0.1 mm, segments of 1 mm
    const ContactTable whole(g, o);
    ContactTable t(f.geometry, o);
    t.prepare(f.geometry, {5e-3, 0.0, 0.0, 0.0}, 0.46);
    t.rebuild(g);
    WheelsetContact a, b;
    auto same = [&](const WheelsetPose& pose) {
        ASSERT_TRUE(t.lookupAligned(pose, 0.46, a));
        ASSERT_TRUE(whole.lookupAligned(pose, 0.46, b));
        EXPECT_EQ(a.pose.y, b.pose.y) << "y " << pose.y << " roll " << pose.roll;
        EXPECT_EQ(a.pose.roll, b.pose.roll);
        EXPECT_EQ(closest(a, Side::Left).geometry.rollingRadius, closest(b, Side::Left).geometry.rollingRadius);
        EXPECT_EQ(closest(a, Side::Left).separation.separation(1e-3), closest(b, Side::Left).separation.separation(1e-3));
    };
    same({5.5e-3, 0.0, 0.0, 0.0});                        // within what the rebuild built
    EXPECT_THROW(t.lookup(-5e-3, 0.0, a), Error);         // the other side waits
    EXPECT_TRUE(t.lookup(-1.5e-3, 0.0, a));                // the centre segment is built ...
    EXPECT_THROW(t.lookupAligned({-1.5e-3, 0.0, -20e-3, 0.0}, 0.46, a), Error);  // ... but rolled, y' lies beyond
    EXPECT_FALSE(t.lookup(31e-3, 0.0, a));                // beyond the table, built or not
    // Threads building the same rows out to where their look-ups read, each along with its
    // look-up, get what the whole table gives.
    std::vector<WheelsetPose> poses;
    for (int k = 0; k < 32; ++k) poses.push_back({-20e-3 + (k % 16) * 2.7e-3, 0.0, 1e-3 * (k % 5 - 2), 0.003 * (k % 3)});
    std::vector<WheelsetPose> found(poses.size());
    tbb::parallel_for(std::size_t(0), poses.size(), [&](std::size_t k) {
        WheelsetContact c;
        if (t.lookupAligned(g, poses[k], 0.46, c)) found[k] = c.pose;
    });
    for (std::size_t k = 0; k < poses.size(); ++k) {
        ASSERT_TRUE(whole.lookupAligned(poses[k], 0.46, b));
        EXPECT_EQ(found[k].y, b.pose.y) << k;
        EXPECT_EQ(found[k].roll, b.pose.roll) << k;
        same(poses[k]);
    }
}

// A table of two wheels worn as `file` (tests/data) against the synthetic worn R65 and an R65
// on 1520 mm track, the dynamics' yaw levels, nodes `spacing` apart.
ContactTable wornWheelTable(const std::string& file, double lateralRange, double spacing = 0.1e-3) {
    const std::string data = std::string(RAILWEAR_SOURCE_DIR) + "/tests/data/";
    const Profile worn = loadProfile(data + file, ProfileKind::Wheel);
    const Profile rail = loadProfile(data + "r65-synthetic-worn.prf", ProfileKind::Rail);
    const Profile fresh = standardProfile("GOST10791");
    WheelsetContactGeometry g(fresh, fresh, rail, makeR65(), WheelsetDimensions{1.440, 0.070, 0.475},
                              TrackGauge{1.520, 0.013, 0.05});
    g.setWheelProfile(Side::Left, worn);
    g.setWheelProfile(Side::Right, worn);
    ContactTable::Options o;
    o.lateralRange = lateralRange;
    o.lateralNodes = static_cast<int>(std::lround(lateralRange / spacing)) * 2 + 1;
    o.yawNodes = {0.0, 0.005, 0.010, 0.020, 0.040};
    return ContactTable(g, o);
}

TEST(ContactTable, AWornWheelsRowsReachTheFlangeAtYaw) {
    // A wheel after 3000 km against the synthetic worn R65: next to the tread-flange kink the
    // rigid search's roll slope is nearly zero. With unlimited Newton steps the roll left for
    // radians, found no contact, and the rows at yaw 5-10 mrad ended at 8.9 mm.
    const ContactTable table = wornWheelTable("gost10791-worn-3000km.prf", 20e-3);
    WheelsetContact c;
    for (double yaw : {0.0, 0.005, 0.007, 0.010})
        for (double y = -15e-3; y <= 15e-3; y += 0.5e-3) EXPECT_TRUE(table.lookup(y, yaw, c)) << "y " << y << " yaw " << yaw;
}

TEST(ContactTable, AWornFlankKeepsTheRowsAtLargeYaw) {
    // A wheel after 20,000 km of coarse steps, its flank grooved: at yaw 20 mrad the contact
    // moves across the wheel while the rigid search has narrowed its sample window, and the
    // search gave up ("no contact between the left wheel and rail" at 13.2 mm): the 20 and
    // 40 mrad rows ended at ±13 mm, so look-ups above 10 mrad of yaw did too.
    const ContactTable table = wornWheelTable("gost10791-worn-20000km-coarse.prf", 30e-3);
    WheelsetContact c;
    for (double yaw : {0.015, 0.020, 0.040})
        for (double y = -25e-3; y <= 25e-3; y += 1e-3) EXPECT_TRUE(table.lookup(y, yaw, c)) << "y " << y << " yaw " << yaw;
}

// The steepest slope d(gap)/dy of any point of the table's rigid states at zero yaw across
// ±14.9 mm, sampled every 0.5 µm. Within a cell that keeps its number of points, a point is
// followed to the next sample's point at its place on the rail whose gap differs least (points
// of neighbouring basins come close and cross).
double steepestGapSlope(const ContactTable& table, double spacing) {
    constexpr double dy = 0.5e-6;
    double steepest = 0.0;
    WheelsetContact last, c;
    for (int k = 0; k < 4 * 14900; ++k) {
        const double y = -14.9e-3 + k * dy;
        if (!table.lookup(y, 0.0, c)) return NAN;
        const bool sameCell = k > 0 && std::floor((y + 15e-3) / spacing) == std::floor((y - dy + 15e-3) / spacing);
        for (Side s : {Side::Left, Side::Right}) {
            if (!sameCell || c.side(s).count != last.side(s).count) continue;
            for (int p = 0; p < c.side(s).count; ++p) {
                const ContactPointGeometry& now = c.side(s).points[p].geometry;
                double change = HUGE_VAL;
                for (int q = 0; q < last.side(s).count; ++q) {
                    const ContactPointGeometry& before = last.side(s).points[q].geometry;
                    if (std::abs(now.railArc - before.railArc) < 0.1e-3) change = std::min(change, std::abs(now.gap - before.gap));
                }
                if (change < HUGE_VAL) steepest = std::max(steepest, change / dy);
            }
        }
        std::swap(last, c);
    }
    return steepest;
}

TEST(ContactTable, APointThatANodeLacksFadesInAtTheSameSlopeWhateverTheNodeSpacing) {
    // Worn wheels on the synthetic worn R65: where a point is present at one node of a cell and
    // not at the other, the table fades it in across the cell from kAbsentGapSteps spacings
    // apart. That slope is a lateral stiffness of the table's own: from a fixed 1 mm it doubled
    // at half the spacing (the steepest 10 at 0.1 mm, 20 at 0.05 mm), and a wagon that sat in
    // such a cell on worn wheels derailed. Now 10 at either spacing (a touching point faded out).
    for (double spacing : {0.1e-3, 0.05e-3}) {
        const ContactTable table = wornWheelTable("gost10791-worn-20000km-coarse.prf", 15e-3, spacing);
        const double slope = steepestGapSlope(table, spacing);
        EXPECT_GT(slope, 7.0) << "nodes " << 1e3 * spacing << " mm apart: no point fades in";
        EXPECT_LT(slope, 12.0) << "nodes " << 1e3 * spacing << " mm apart";
    }
}

TEST(ContactTable, EveryPointsSeparationBlendsItsNodesWithWeightsSummingToOne) {
    // A point blended from nodes some of which hold no separation function for it (the rigid
    // search gives none for a basin too narrow for two samples): its separation blended the
    // others with weights renormalised over all of them, summing below one, and so read its
    // arcs and radius scaled down. On a flank worn 48,000 km against the synthetic worn R65,
    // 0.2 % of the points swept here at either node spacing; in the 0.05 mm tables' full run a
    // flank point at rail arc 30.6 mm read 23.6 mm (a sum of 0.768), its patch took the normal
    // of the worn rail's vertical face there and wore the flange 10 mm of arc nearer its tip.
    for (double spacing : {0.1e-3, 0.05e-3}) {
        const ContactTable table = wornWheelTable("gost10791-worn-48000km-fine.prf", 15e-3, spacing);
        WheelsetContact c;
        int points = 0, off = 0;
        for (double yaw = 0.0; yaw <= 0.0101; yaw += 0.0005)
            for (double y = -14.9e-3; y <= 14.9e-3; y += 0.0017e-3) {
                ASSERT_TRUE(table.lookup(y, yaw, c));
                for (const SideContact& side : c.sides)
                    for (int p = 0; p < side.count; ++p) {
                        const SeparationView& h = side.points[p].separation;
                        if (h.sourceCount() == 0) continue;
                        double sum = 0.0;
                        for (int i = 0; i < h.sourceCount(); ++i) sum += h.source(i).weight;
                        ++points;
                        if (std::abs(sum - 1.0) > 1e-12) ++off;
                    }
            }
        EXPECT_GT(points, 1000);
        EXPECT_EQ(off, 0) << "of " << points << " points, nodes " << 1e3 * spacing << " mm apart";
    }
}
