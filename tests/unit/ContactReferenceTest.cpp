// RailWear's contact model against CONTACT's results for shared cases (E.A.H. Vollebregt's
// open-source CONTACT, ../shared/data/contact-reference): the Manchester benchmark and
// Hertzian creep curves. Differences of every case are printed, not only asserted.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "TestData.h"
#include "railwear/contact/FastSim.h"
#include "railwear/contact/KikPiotrowski.h"
#include "railwear/contact/ProfileIO.h"
#include "railwear/contact/QuasiStaticContact.h"

using namespace railwear;

namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    auto next = [&] {
        if (!std::getline(in, line)) return false;
        if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
        return true;
    };
    next();
    std::vector<std::string> head;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
    std::vector<Row> rows;
    while (next()) {
        std::stringstream ss(line);
        Row r;
        std::size_t i = 0;
        for (std::string c; std::getline(ss, c, ',') && i < head.size(); ++i) r[head[i]] = c;
        rows.push_back(r);
    }
    return rows;
}

double num(const Row& r, const std::string& k) { return std::stod(r.at(k)); }

ElasticMaterial benchmarkSteel() {
    ElasticMaterial m;
    m.poissonRatio = 0.28;
    m.youngsModulus = 2.0 * 82e9 * 1.28;
    return m;
}

struct Result {
    double yRail, angle, fn, fx, fs, area;
};

}  // namespace

namespace {

void compareWithContact(KikPiotrowskiParameters::Scaling scaling) {
    const std::string results = test::sharedData("contact-reference/mbench_a22_subset.csv");
    const std::string inputs = test::sharedData("contact-reference/mbench_a22_inputs.csv");
    const std::string wheelFile = test::sharedData("contact-profiles/MBench_S1002_v3.prw");
    const std::string railFile = test::sharedData("contact-profiles/MBench_UIC60_v3.prr");
    for (const auto& f : {results, inputs, wheelFile, railFile})
        if (!std::filesystem::exists(f)) GTEST_SKIP() << "shared data not found: " << f;
    const Profile w = readProfile(wheelFile), r = readProfile(railFile);
    const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, {1.435, 0.014, 0.0});
    ContactModel model;
    model.material = benchmarkSteel();
    model.flexibility = FlexibilityModel::ContactBlend;  // as CONTACT's FASTSIM
    model.marchStart = MarchStart::WholeFirstElement;
    model.kikPiotrowski.scaling = scaling;
    const bool calibrated = scaling == KikPiotrowskiParameters::Scaling::HertzCalibrated;
    const WheelRailContact contact(model);
    std::map<std::pair<std::string, int>, Row> input;
    for (const Row& row : readCsv(inputs)) input[{row.at("side"), std::stoi(row.at("case"))}] = row;

    ContactWorkspace ws;
    WheelsetContact state;
    PatchSet patches;
    for (const Row& ref : readCsv(results)) {
        if (ref.at("experiment").find("kpec") == std::string::npos) continue;
        const std::string sideName = ref.at("side");
        const int id = std::stoi(ref.at("case"));
        const Row& in = input.at({sideName, id});
        const Side side = sideName == "left" ? Side::Left : Side::Right;
        QuasiStaticCase q;
        q.side = side;
        q.y = -num(in, "Y_WS_mm") * 1e-3;
        q.yaw = -num(in, "YAW_WS_rad");
        q.roll = num(in, "ROLL_WS_rad");
        q.verticalForce = num(in, "FZ_N");
        q.motion.velocity = {num(in, "VX_mm_s") * 1e-3, 0.0, 0.0};
        const Eigen::Vector3d axle = (Eigen::AngleAxisd(q.yaw, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(*q.roll, Eigen::Vector3d::UnitX())).toRotationMatrix().col(1);
        q.motion.angularVelocity = -num(in, "VPITCH_rad_s") * axle;
        solveQuasiStatic(g, contact, q, ws, state, patches);
        ASSERT_EQ(patches.count, 1) << sideName << " case " << id;
        const ContactPatch& p = patches.patches[0];
        const double m = side == Side::Left ? 1.0 : -1.0;
        const Result ours{-m * r.position(p.railArc).x() * 1e3, m * p.contactAngle, p.normalForce,
                          -p.forceX, m * p.forceEta, p.area * 1e6};
        const Result theirs{num(ref, "YCP_R"), num(ref, "DELTCP_TR"), num(ref, "FN"), num(ref, "FX"),
                            num(ref, "FS"), num(ref, "patch_area")};
        std::printf("case %2d %-5s yR %8.3f (%8.3f) angle %7.4f (%7.4f) FN %7.0f (%7.0f) "
                    "FX %7.1f (%7.1f) FS %7.1f (%7.1f) area %6.2f (%6.2f, %+5.1f %%)\n",
                    id, sideName.c_str(), ours.yRail, theirs.yRail, ours.angle, theirs.angle, ours.fn,
                    theirs.fn, ours.fx, theirs.fx, ours.fs, theirs.fs, ours.area, theirs.area,
                    100.0 * (ours.area / theirs.area - 1.0));
        const std::string at = sideName + " case " + std::to_string(id);
        EXPECT_NEAR(ours.yRail, theirs.yRail, 0.5) << at;
        EXPECT_NEAR(ours.angle, theirs.angle, 0.02) << at;
        if (id == 1) continue;  // conformal centred case: see below
        auto force = [&](double a, double b) { EXPECT_NEAR(a, b, std::max(50.0, 0.10 * std::abs(b))) << at; };
        force(ours.fn, theirs.fn);
        force(ours.fx, theirs.fx);
        force(ours.fs, theirs.fs);
        // Kik-Piotrowski's constant ε = 0.55 makes slender flange patches (a/b ≈ 10-20) too
        // wide; CONTACT's KPEC, and the Hertz-calibrated scaling, keep their ellipticity.
        const bool flange = std::abs(theirs.angle) > 0.3;
        EXPECT_NEAR(ours.area, theirs.area, (flange && !calibrated ? 0.45 : 0.15) * theirs.area) << at;
    }
    // Case 1 (wheelset centred) is a wide conformal patch whose longitudinal force depends on
    // the rolling-radius field across it: CONTACT's own methods give −341.7 N (KPEC) and
    // +0.3 N (exact theory); it is reported above, not asserted.
}

}  // namespace

