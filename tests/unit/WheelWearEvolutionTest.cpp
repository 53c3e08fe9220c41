// The wheel-wear evolution on short runs of the 18-100 wagon: where the wear goes (tread on
// tangent track, flange in a 350 m curve), the flange thinning step by step, results that do not
// depend on the thread count, a finish condition that stops at the right step, and a continued
// run that reproduces an uninterrupted one exactly. Project file errors name file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "QuietRun.h"
#include "Scratch.h"
#include "Screenshot.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/evolution/WheelWearEvolution.h"
#include "railwear/evolution/WheelWearReport.h"

#include <tinyxml2.h>

namespace railwear {
namespace {

namespace fs = std::filesystem;

const fs::path& scratch() { return test::scratch("evolution"); }
std::string read(const fs::path& path) { return test::readFile(path); }

constexpr const char* kCurve =
    R"(<curve L1="2 m" P11="10 m" S1="30 m" R1="-350 m" H1="0.1 m" R12="10 m" dY1="10 mm" smoothing="2 m"/>)";

// A short project: one configuration at one speed (two for speed < 0: 50 and 40 km/h, weights
// 0.6 and 0.4), the car body over 8 m of wear section. New
// R65 rails in the curve too: the flange then wears where Sd is measured (on the sample project's
// worn outer rail the flange contact lies some 5 mm lower, below the Sd measuring height).
std::string projectText(bool curve, double speed, int steps, double mileageKm, const std::string& extra = {}) {
    std::ostringstream s;
    s << "<railwear-wheel-wear name=\"test\">\n"
      << "  <vehicle file=\"" << RAILWEAR_SOURCE_DIR << "/examples/vehicles/freight-18-100.xml\"/>\n"
      << "  <configuration name=\"c\" length=\"38.5 m\" wear-start=\"20 m\" weight=\"1\">\n"
      << "    <track rail-left=\"R65\" rail-right=\"R65\" gauge=\"1520 mm\" "
      << "gauge-depth=\"13 mm\" inclination=\"1:20\" friction=\"0.3\"/>\n"
      << (curve ? std::string("    ") + kCurve + "\n" : std::string())
      << (speed > 0 ? "    <speed value=\"" + std::to_string(speed) + " km/h\" weight=\"1\"/>\n"
                    : std::string("    <speed value=\"50 km/h\" weight=\"0.6\"/><speed value=\"40 km/h\" weight=\"0.4\"/>\n"))
      << "  </configuration>\n"
      << "  <wear steps=\"" << steps << "\" mileage=\"" << mileageKm << " km\" symmetric-wheelsets=\"true\" "
      << "symmetric-wheels=\"true\" model=\"archard\"><parameter name=\"k-V\" value=\"1.83e-13\"/></wear>\n"
      << "  <results wear-depth=\"true\"/>\n"
      << extra << "</railwear-wheel-wear>\n";
    return s.str();
}

WheelWearProject writeProject(const std::string& name, const std::string& text) {
    const fs::path path = scratch() / (name + ".xml");
    std::ofstream(path) << text;
    return readWheelWearProject(path.string());
}

EvolutionResult run(const WheelWearProject& p, const std::string& out, int threads, bool resume = false) {
    return runWheelWear(p, test::quietRun(scratch() / out, threads, resume));
}

// control-parameters.csv as (step, wheelset, side) → the row's numbers.
std::map<std::tuple<int, int, std::string>, std::vector<double>> controlParameters(const std::string& out) {
    std::istringstream in(read(scratch() / out / "control-parameters.csv"));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "step,mileage_km,wheelset,side,Sd_mm,Sh_mm,qR_mm,Tw_mm,St_mm,dSd_mm,dSt_mm");
    std::map<std::tuple<int, int, std::string>, std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::istringstream r(line);
        std::string step, mileage, wheelset, side, v;
        std::getline(r, step, ','), std::getline(r, mileage, ','), std::getline(r, wheelset, ','), std::getline(r, side, ',');
        std::vector<double> values{std::stod(mileage)};
        while (std::getline(r, v, ',')) values.push_back(std::stod(v));
        rows[{std::stoi(step), std::stoi(wheelset), side}] = values;
    }
    return rows;
}

