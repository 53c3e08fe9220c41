// Rigid wheelset contact geometry against closed-form solutions (cone on a crowned rail, two
// circles, yawed cone) and against CONTACT's results for the Manchester benchmark.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "TestData.h"
#include "railwear/contact/Conicity.h"
#include "railwear/contact/ProfileIO.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/contact/WheelsetContactGeometry.h"

using namespace railwear;

namespace {

// Wheel whose radius falls by γ per metre outwards from the datum (profile z = γ y).
Profile cone(double gamma) {
    std::vector<Eigen::Vector2d> pts;
    for (double y = -0.070; y <= 0.0600001; y += 0.5e-3) pts.emplace_back(y, gamma * y);
    Profile p(ProfileKind::Wheel, pts, "cone");
    p.setFlangeBack(-0.070);
    return p;
}

// Convex circular arc of radius r; wheels bulge downwards (centre above), rails upwards.
Profile circle(ProfileKind kind, double r, double halfAngle) {
    std::vector<Eigen::Vector2d> pts;
    const int n = 1200;
    for (int i = 0; i <= n; ++i) {
        const double a = -halfAngle + 2.0 * halfAngle * i / n;
        const double z = kind == ProfileKind::Rail ? -r + r * std::cos(a) : r - r * std::cos(a);
        pts.emplace_back(r * std::sin(a), z);
    }
    Profile p(kind, pts, "circle");
    if (kind == ProfileKind::Wheel) p.setFlangeBack(-0.070);
    return p;
}

// Rails laid vertical with their crown apex 0.75 m from the track centre.
TrackGauge apexGauge() { return {1.5, 0.0, 0.0}; }

struct Touching {
    WheelsetPose pose;
    std::array<ContactPointGeometry, 2> point;
};

Touching touching(const WheelsetContactGeometry& g, double y, double yaw, std::optional<double> roll) {
    ContactWorkspace ws;
    WheelsetContact c;
    const WheelsetPose pose = g.solveRigid(y, yaw, roll, ws);
    g.evaluate(pose, c, ws);
    Touching t{pose, {}};
    for (int s = 0; s < 2; ++s) t.point[s] = c.sides[s].points[c.sides[s].closest()].geometry;
    return t;
}

}  // namespace

TEST(ContactGeometry, ConeOnCrownedRailWithoutRollGivesTwiceGammaY) {
    const double gamma = 0.05;
    const Profile w = cone(gamma), r = circle(ProfileKind::Rail, 0.010, 0.6);
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, apexGauge());
    ContactWorkspace ws;
    WheelsetContact c;
    for (double y : {-6e-3, -2e-3, 1e-3, 4e-3, 8e-3}) {
        const WheelsetFunctions f = wheelsetFunctions(g, y, ws, c, 0.0);
        // Exact up to the resolution of the sampled surfaces (10 nm in 0.6 mm).
        EXPECT_NEAR(f.rollingRadiusDifference, 2.0 * gamma * y, 1e-8) << "y = " << y;
    }
    EXPECT_NEAR(equivalentConicity(g, 3e-3, 0.0), gamma, 1e-6);
}

TEST(ContactGeometry, ConeWithFreeRollFollowsWickensFactor) {
    // Linear theory for a cone on a crown of radius ρ with free roll: the axle tilt shifts both
    // contact points by (r0 + ρ)φ, so λ = γ·l / (l − ργ − γ r0), l = 0.75 m (apex lateral).
    const double gamma = 0.05, rho = 0.010, r0 = 0.46, l = 0.75;
    const Profile w = cone(gamma), r = circle(ProfileKind::Rail, rho, 0.6);
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, r0}, apexGauge());
    const double expected = gamma * l / (l - rho * gamma - gamma * r0);
    EXPECT_NEAR(equivalentConicity(g, 0.5e-3), expected, 2e-3 * expected);
    const Touching t = touching(g, 2e-3, 0.0, std::nullopt);
    EXPECT_NEAR(t.point[0].gap, 0.0, 1e-10);
    EXPECT_NEAR(t.point[1].gap, 0.0, 1e-10);
    EXPECT_GT(t.pose.roll, 0.0) << "the left wheel rides on a larger radius";
}

