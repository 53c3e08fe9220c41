// Vehicles from their data files: reading with units and identifiers, errors that name the
// field, static deflections computed by hand for the loaded and the empty wagon, static
// equilibrium of the wheel loads, a stable run on irregular tangent track, and curving with the
// leading outer wheel in flange contact.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestData.h"
#include "railwear/contact/Error.h"
#include "railwear/vehicles/Vehicle.h"
#include "railwear/vehicles/VehicleFile.h"
#include "railwear/vehicles/VehicleRun.h"

using namespace railwear;

namespace {

std::string vehicleFile(const std::string& name) {
    return std::string(RAILWEAR_SOURCE_DIR) + "/examples/vehicles/" + name;
}

// The column `name` of a time-history CSV.
std::vector<double> column(const std::string& csv, const std::string& name) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
    const auto at = std::find(header.begin(), header.end(), name) - header.begin();
    std::vector<double> out;
    for (std::string row; std::getline(in, row);) {
        std::istringstream r(row);
        std::string cell;
        for (long i = 0; i <= at && std::getline(r, cell, ','); ++i) {}
        out.push_back(std::stod(cell));
    }
    return out;
}

// The vehicle in the R = 350 m curve to the left with 100 mm cant at 50 km/h (the reference
// manual's third configuration).
RunResult runInR350(const std::string& file) {
    RunSettings run;
    run.length = 260.0;
    run.speed = 50.0 / 3.6;
    run.radius = 350.0;
    run.cant = 0.1;
    return runVehicle(readVehicle(vehicleFile(file)), run);
}

// The mean of a column over the circular arc (stations 160–200 m) of runInR350.
double meanInArc(const RunResult& r, const std::string& name) {
    const std::vector<double> s = column(r.csv, "s_m"), v = column(r.csv, name);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (s[i] > 160.0 && s[i] < 200.0) sum += v[i], ++n;
    return sum / n;
}

double staticDeflection(const Vehicle& v, const std::string& spring) {
    for (const VehicleSpring& s : v.springs())
        if (s.name == spring) return s.staticDeflection;
    ADD_FAILURE() << "no spring " << spring;
    return 0.0;
}

}  // namespace

TEST(VehicleFile, ReadsUnitsAndIdentifiers) {
    const VehicleDescription v = readVehicle(vehicleFile("manchester-benchmark.xml"));
    EXPECT_EQ(v.carBody.mass, 32000.0);
    EXPECT_DOUBLE_EQ(v.wheelset.backToBack, 1.360);
    const auto& b = std::get<TwoAxleBogieData>(v.bogie);
    EXPECT_DOUBLE_EQ(b.primary.stiffness[2], 1.22e6);
    EXPECT_DOUBLE_EQ(b.primary.damping[0], 15e3);
    EXPECT_DOUBLE_EQ(b.antiRollBar, 940e3);
    EXPECT_DOUBLE_EQ(b.lateralStop->clearance, 0.025);
    EXPECT_DOUBLE_EQ(v.bogieCentres, 19.0);
}

TEST(VehicleFile, BadDataNamesFileLineAndField) {
    const std::string path = test::scratchFile("bad-vehicle.xml");
    auto expectError = [&](const std::string& body, int line, const std::string& field) {
        { std::ofstream(path) << "<railwear-vehicle>\n" << body << "</railwear-vehicle>\n"; }
        try {
            readVehicle(path);
            ADD_FAILURE() << "no error for " << body;
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), path);
            EXPECT_EQ(e.line(), line) << e.what();
            EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
        }
    };
    const std::string good = "<wheelset mass=\"1 t\" inertia=\"1 1 1 kg*m^2\" radius=\"0.46 m\" back-to-back=\"1.36 m\"/>\n";
    expectError(good + "<car-body mass=\"32 kN\" inertia=\"1 1 1 kg*m^2\" height=\"1 m\"/>\n", 3, "mass");
    expectError(good + "<car-body mass=\"$nope\" inertia=\"1 1 1 kg*m^2\" height=\"1 m\"/>\n", 3, "mass");
    expectError(good + "<car-body mass=\"3 t\" inertia=\"1 1 kg*m^2\" height=\"1 m\"/>\n", 3, "inertia");
    expectError(good + "<car-body mass=\"3 t\" colour=\"red\" inertia=\"1 1 1 kg*m^2\" height=\"1 m\"/>\n", 3, "colour");
    // The spin inertia factor: at least 1, and k·I_y within I_x + I_z (a rigid body's inertia).
    const std::string wheelset = "<wheelset mass=\"1 t\" inertia=\"700 90 700 kg*m^2\" radius=\"0.46 m\" back-to-back=\"1.36 m\"";
    expectError(wheelset + " spin-inertia-factor=\"0.5\"/>\n", 2, "spin-inertia-factor");
    expectError(wheelset + " spin-inertia-factor=\"16\"/>\n", 2, "spin-inertia-factor");
}

TEST(VehicleFile, SpinInertiaFactorScalesTheWheelsetsSpinInertiaOnly) {
    const VehicleDescription d = readVehicle(vehicleFile("freight-18-100.xml"));
    EXPECT_EQ(d.wheelset.spinInertiaFactor, 4.0);
    RailSystem system;
    const RunSettings run;
    const Vehicle v(system, d, makeRunTrack(d, run), run.contact, 12.0, run.speed);
    system.system.realizeTopology();
    const SimTK::MassProperties& m = v.wheelsets().front().body.getBody().getDefaultRigidBodyMassProperties();
    EXPECT_DOUBLE_EQ(m.getUnitInertia().getMoments()[1] * m.getMass(), 4.0 * d.wheelset.body.inertia[1]);
    EXPECT_DOUBLE_EQ(m.getUnitInertia().getMoments()[0] * m.getMass(), d.wheelset.body.inertia[0]);
}