// Accumulated wear depth of one wheel at the last step, as (lateral y, height z, depth) [m] on
// the new profile.
struct DepthPoint {
    double y, z, depth;
};
std::vector<DepthPoint> wearDepth(const std::string& out, int step, const std::string& wheel) {
    char name[32];
    std::snprintf(name, sizeof name, "step-%06d.csv", step);
    std::istringstream in(read(scratch() / out / "wear-depth" / name));
    const Profile reference = loadProfile((scratch() / out / "profiles/step-000000" / (wheel + ".prf")).string(),
                                          ProfileKind::Wheel);
    std::string line;
    std::getline(in, line);
    std::vector<DepthPoint> points;
    while (std::getline(in, line)) {
        std::istringstream r(line);
        std::string w, arc, stepDepth, total;
        std::getline(r, w, ','), std::getline(r, arc, ','), std::getline(r, stepDepth, ','), std::getline(r, total, ',');
        if (w != wheel) continue;
        const Eigen::Vector2d p = reference.position(1e-3 * std::stod(arc));
        points.push_back({p.x(), p.y(), 1e-3 * std::stod(total)});
    }
    return points;
}

// The deepest wear on the tread (within 3 mm of the datum's height) and on the flange (over 5 mm
// below it, gauge-side of the datum) [m].
std::pair<double, double> treadAndFlangeWear(const std::string& out, int step, const std::string& wheel) {
    const std::vector<DepthPoint> d = wearDepth(out, step, wheel);
    const Profile reference = loadProfile((scratch() / out / "profiles/step-000000" / (wheel + ".prf")).string(),
                                          ProfileKind::Wheel);
    const double datumY = *reference.flangeBack() + 0.070, datumZ = *reference.heightAt(datumY);
    double tread = 0.0, flange = 0.0;
    for (const DepthPoint& p : d) {
        if (std::abs(p.z - datumZ) < 3e-3) tread = std::max(tread, p.depth);
        if (p.y < datumY && p.z < datumZ - 5e-3) flange = std::max(flange, p.depth);
    }
    return {tread, flange};
}

TEST(WheelWearProject, ErrorsNameFileLineAndWhatWasExpected) {
    const std::string good = projectText(false, 60, 2, 10);
    std::string unknown = good;
    unknown.insert(unknown.find("  <results"), "  <result-dir/>\n");
    try {
        writeProject("unknown-element", unknown);
        FAIL() << "an unknown element was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown-element.xml:8"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("result-dir"), std::string::npos) << e.what();
    }
    std::string weights = good;
    weights.replace(weights.find("weight=\"1\"/>"), 12, "weight=\"0.4\"/>");
    EXPECT_THROW(writeProject("speed-weights", weights), Error);
    std::string steps = good;
    steps.replace(steps.find("steps=\"2\""), 9, "steps=\"0\"");
    try {
        writeProject("steps", steps);
        FAIL() << "zero wear steps were accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("steps.xml:7"), std::string::npos) << e.what();
    }
}

TEST(WheelWearEvolution, TangentTrackWearsTheTread) {
    std::string text = projectText(false, 60, 2, 200);
    text.replace(text.find("steps="), 0, "interval=\"0.5 mm\" ");  // finer histograms than the default
    const WheelWearProject p = writeProject("tangent", text);
    const EvolutionResult r = run(p, "tangent", 2);
    ASSERT_EQ(r.steps, 2);
    EXPECT_DOUBLE_EQ(r.mileage, 400e3);
    const auto [tread, flange] = treadAndFlangeWear("tangent", 2, "ws1-left");
    EXPECT_GT(tread, 1e-6);             // some micrometres after 400 km
    EXPECT_LT(flange, 0.05 * tread);    // a wagon centred on straight track hardly touches its flanges
}

// The 350 m curve at two speeds, run once with 1 thread and once with 2 (4 steps of 20 km).
class CurveRun : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        project = writeProject("curve", projectText(true, -1, 4, 20));
        single = run(project, "curve-1", 1);
    }
    static WheelWearProject project;
    static EvolutionResult single;
};
WheelWearProject CurveRun::project;
EvolutionResult CurveRun::single;

TEST_F(CurveRun, WearsTheFlangeAndThinsItStepByStep) {
    ASSERT_EQ(single.steps, 4);
    const auto [tread, flange] = treadAndFlangeWear("curve-1", 4, "ws1-left");
    EXPECT_GT(flange, 1e-5);  // tens of micrometres after 80 km in a 350 m curve
    EXPECT_GT(flange, tread);
    const auto rows = controlParameters("curve-1");
    for (int step = 1; step <= 4; ++step) {
        const double sd = rows.at({step, 1, "left"})[1], before = rows.at({step - 1, 1, "left"})[1];
        EXPECT_LT(sd, before) << "Sd of wheelset 1 did not fall in step " << step;
        EXPECT_NEAR(rows.at({step, 1, "left"})[6], rows.at({0, 1, "left"})[1] - sd, 1e-4) << "dSd = Sd0 - Sd";
    }
}

