// The rail-wear evolution: the manual's sample tree of alternatives and its weights, and short
// runs of the AC4-type railcar — the rail head wears on tangent track, the high rail's gauge
// corner in a tight curve, 1 and 2 threads agree bit for bit, a run continued for more
// iterations ends as one run straight through, and an iteration's other results hold what they
// should: the wheel loads of the list of variables carry the vehicle's weight, the pressures of
// the rail RCF data sets integrate to their patches' normal forces, the wear depth on the crown
// is the loss of height; and the report draws it all.

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "QuietRun.h"
#include "Scratch.h"
#include "Screenshot.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/evolution/RailWearEvolution.h"
#include "railwear/evolution/RailWearReport.h"
#include "railwear/vehicles/VehicleFile.h"

namespace railwear {
namespace {

namespace fs = std::filesystem;

const fs::path& scratch() { return test::scratch("rail-wear"); }
std::string read(const fs::path& path) { return test::readFile(path); }

// The railcar at 40 and 60 km/h over a 20 m wear section; in a 350 m curve to the right (the
// left rail high) if asked.
RailWearProject project(const std::string& name, bool curve, int iterations, const std::string& results = "") {
    std::ostringstream s;
    s << "<railwear-rail-wear name=\"" << name << "\">\n"
      << "  <family name=\"AC4\" vehicle=\"" << RAILWEAR_SOURCE_DIR << "/examples/vehicles/railcar-ac4.xml\" weight=\"1\">\n"
      << "    <group name=\"Speed\"><alternative weight=\"0.5\"><set identifier=\"speed\" value=\"40 km/h\"/></alternative>"
      << "<alternative weight=\"0.5\"><set identifier=\"speed\" value=\"60 km/h\"/></alternative></group>\n"
      << "  </family>\n"
      << "  <track rail-left=\"R65\" rail-right=\"R65\" gauge=\"1520 mm\" gauge-depth=\"13 mm\" inclination=\"1:20\" friction=\"0.3\"/>\n"
      << (curve ? "  <curve L1=\"2 m\" P11=\"10 m\" S1=\"60 m\" R1=\"-350 m\" H1=\"0.1 m\" R12=\"10 m\" smoothing=\"2 m\"/>\n" : "")
      << "  <irregularities spectrum=\"good\" seed=\"1\"/>\n"
      << "  <wear iterations=\"" << iterations << "\" tonnage=\"5 Mt\" section-start=\"20 m\" section-end=\"40 m\" model=\"archard\">"
      << "<parameter name=\"k-V\" value=\"1.6e-13\"/></wear>\n"
      << results << "</railwear-rail-wear>\n";
    const fs::path path = scratch() / (name + ".xml");
    std::ofstream(path) << s.str();
    return readRailWearProject(path.string());
}

RailWearResult run(const RailWearProject& p, const std::string& out, int threads, bool resume = false) {
    return runRailWear(p, test::quietRun(scratch() / out, threads, resume));
}

// The deepest wear of a rail between lateral positions [from, to] of its profile [m]: the new
// profile's height less the worn one's.
double deepest(const std::string& out, int iteration, const char* rail, double from, double to) {
    char dir[32];
    std::snprintf(dir, sizeof dir, "iteration-%06d", iteration);
    const Profile fresh = loadProfile((scratch() / out / "profiles/iteration-000000" / (std::string(rail) + ".prf")).string(), ProfileKind::Rail);
    const Profile worn = loadProfile((scratch() / out / "profiles" / dir / (std::string(rail) + ".prf")).string(), ProfileKind::Rail);
    double d = 0.0;
    for (double y = from; y <= to; y += 0.25e-3) {
        const auto a = fresh.heightAt(y), b = worn.heightAt(y);
        if (a && b) d = std::max(d, *a - *b);
    }
    return d;
}

// The rows of a CSV file after its header, as numbers (text fields as NaN).
std::vector<std::vector<double>> rows(const fs::path& path, std::string* header = nullptr) {
    std::istringstream in(read(path));
    std::string line;
    std::getline(in, line);
    if (header) *header = line;
    std::vector<std::vector<double>> out;
    while (std::getline(in, line)) {
        std::vector<double> r;
        std::istringstream f(line);
        for (std::string x; std::getline(f, x, ',');) {
            char* end = nullptr;
            const double v = std::strtod(x.c_str(), &end);
            r.push_back(end == x.c_str() ? NAN : v);
        }
        out.push_back(r);
    }
    return out;
}

TEST(RailWearProject, TheSampleHas30ExperimentsWhoseWeightsAddUpToOne) {
    const RailWearProject p = readRailWearProject(std::string(RAILWEAR_SOURCE_DIR) + "/examples/projects/rail-wear-tangent.xml");
    ASSERT_EQ(p.families.size(), 2u);
    const auto wagon = railWearExperiments(p, 0), railcar = railWearExperiments(p, 1);
    EXPECT_EQ(wagon.size(), 2u * 3u * 2u * 2u);  // mass × speed × friction × wheel profile
    EXPECT_EQ(railcar.size(), 3u * 2u);          // speed × friction
    double sum = 0.0;
    for (const auto& e : wagon) sum += p.families[0].weight * e.weight;
    for (const auto& e : railcar) sum += p.families[1].weight * e.weight;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // Loaded, 40 km/h, low friction, new wheel: 0.9 · 0.5 · 0.3 · 0.5 · 0.2.
    EXPECT_NEAR(p.families[0].weight * wagon.front().weight, 0.0135, 1e-12);
    EXPECT_NE(describeAlternatives(p).find("30 numerical experiments"), std::string::npos);
    EXPECT_DOUBLE_EQ(quickProject(p).wear.sectionEnd, 70.0);
}

TEST(RailWearProject, TheQuickSettingMayRunAnotherTrackModelAndDamping) {
    std::string text = "<railwear-rail-wear><family vehicle=\"" + std::string(RAILWEAR_SOURCE_DIR) +
                       "/examples/vehicles/railcar-ac4.xml\"><group name=\"Speed\"><alternative>"
                       "<set identifier=\"speed\" value=\"40 km/h\"/></alternative></group></family>\n"
                       "<track rail-left=\"R65\" rail-right=\"R65\" model=\"inertial\"/><contact damping-ratio=\"0.01 s\"/>\n"
                       "<quick iterations=\"1\" track-model=\"rigid\" damping-ratio=\"0.001 s\"/></railwear-rail-wear>\n";
    const fs::path path = scratch() / "quick-model.xml";
    std::ofstream(path) << text;
    const RailWearProject p = readRailWearProject(path.string());
    EXPECT_EQ(p.track.trackModel, TrackModel::InertialRails);
    EXPECT_DOUBLE_EQ(p.contact.kikPiotrowski.dampingRatio, 0.01);
    const RailWearProject quick = quickProject(p);
    EXPECT_EQ(quick.track.trackModel, TrackModel::RigidRails);
    EXPECT_DOUBLE_EQ(quick.contact.kikPiotrowski.dampingRatio, 0.001);
}

TEST(RailWearProject, AnUndeclaredIdentifierIsAnErrorWithItsLine) {
    std::string text = "<railwear-rail-wear><family vehicle=\"" + std::string(RAILWEAR_SOURCE_DIR) +
                       "/examples/vehicles/railcar-ac4.xml\">\n<group name=\"g\"><alternative>\n"
                       "<set identifier=\"nonesuch\" value=\"1\"/></alternative></group></family></railwear-rail-wear>\n";
    const fs::path path = scratch() / "undeclared.xml";
    std::ofstream(path) << text;
    try {
        readRailWearProject(path.string());
        FAIL() << "an undeclared identifier was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("undeclared.xml:3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nonesuch"), std::string::npos) << e.what();
    }
}

TEST(RailWearEvolution, TangentTrackWearsTheHeadAndTwoThreadsAgree) {
    const RailWearProject p = project("tangent", false, 1);
    const RailWearResult one = run(p, "tangent-1", 1);
    ASSERT_EQ(one.iterations, 1);
    EXPECT_DOUBLE_EQ(one.tonnage, 5e9);
    const double head = deepest("tangent-1", 1, "left", -15e-3, 15e-3);
    const double gauge = deepest("tangent-1", 1, "left", -40e-3, -25e-3);
    EXPECT_GT(head, 1e-6);        // micrometres after 5 Mt
    EXPECT_GT(head, 5.0 * gauge);  // running centred, the wheels hardly touch the gauge face
    run(p, "tangent-2", 2);
    EXPECT_EQ(read(scratch() / "tangent-1/rail-control-parameters.csv"), read(scratch() / "tangent-2/rail-control-parameters.csv"));
    EXPECT_EQ(read(scratch() / "tangent-1/profiles/iteration-000001/left.prf"),
              read(scratch() / "tangent-2/profiles/iteration-000001/left.prf"));
}

TEST(RailWearEvolution, TheHighRailsGaugeCornerWearsInACurveAndContinueEndsAsOneRun) {
    run(project("curve-2", true, 2), "curve-straight", 2);
    // The high (left) rail: its gauge corner wears more than its crown.
    const double corner = deepest("curve-straight", 2, "left", -35e-3, -20e-3);
    const double crown = deepest("curve-straight", 2, "left", -5e-3, 5e-3);
    EXPECT_GT(corner, 1e-6);
    EXPECT_GT(corner, crown);
    // One iteration, then continued to two: the same CSV and profiles.
    run(project("curve-1", true, 1), "curve-continued", 2);
    run(project("curve-2", true, 2), "curve-continued", 2, true);
    EXPECT_EQ(read(scratch() / "curve-straight/rail-control-parameters.csv"),
              read(scratch() / "curve-continued/rail-control-parameters.csv"));
    EXPECT_EQ(read(scratch() / "curve-straight/profiles/iteration-000002/left.prf"),
              read(scratch() / "curve-continued/profiles/iteration-000002/left.prf"));
}

TEST(RailWearEvolution, AnIterationSavesItsVariablesRailDataSetsAndWearDepth) {
    const RailWearProject p = project("outputs", false, 1,
                                      "<results wear-depth=\"true\" variables-every=\"1\" variables-interval=\"10 ms\">"
                                      "<rcf rail=\"left\" sections=\"4\"/></results>\n");
    run(p, "outputs", 2);
    const fs::path out = scratch() / "outputs";
    EXPECT_EQ(rows(out / "experiments.csv").size(), 2u);

    // The list of variables: the wheel loads Q of the four wheelsets carry the vehicle's weight.
    std::string header;
    const auto history = rows(out / "variables/iteration-000001/experiment-001.csv", &header);
    ASSERT_GT(history.size(), 100u);
    std::vector<int> q;
    std::istringstream names(header);
    int column = 0;
    for (std::string n; std::getline(names, n, ','); ++column)
        if (n.find("_Q_") != std::string::npos) q.push_back(column);
    ASSERT_EQ(q.size(), 8u);
    // The wheelsets start on their irregular rails: no start transient of more than 25 %.
    const VehicleDescription railcar = readVehicle(std::string(RAILWEAR_SOURCE_DIR) + "/examples/vehicles/railcar-ac4.xml");
    const double weight = 1e-3 * vehicleMass(railcar) * 9.81;  // [kN]
    double load = 0.0;
    for (const auto& r : history) {
        double now = 0.0;
        for (int c : q) now += r[c];
        load += now;
        if (r[0] < 0.05) {
            EXPECT_NEAR(now / weight, 1.0, 0.25) << "at t = " << r[0] << " s";
        }
    }
    EXPECT_NEAR(load / history.size() / weight, 1.0, 0.01);

    // The left rail's data sets: every wheelset at every section, pressures summing to N.
    EXPECT_FALSE(fs::exists(out / "rcf/iteration-000001/experiment-001-right.csv"));
    const auto rcf = rows(out / "rcf/iteration-000001/experiment-001-left.csv", &header);
    EXPECT_EQ(header.substr(0, 39), "section,section_station_m,wheelset,time");
    // (section, wheelset, patch) → normal force, Σ p·Δx·Δη over the strips, strip positions.
    struct Patch {
        double normal = 0.0, integral = 0.0;
        std::map<double, std::vector<std::pair<double, double>>> strips;  // η → (x, p)
    };
    std::map<std::array<int, 3>, Patch> patches;
    for (const auto& r : rcf) {
        Patch& a = patches[{static_cast<int>(r[0]), static_cast<int>(r[2]), static_cast<int>(r[4])}];
        a.normal = r[5];
        a.strips[r[8]].emplace_back(r[7], r[9]);
    }
    std::set<std::pair<int, int>> seen;
    int checked = 0;
    for (auto& [key, a] : patches) {
        seen.insert({key[0], key[1]});
        if (a.strips.size() < 2) continue;
        const double eta = std::next(a.strips.begin())->first - a.strips.begin()->first;  // strip width [mm]
        for (const auto& [e, elements] : a.strips) {
            const double dx = std::abs(elements[0].first - elements[1].first);  // element length [mm]
            for (const auto& [x, pressure] : elements) a.integral += pressure * dx * eta;  // MPa·mm² = N
        }
        EXPECT_NEAR(a.integral / a.normal, 1.0, 0.01) << "section " << key[0] << " wheelset " << key[1];
        ++checked;
    }
    EXPECT_EQ(seen.size(), 16u);  // 4 sections × 4 wheelsets
    EXPECT_GE(checked, 16);

    // The wear depth on the crown, where the normal is nearly vertical, is the loss of height at
    // the same lateral position; after the first iteration the iteration's depth is the total.
    const Profile fresh = loadProfile((out / "profiles/iteration-000000/left.prf").string(), ProfileKind::Rail);
    const Profile worn = loadProfile((out / "profiles/iteration-000001/left.prf").string(), ProfileKind::Rail);
    std::vector<double> deepest{0.0, 0.0, 0.0, 0.0};
    double arc = -1.0;
    for (const auto& r : rows(out / "wear-depth/iteration-000001.csv")) {
        EXPECT_DOUBLE_EQ(r[2], r[3]);
        if (r[1] < arc) break;  // the left rail's rows end where the right's begin
        arc = r[1];
        const double y = fresh.position(1e-3 * r[1]).x();
        if (std::abs(y) < 15e-3 && r[3] > deepest[3]) deepest = r;
    }
    ASSERT_GT(deepest[3], 1e-3);  // [mm]
    const double y = fresh.position(1e-3 * deepest[1]).x();
    EXPECT_NEAR(deepest[3], 1e3 * (*fresh.heightAt(y) - *worn.heightAt(y)), 0.01 * deepest[3]);
}

TEST(RailWearEvolution, TheReportDrawsRailsDepthAndParametersAgainstTonnage) {
    run(project("report", true, 2, "<results wear-depth=\"true\"/>\n"), "report", 2);
    const std::string page = read(writeRailWearReport((scratch() / "report").string(), {5.0}));
    // Every plot is well-formed SVG: each rail whole and its gauge corner, the depth, W1-W4.
    int plots = 0;
    for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1), ++plots) {
        const std::string svg = page.substr(at, page.find("</svg>", at) + 6 - at);
        tinyxml2::XMLDocument doc;
        EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << "plot " << plots;
    }
    EXPECT_EQ(plots, 2 * 2 + 1 + 4);
    for (const char* title : {"Rail wear after 10 Mt (2 iterations)", "left rail: gauge corner", "5 Mt", "Accumulated wear depth",
                              "W3 [mm]"})
        EXPECT_NE(page.find(title), std::string::npos) << title;

    if (!test::haveChromium()) GTEST_SKIP() << "no /usr/bin/chromium: the page was not rendered";
    const fs::path png = scratch() / "rail-report.png";
    ASSERT_EQ(test::screenshot(scratch() / "report/report.html", png, scratch()), 0);
    EXPECT_GT(fs::file_size(png), 20000u);  // a blank page is a few kB
}

}  // namespace
}  // namespace railwear