TEST(ContactReference, ManchesterBenchmarkA22ConstantInterpenetration) {
    compareWithContact(KikPiotrowskiParameters::Scaling::Constant);
}

TEST(ContactReference, ManchesterBenchmarkA22HertzCalibratedInterpenetration) {
    compareWithContact(KikPiotrowskiParameters::Scaling::HertzCalibrated);
}

TEST(ContactReference, HertzianCreepCurvesOfContactsFastsim) {
    RAILWEAR_REQUIRE_SHARED(curves, "contact-reference/creep_curves_hertz_a4b4.csv");
    // CONTACT's FASTSIM (elliptic traction bound, blended flexibilities) on a = b = 4 mm,
    // FN = 10 kN, μ = 0.3, compared at CONTACT's resolution (44 × 44 elements of 0.18 mm).
    // CONTACT's implicit-Euler march gives the first element of a row a whole element of
    // displacement (m_solvpt.f90, modif_fastsim), as if each row's leading edge lay half an
    // element ahead: at ξ = 1e-4 its curve exceeds Kalker's linear theory (0.1886 against
    // 0.1848 μN), which RailWear's default march, from the leading edge, meets within 0.1 %
    // (ContactMechanics tests). With CONTACT's march start the curves agree within the issue's
    // 2 % of μN; from the leading edge within 2.5 %, the difference being that half element.
    struct Variant {
        FastSim fastsim;
        double worst = 0.0;
    };
    std::array<Variant, 2> variants{
        Variant{FastSim(benchmarkSteel(), FlexibilityModel::ContactBlend, MarchStart::WholeFirstElement)},
        Variant{FastSim(benchmarkSteel(), FlexibilityModel::ContactBlend, MarchStart::LeadingEdge)}};
    ContactPatch p;
    const double n = 1e4;
    makeHertzPatch(4e-3, 4e-3, n, 3.0 * n / (2.0 * std::numbers::pi * 16e-6), 44, 44, p);
    std::printf("sweep point: F/muN with CONTACT's march start, from the leading edge (CONTACT)\n");
    for (const Row& row : readCsv(curves)) {
        if (row.at("method") != "fs_ellip") continue;
        // CONTACT's creepages are of the rail relative to the wheel, spin in 1/mm.
        const Creepages c{-num(row, "CKSI"), num(row, "CETA"), num(row, "CPHI") * 1e3};
        const double theirX = num(row, "FX_over_muFN"), theirY = num(row, "FY_over_muFN");
        std::printf("%-11s %2s:", row.at("sweep").c_str(), row.at("point").c_str());
        for (Variant& v : variants) {
            v.fastsim.solve(p, c, 0.3, num(row, "VELOC") * 1e-3);
            const double fx = -p.forceX / (0.3 * n), fy = p.forceEta / (0.3 * n);
            v.worst = std::max({v.worst, std::abs(fx - theirX), std::abs(fy - theirY)});
            std::printf("  Fx %7.4f Fy %7.4f", fx, fy);
        }
        std::printf("  (Fx %7.4f Fy %7.4f)\n", theirX, theirY);
    }
    std::printf("largest difference to CONTACT's FASTSIM: %.4f of muFN with its march start, "
                "%.4f from the leading edge\n", variants[0].worst, variants[1].worst);
    EXPECT_LT(variants[0].worst, 0.02);
    EXPECT_LT(variants[1].worst, 0.025);
    EXPECT_GT(variants[1].worst, variants[0].worst);
}