TEST_F(CurveRun, TwoThreadsGiveTheSameResultsBitForBit) {
    const EvolutionResult two = run(project, "curve-2", 2);
    ASSERT_EQ(two.steps, 4);
    EXPECT_EQ(read(scratch() / "curve-1/control-parameters.csv"), read(scratch() / "curve-2/control-parameters.csv"));
    for (const char* wheel : {"ws1-left.prf", "ws2-right.prf"})
        EXPECT_EQ(read(scratch() / "curve-1/profiles/step-000004" / wheel),
                  read(scratch() / "curve-2/profiles/step-000004" / wheel));
}

TEST_F(CurveRun, FinishConditionStopsAtTheStepItIsMetAndContinueCompletesTheRun) {
    // A limit between the Sd of steps 2 and 3: the run must stop after step 3.
    const auto rows = controlParameters("curve-1");
    const double limit = 0.5 * (rows.at({2, 1, "left"})[1] + rows.at({3, 1, "left"})[1]);
    const std::string finish = "  <finish parameter=\"Sd\" below=\"" + std::to_string(limit) + " mm\"/>\n";
    const EvolutionResult stopped = run(writeProject("curve-finish", projectText(true, -1, 4, 20, finish)), "curve-c", 1);
    EXPECT_EQ(stopped.steps, 3);
    EXPECT_NE(stopped.stopReason.find("Sd <"), std::string::npos) << stopped.stopReason;
    EXPECT_NE(read(scratch() / "curve-c/run.log").find("finish condition"), std::string::npos);

    // Continue the stopped run without the condition: it must end as the uninterrupted run did.
    const EvolutionResult resumed = run(project, "curve-c", 2, true);
    EXPECT_EQ(resumed.steps, 4);
    EXPECT_EQ(read(scratch() / "curve-1/control-parameters.csv"), read(scratch() / "curve-c/control-parameters.csv"));
    EXPECT_EQ(read(scratch() / "curve-1/profiles/step-000004/ws1-left.prf"),
              read(scratch() / "curve-c/profiles/step-000004/ws1-left.prf"));
}

TEST_F(CurveRun, ReportDrawsProfilesWearDepthAndParameters) {
    const std::string page = read(writeWheelWearReport((scratch() / "curve-1").string()));
    // Every plot is well-formed SVG: profiles and flange close-up per wheelset, wear depth per
    // wheelset, Sd/Sh/qR/Tw against mileage.
    int plots = 0;
    for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1), ++plots) {
        const std::string svg = page.substr(at, page.find("</svg>", at) + 6 - at);
        tinyxml2::XMLDocument doc;
        EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << "plot " << plots;
    }
    EXPECT_EQ(plots, 4 * 3 + 4);
    for (const char* title : {"Wheelset 1: flange", "accumulated wear depth", "Sd [mm]", "qR [mm]", "Tw [mm]"})
        EXPECT_NE(page.find(title), std::string::npos) << title;

    // Rendered by a browser where one is installed (cmake/install-deps.sh --tests installs it).
    if (!test::haveChromium()) GTEST_SKIP() << "no /usr/bin/chromium: the page was not rendered";
    const fs::path png = scratch() / "report.png";
    ASSERT_EQ(test::screenshot(scratch() / "curve-1/report.html", png, scratch()), 0);
    EXPECT_GT(fs::file_size(png), 20000u);  // a blank page is a few kB
}