TEST(ContactGeometry, TwoCirclesTouchOnTheLineOfCentres) {
    // Wheel circle R_w = 50 mm on rail crown R_r = 100 mm, centres 0.75 m out: for a lateral
    // offset y of the centres the contact lies R_r/(R_r + R_w)·y from the rail apex, and the
    // contact angle is −asin(y/(R_r + R_w)).
    const double rw = 0.050, rr = 0.100;
    const Profile w = circle(ProfileKind::Wheel, rw, 0.7), r = circle(ProfileKind::Rail, rr, 0.45);
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, apexGauge());
    for (double y : {-9e-3, -3e-3, 0.0, 5e-3, 10e-3}) {
        const Touching t = touching(g, y, 0.0, 0.0);
        const auto& left = t.point[0];
        const auto& right = t.point[1];
        EXPECT_NEAR(left.railLateral, rr / (rr + rw) * y, 2e-6) << "y = " << y;
        EXPECT_NEAR(left.wheelLateral, -rw / (rr + rw) * y, 2e-6) << "y = " << y;
        EXPECT_NEAR(left.contactAngle, -std::asin(y / (rr + rw)), 2e-5) << "y = " << y;
        EXPECT_NEAR(right.railLateral, -rr / (rr + rw) * y, 2e-6) << "y = " << y;
        const double u = -rw / (rr + rw) * y;
        EXPECT_NEAR(left.rollingRadius, 0.46 - (rw - std::sqrt(rw * rw - u * u)), 1e-8);
    }
}

TEST(ContactGeometry, YawMovesTheContactAheadOfTheAxle) {
    // Cone with yaw ψ, no roll: the contact-locus point of profile slope γ lies at angle
    // θ = asin(γ tan ψ) on the wheel circle, so x = r sinθ cosψ − a sinψ.
    const double gamma = 0.05, yaw = 0.010;
    const Profile w = cone(gamma), r = circle(ProfileKind::Rail, 0.010, 0.6);
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, apexGauge());
    const Touching t = touching(g, 0.0, yaw, 0.0);
    for (int s = 0; s < 2; ++s) {
        const auto& p = t.point[s];
        const double side = s == 0 ? 1.0 : -1.0;
        const double theta = std::asin(side * gamma * std::tan(yaw));
        const double axial = 0.75 + p.wheelLateral;
        const double x = p.rollingRadius * std::sin(theta) * std::cos(yaw) - side * axial * std::sin(yaw);
        EXPECT_NEAR(p.longitudinal, x, 2e-6) << toString(static_cast<Side>(s));
    }
    EXPECT_LT(t.point[0].longitudinal, 0.0) << "left wheel trails when the wheelset turns left";
}

TEST(ContactGeometry, ZeroYawSearchIsTheLimitOfTheYawedOne) {
    // At zero yaw the locus takes a shorter path (no turn of the normal into the cross-section to
    // solve for); a yaw of 1e-12 rad takes the general one and moves no point by more than
    // rounding: the rigid pose, the points and their separation functions agree, tread and flange.
    const Profile w = makeS1002(), r = make60E1();
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, {1.435, 0.014, 1.0 / 40});
    ContactWorkspace ws;
    WheelsetContact upright, yawed;
    for (double y : {-4e-3, 0.0, 2.7e-3, 6.9e-3}) {
        const WheelsetPose a = g.solveRigid(y, 0.0, std::nullopt, ws), b = g.solveRigid(y, 1e-12, std::nullopt, ws);
        EXPECT_NEAR(a.z, b.z, 1e-12) << "y " << y;
        EXPECT_NEAR(a.roll, b.roll, 1e-12) << "y " << y;
        g.evaluate(a, upright, ws);
        g.evaluate({a.y, a.z, a.roll, 1e-12}, yawed, ws);
        for (int s = 0; s < 2; ++s) {
            const SideContact &p = upright.sides[s], &q = yawed.sides[s];
            ASSERT_EQ(p.count, q.count) << "y " << y;
            for (int k = 0; k < p.count; ++k) {
                const ContactPointGeometry &u = p.points[k].geometry, &v = q.points[k].geometry;
                EXPECT_NEAR(u.gap, v.gap, 1e-12);
                EXPECT_NEAR(u.contactAngle, v.contactAngle, 1e-9);
                EXPECT_NEAR(u.lateral, v.lateral, 1e-12);
                EXPECT_NEAR(u.rollingRadius, v.rollingRadius, 1e-12);
                EXPECT_NEAR(u.longitudinal, v.longitudinal, 1e-9);
                for (double eta : {-2e-3, 0.0, 1.5e-3})
                    EXPECT_NEAR(p.points[k].separation.separation(eta), q.points[k].separation.separation(eta), 1e-12);
            }
        }
    }
}

namespace {

struct ContactCase {
    double y, yaw, roll, ycpRail;
};

// CONTACT's exact-theory results (mbench_a22_subset.csv, experiment *_cntc), by side and case.
std::map<std::pair<std::string, int>, ContactCase> readContactResults(const std::string& path) {
    std::map<std::pair<std::string, int>, ContactCase> out;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::vector<std::string> f;
        for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
        if (f.size() < 7 || f[0].find("_cntc") == std::string::npos) continue;
        out[{f[1], std::stoi(f[2])}] = {std::stod(f[3]), std::stod(f[4]), std::stod(f[5]), std::stod(f[6])};
    }
    return out;
}

}  // namespace