TEST(Vehicle, IdentifierOverrideChangesTheStaticDeflection) {
    // Spring sets of the 18-100: (m_body/2 + m_bolster)·g/2 on 3.88 MN/m per set.
    const auto deflection = [](const Identifiers& overrides) {
        const VehicleDescription d = readVehicle(vehicleFile("freight-18-100.xml"), overrides);
        RailSystem system;
        const Vehicle v(system, d, makeRunTrack(d, RunSettings{}), RunSettings::defaultContact(), 20.0, 10.0);
        return staticDeflection(v, "bogie 1 spring set left");
    };
    EXPECT_NEAR(deflection({}), (84500.0 / 2 + 600.0) * 9.81 / 2 / 3.88e6, 1e-9);
    EXPECT_NEAR(deflection({}), 0.0542, 0.001);  // the bogie's data: 54.2 mm at gross load
    const Identifiers empty = readIdentifiers(vehicleFile("freight-18-100-empty.xml"));
    EXPECT_NEAR(deflection(empty), (14000.0 / 2 + 600.0) * 9.81 / 2 / 3.88e6, 1e-9);
    Identifiers unknown;
    unknown["mass"].value = "1 t";
    EXPECT_THROW(readVehicle(vehicleFile("freight-18-100.xml"), unknown), Error);
}

TEST(Vehicle, StaticWheelLoadsAreTheWeightDistribution) {
    const VehicleDescription d = readVehicle(vehicleFile("manchester-benchmark.xml"));
    RunSettings run;
    run.length = 45.0;
    run.speed = 10.0;
    const RunResult r = runVehicle(d, run);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    // (m_body/4 + m_frame/2 + m_wheelset)·g/2 per wheel.
    const double q = (32000.0 / 4 + 2615.0 / 2 + 1813.0) * 9.81 / 2;
    for (const char* wheel : {"ws1_Q_left_kN", "ws2_Q_right_kN", "ws3_Q_left_kN", "ws4_Q_right_kN"})
        EXPECT_NEAR(1e3 * column(r.csv, wheel).back() / q, 1.0, 0.005) << wheel;
}

TEST(Vehicle, StableOnIrregularTangentTrack) {
    const VehicleDescription d = readVehicle(vehicleFile("manchester-benchmark.xml"));
    RunSettings run;
    run.length = 140.0;
    run.irregularities = "good";
    const RunResult r = runVehicle(d, run);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_LT(r.maxYQ, 0.8);
    EXPECT_LT(r.maxLateral, 0.008);  // within the flangeway
}

TEST(Vehicle, LeadingOuterWheelFlangesInATightCurve) {
    // R = 350 m to the left at 50 km/h: the leading wheelset runs against the outer (right)
    // rail, whose lateral force is the largest of the outer rail's; the trailing wheelset of the
    // bogie does not flange. (The leading inner wheel's creep force, saturated near μQ, pushes
    // the inner rail outwards about as hard: the stiff primary yaw suspension keeps the angle of
    // attack large.)
    const RunResult r = runInR350("manchester-benchmark.xml");
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    auto inArc = [&](const std::string& name) { return meanInArc(r, name); };
    const double leadingOuter = inArc("ws1_Y_right_kN");
    EXPECT_LT(inArc("ws1_y_mm"), -5.0);  // flange contact on the right
    EXPECT_GT(inArc("ws2_y_mm"), -3.0);
    for (const char* other : {"ws2_Y_right_kN", "ws4_Y_right_kN"})
        EXPECT_GT(leadingOuter, inArc(other) + 5.0) << other;
    EXPECT_GE(leadingOuter, inArc("ws3_Y_right_kN"));  // the rear bogie's leading wheelset flanges too
    EXPECT_GT(leadingOuter, 0.25 * inArc("ws1_Q_right_kN"));
}

TEST(FreightWagon, StableOnGoodTangentTrackAt80) {
    // The loaded 12-132 wagon on 18-100 bogies, ERRI low irregularities, 80 km/h.
    const VehicleDescription d = readVehicle(vehicleFile("freight-18-100.xml"));
    RunSettings run;
    run.length = 160.0;
    run.irregularities = "good";
    const RunResult r = runVehicle(d, run);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_LT(r.maxYQ, 0.6);
    EXPECT_LT(r.maxLateral, 0.009);  // inside the flangeway of GOST wheels on 1520 mm track
}

TEST(FreightWagon, LeadingOuterWheelFlangesInR350At50) {
    // The reference manual's third configuration (R = 350 m, 100 mm cant, 50 km/h), the curve to
    // the left: the leading wheelset runs against the outer (right) rail with the largest lateral
    // force of all wheels; the trailing wheelset of the bogie carries next to none on that rail.
    const RunResult r = runInR350("freight-18-100.xml");
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    auto inArc = [&](const std::string& name) { return meanInArc(r, name); };
    const double leadingOuter = inArc("ws1_Y_right_kN");
    EXPECT_LT(inArc("ws1_y_mm"), -7.0);
    for (const char* other : {"ws1_Y_left_kN", "ws2_Y_left_kN", "ws2_Y_right_kN", "ws3_Y_left_kN",
                              "ws3_Y_right_kN", "ws4_Y_left_kN", "ws4_Y_right_kN"})
        EXPECT_GT(leadingOuter, inArc(other)) << other;
    EXPECT_LT(std::abs(inArc("ws2_Y_right_kN")), 0.2 * leadingOuter);
}