// With a table tolerance the contact tables follow the profiles every few steps only; the
// wear hardly changes, runs that go on unrebuilt between saves agree, and a run stopped where the
// tables lag its profiles and continued ends as one straight through.
TEST(WheelWearEvolution, TablesFollowTheProfilesByTheToleranceAndContinueStillAgrees) {
    auto text = [](double toleranceMm, int saveEvery, const std::string& finish) {
        std::string t = projectText(true, 50, 6, 5, finish);  // about 6 µm deep per step
        t.replace(t.find("model=\"archard\""), 0, "table-tolerance=\"" + std::to_string(toleranceMm) + " mm\" ");
        t.replace(t.find("<results wear-depth=\"true\"/>"), 28, "<results save-every=\"" + std::to_string(saveEvery) + "\"/>");
        return t;
    };
    run(writeProject("tolerance", text(0.010, 1, "")), "tolerance", 2);
    run(writeProject("every-step", text(0.0, 1, "")), "every-step", 2);
    run(writeProject("unrebuilt", text(0.010, 3, "")), "unrebuilt", 2);
    const std::string log = read(scratch() / "tolerance/run.log");
    int rebuilt = 0;
    for (std::size_t at = log.find("(tables)"); at != std::string::npos; at = log.find("(tables)", at + 1)) ++rebuilt;
    EXPECT_EQ(rebuilt, 3);  // at steps 2, 4 and 6
    const auto tolerant = controlParameters("tolerance"), exact = controlParameters("every-step"),
               unrebuilt = controlParameters("unrebuilt");
    const double dSd = exact.at({6, 1, "left"})[6];
    EXPECT_GT(dSd, 1e-3);  // [mm]
    EXPECT_NEAR(tolerant.at({6, 1, "left"})[6], dSd, 0.03 * dSd);
    EXPECT_NEAR(unrebuilt.at({6, 1, "left"})[6], tolerant.at({6, 1, "left"})[6], 0.01 * dSd);

    // Stopped after step 3, its tables still of step 2, and continued.
    const double limit = 0.5 * (tolerant.at({2, 1, "left"})[1] + tolerant.at({3, 1, "left"})[1]);
    const std::string finish = "  <finish parameter=\"Sd\" below=\"" + std::to_string(limit) + " mm\"/>\n";
    EXPECT_EQ(run(writeProject("tolerance-stop", text(0.010, 1, finish)), "tolerance-c", 1).steps, 3);
    EXPECT_EQ(run(writeProject("tolerance", text(0.010, 1, "")), "tolerance-c", 2, true).steps, 6);
    EXPECT_EQ(read(scratch() / "tolerance/control-parameters.csv"), read(scratch() / "tolerance-c/control-parameters.csv"));
    EXPECT_EQ(read(scratch() / "tolerance/profiles/step-000006/ws1-left.prf"),
              read(scratch() / "tolerance-c/profiles/step-000006/ws1-left.prf"));

    // Saved every third step, the runs go on in their Systems through the new tables of steps 2
    // and 4 (and start afresh at the save of step 3): stopped there and continued, the same.
    EXPECT_EQ(run(writeProject("unrebuilt-stop", text(0.010, 3, finish)), "unrebuilt-c", 1).steps, 3);
    EXPECT_EQ(run(writeProject("unrebuilt", text(0.010, 3, "")), "unrebuilt-c", 2, true).steps, 6);
    EXPECT_EQ(read(scratch() / "unrebuilt/control-parameters.csv"), read(scratch() / "unrebuilt-c/control-parameters.csv"));
    EXPECT_EQ(read(scratch() / "unrebuilt/profiles/step-000006/ws1-left.prf"),
              read(scratch() / "unrebuilt-c/profiles/step-000006/ws1-left.prf"));
}

TEST(WheelWearEvolution, RcfDataSetsRecordPressureAndTractionPerRevolution) {
    const std::string rcf = "  <results wear-depth=\"true\" records-per-revolution=\"4\"><rcf wheelset=\"1\" side=\"left\"/></results>\n";
    std::string text = projectText(false, 60, 1, 10);
    const std::string plain = "  <results wear-depth=\"true\"/>\n";
    text.replace(text.find(plain), plain.size(), rcf);
    run(writeProject("rcf", text), "rcf", 2);
    const fs::path file = scratch() / "rcf/rcf/step-000001/c-60kmh-ws1-left.csv";
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_FALSE(fs::exists(scratch() / "rcf/rcf/step-000001/c-60kmh-ws1-right.csv"));
    std::istringstream in(read(file));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "record,time_s,station_m,patch,normal_force_N,wheel_arc_mm,x_mm,eta_mm,pressure_MPa,"
                    "traction_x_MPa,traction_eta_MPa");
    int records = 0;
    double peak = 0.0, previousTime = -1.0;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::istringstream r(line);
        for (std::string f; std::getline(r, f, ',');) v.push_back(std::stod(f));
        ASSERT_EQ(v.size(), 11u) << line;
        if (v[1] != previousTime) ++records, previousTime = v[1];
        peak = std::max(peak, v[8]);
        // Coulomb: the traction never exceeds μ·p (μ = 0.3; rounding of the printed MPa).
        EXPECT_LE(std::hypot(v[9], v[10]), 0.3 * v[8] + 2e-4) << line;
    }
    // The car body runs 8 m (minus the vehicle) in the step: 8 m / (2π · 0.475 m) × 4 records.
    const double expected = 8.0 / (2.0 * M_PI * 0.475) * 4.0;
    EXPECT_NEAR(records, expected, 1.5);
    EXPECT_GT(peak, 500.0);   // a loaded freight wheel on its tread: about 1 GPa
    EXPECT_LT(peak, 2500.0);
}

TEST(WheelWearEvolution, ContinueWithOtherSettingsIsAClearError) {
    run(writeProject("settings", projectText(false, 60, 1, 10)), "settings", 1);
    try {
        run(writeProject("settings-2", projectText(false, 60, 2, 10)), "settings", 1, true);
        FAIL() << "continued a 1-step run as a 2-step one";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("other settings"), std::string::npos) << e.what();
    }
}

TEST(WheelWearEvolution, ContinueWithoutStateIsAClearError) {
    const WheelWearProject p = writeProject("nostate", projectText(false, 60, 1, 10));
    try {
        run(p, "nostate", 1, true);
        FAIL() << "continued from nothing";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("state.rwstate"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace railwear