TEST(ContactGeometry, ManchesterBenchmarkContactPositionsMatchContact) {
    RAILWEAR_REQUIRE_SHARED(results, "contact-reference/mbench_a22_subset.csv");
    RAILWEAR_REQUIRE_SHARED(wheelFile, "contact-profiles/MBench_S1002_v3.prw");
    RAILWEAR_REQUIRE_SHARED(railFile, "contact-profiles/MBench_UIC60_v3.prr");
    const Profile w = readProfile(wheelFile), r = readProfile(railFile);
    // The benchmark rail is already inclined 1:40.
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, {1.435, 0.014, 0.0});
    const auto cases = readContactResults(results);
    for (int id : {5, 9, 13}) {
        for (const std::string side : {"left", "right"}) {
            const ContactCase& c = cases.at({side, id});
            // CONTACT: y and profile positions to the right, yaw about z down.
            const Touching t = touching(g, -c.y * 1e-3, -c.yaw, c.roll);
            // With the roll prescribed, the lower wheel touches; each wheel is compared at its
            // own first contact, as CONTACT loads each wheel separately.
            const auto& p = t.point[side == "left" ? 0 : 1];
            const double ycp = (side == "left" ? -1.0 : 1.0) * p.railLateral * 1e3;
            EXPECT_NEAR(ycp, c.ycpRail, 0.5) << side << " case " << id;
            std::printf("case %2d %-5s YCP_R CONTACT %8.4f RailWear %8.4f mm (diff %+.3f)\n", id,
                        side.c_str(), c.ycpRail, ycp, ycp - c.ycpRail);
        }
    }
}

TEST(ContactGeometry, GeneratedProfilesMatchTheBenchmarkFiles) {
    RAILWEAR_REQUIRE_SHARED(wheelFile, "contact-profiles/MBench_S1002_v3.prw");
    RAILWEAR_REQUIRE_SHARED(railFile, "contact-profiles/MBench_UIC60_v3.prr");
    const Profile wf = readProfile(wheelFile), rf = readProfile(railFile);
    const Profile wg = makeS1002();
    const WheelsetDimensions dims{1.360, 0.070, 0.46};
    const TrackGauge canted{1.435, 0.014, 0.0}, inclined{1.435, 0.014, 1.0 / 40};
    const WheelsetContactGeometry files(wf, wf, rf, rf, dims, canted);
    const WheelsetContactGeometry fileRailGeneratedWheel(wg, wg, rf, rf, dims, canted);
    const Profile uic60 = makeUic60(), en60E1 = make60E1();
    const WheelsetContactGeometry generated(wg, wg, uic60, uic60, dims, inclined);
    const WheelsetContactGeometry on60E1(wg, wg, en60E1, en60E1, dims, inclined);
    ContactWorkspace ws;
    WheelsetContact c;
    auto deltaR = [&](const WheelsetContactGeometry& g, double y) {
        return wheelsetFunctions(g, y, ws, c).rollingRadiusDifference;
    };
    double worst = 0.0, worst60E1 = 0.0;
    for (double y = 0.0; y <= 6.0e-3 + 1e-9; y += 0.25e-3) {
        const double reference = deltaR(files, y);
        // The S1002 definition and the benchmark's S1002 file are the same wheel.
        EXPECT_NEAR(deltaR(fileRailGeneratedWheel, y), reference, 1e-6) << "y = " << y * 1e3;
        // The generated S1002 and UIC60 against both files: the 0.05 mm, met by far.
        EXPECT_NEAR(deltaR(generated, y), reference, 0.005e-3) << "y = " << y * 1e3;
        worst = std::max(worst, std::abs(deltaR(generated, y) - reference));
        // EN 13674-1 60E1 is another drawing: its R300 crown ends 0.27 mm sooner, its shoulders
        // lie up to 40 µm lower, which moves the right wheel's contact where it runs over the
        // shoulder (4-5 mm).
        const double tolerance = y <= 4.0e-3 + 1e-9 ? 0.05e-3 : 0.08e-3;
        EXPECT_NEAR(deltaR(on60E1, y), reference, tolerance) << "y = " << y * 1e3;
        worst60E1 = std::max(worst60E1, std::abs(deltaR(on60E1, y) - reference));
    }
    std::printf("largest delta-r difference to the benchmark files: UIC60 %.4f mm, 60E1 %.4f mm\n", worst * 1e3,
                worst60E1 * 1e3);
}
