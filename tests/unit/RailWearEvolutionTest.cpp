// The rail-wear evolution: the manual's sample tree of alternatives and its weights, and short
// runs of the AC4-type railcar — the rail head wears on tangent track, the high rail's gauge
// corner in a tight curve, 1 and 2 threads agree bit for bit, and a run continued for more
// iterations ends as one run straight through.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "Scratch.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/evolution/RailWearEvolution.h"

namespace railwear {
namespace {

namespace fs = std::filesystem;

const fs::path& scratch() { return test::scratch("rail-wear"); }
std::string read(const fs::path& path) { return test::readFile(path); }

// The railcar at 40 and 60 km/h over a 20 m wear section; in a 350 m curve to the right (the
// left rail high) if asked.
RailWearProject project(const std::string& name, bool curve, int iterations) {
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
      << "</railwear-rail-wear>\n";
    const fs::path path = scratch() / (name + ".xml");
    std::ofstream(path) << s.str();
    return readRailWearProject(path.string());
}

RailWearResult run(const RailWearProject& p, const std::string& out, int threads, bool resume = false) {
    EvolutionOptions o;
    o.out = (scratch() / out).string();
    o.threads = threads;
    o.quiet = true;
    o.resume = resume;
    return runRailWear(p, o);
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

}  // namespace
}  // namespace railwear
