// Wear control parameters: the new S1002's Sh, Sd, qR; a synthetically worn wheel's Tw, dSd and
// dSt; W1–W4 of synthetic rails worn by known shapes; errors for profiles that lack a point.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "TestData.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/ProfileIO.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/wear/ControlParameters.h"

using namespace railwear;

namespace {

// S1002's lateral S [mm] on the flank where its height below the datum is F [mm] (the
// standard's own polynomial, independent of the profile's spline), by bisection.
double s1002FlankAt(double f) {
    double a = -48.5, b = -34.0;  // the flank, tip side first (there F is larger)
    for (int i = 0; i < 80; ++i) {
        const double m = 0.5 * (a + b);
        (s1002Height(m) > f ? a : b) = m;
    }
    return 0.5 * (a + b);
}

// S1002 with its points moved by dz(y), dy(z) [m].
template <class Dz, class Dy>
Profile wornS1002(const Dz& dz, const Dy& dy) {
    const Profile s = makeS1002();
    std::vector<Eigen::Vector2d> pts;
    for (const Eigen::Vector2d& p : s.points()) pts.emplace_back(p.x() + dy(p.y()), p.y() + dz(p.x()));
    Profile w(ProfileKind::Wheel, pts, "worn S1002");
    w.setFlangeBack(s.flangeBack());
    return w;
}

double smoothstep(double x, double a, double b) {
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// A synthetic rail head, upright, axis at y = 0: gauge face at y = −36 mm up to a corner arc of
// radius r centred at (cy, cz), flat top at z = top; the field side mirrors the gauge side.
Profile railHead(double face, double top, double r, const char* name) {
    std::vector<Eigen::Vector2d> gauge;
    const double cy = face + r, cz = top - r, step = 0.05;
    for (double z = -40.0; z < cz; z += step) gauge.emplace_back(face, z);
    for (double a = M_PI; a > M_PI / 2; a -= step / r) gauge.emplace_back(cy + r * std::cos(a), cz + r * std::sin(a));
    for (double y = cy; y < 0.0; y += step) gauge.emplace_back(y, top);
    std::vector<Eigen::Vector2d> pts;
    auto add = [&](double y, double z) {
        const Eigen::Vector2d p(1e-3 * y, 1e-3 * z);
        if (pts.empty() || (p - pts.back()).norm() > 1e-6) pts.push_back(p);
    };
    for (const auto& p : gauge) add(p.x(), p.y());
    add(0.0, top);
    for (auto it = gauge.rbegin(); it != gauge.rend(); ++it) add(-it->x(), it->y());
    return Profile(ProfileKind::Rail, pts, name);
}

// The `Key=Value` lines of a MiniProf file's header.
std::map<std::string, double> miniProfValues(const std::string& path) {
    std::map<std::string, double> out;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        if (const auto eq = line.find('='); eq != std::string::npos) {
            try {
                out[line.substr(0, eq)] = std::stod(line.substr(eq + 1));
            } catch (const std::exception&) {  // a text value
            }
        }
    return out;
}

}  // namespace

// MiniProf computes Sd, Sh and qR itself (EN 15313's reading: datum 70 mm from the flange back,
// Sd 10 mm above it, qR from 2 mm below the tip) and writes them into its wheel files: a
// reference nobody here wrote. On three measured wheels ours agree within 0.05 mm; a datum or a
// measuring height taken 1 mm off would move Sd by about 0.4 mm. Not compared: the right wheel of
// the test rig (right-wheel-v1-pre-dry.whl), whose header Sh (27.970 mm, as its flange and
// taper-line diameters) disagrees with its own points by 0.17 mm (27.80 mm between the highest
// point and the tread at 70 mm), and the older Car*.whl files, whose header values are the same
// for four different wheels.
TEST(WheelControlParameters, MeasuredWheelsAgreeWithMiniProfsOwnValues) {
    for (const char* name : {"whl_left_iter288.whl", "whl_left_iter795.whl", "left-wheel-v1-pre-dry.whl"}) {
        RAILWEAR_REQUIRE_SHARED(path, std::string("contact-profiles/") + name);
        const std::map<std::string, double> miniProf = miniProfValues(path);
        ProfileReadOptions read;
        read.kind = ProfileKind::Wheel;
        const WheelControlParameters p = wheelControlParameters(readProfile(path, read));
        EXPECT_NEAR(1e3 * p.Sd, miniProf.at("Sd"), 0.05) << name;
        EXPECT_NEAR(1e3 * p.Sh, miniProf.at("Sh"), 0.05) << name;
        EXPECT_NEAR(1e3 * p.qR, miniProf.at("qR"), 0.05) << name;
    }
}

TEST(WheelControlParameters, NewS1002) {
    const WheelControlParameters p = wheelControlParameters(makeS1002());
    EXPECT_NEAR(1e3 * p.Sh, 28.000, 0.01);
    EXPECT_NEAR(1e3 * p.Sd, 32.500, 0.01);
    EXPECT_NEAR(1e3 * p.qR, 10.794, 0.01);
    EXPECT_NEAR(1e3 * p.St, 32.500, 0.01);  // on a new wheel 18 mm from the vertex = 10 mm above the datum
    EXPECT_FALSE(p.Tw);
}

TEST(WheelControlParameters, UniformTreadWear) {
    // 1 mm off the tread (blended in over the flange root), the flange untouched: Tw = 1 mm; Sd
    // is now measured 1 mm nearer the tip (at F = 9 mm), St stays.
    const Profile reference = makeS1002();
    const Profile worn = wornS1002([](double y) { return 1e-3 * smoothstep(y, -0.030, -0.020); },
                                   [](double) { return 0.0; });
    const WheelControlParameters p = wheelControlParameters(worn, &reference);
    EXPECT_NEAR(1e3 * *p.Tw, 1.0, 1e-4);
    EXPECT_NEAR(1e3 * *p.dSd, 32.5 - (s1002FlankAt(9.0) + 70.0), 2e-3);
    EXPECT_NEAR(1e3 * *p.dSt, 0.0, 1e-4);
    EXPECT_NEAR(1e3 * p.Sh, 29.0, 1e-4);
}

TEST(WheelControlParameters, FlankWear) {
    // The flank moved 0.8 mm towards the flange back between 5 and 20 mm below the datum
    // (blended to zero towards the tip and the root): dSd = dSt = 0.8 mm, Tw = 0.
    const Profile reference = makeS1002();
    const Profile worn = wornS1002([](double) { return 0.0; }, [](double z) {
        const double depth = -z;  // below the datum
        return -0.8e-3 * smoothstep(depth, 0.002, 0.005) * (1.0 - smoothstep(depth, 0.020, 0.024));
    });
    const WheelControlParameters p = wheelControlParameters(worn, &reference);
    EXPECT_NEAR(1e3 * *p.dSd, 0.8, 1e-3);
    EXPECT_NEAR(1e3 * *p.dSt, 0.8, 1e-3);
    EXPECT_NEAR(1e3 * *p.Tw, 0.0, 1e-6);
}

TEST(RailControlParameters, HeadAndGaugeCornerWear) {
    // Reference: face at −36 mm, R13 corner, top at 0. Worn: face and top 2 mm in, corner R8
    // centred on the reference corner's 45° line.
    const Profile reference = railHead(-36.0, 0.0, 13.0, "reference head");
    const Profile worn = railHead(-34.0, -2.0, 8.0, "worn head");
    const RailControlParameters p = railControlParameters(worn, reference);
    EXPECT_NEAR(1e3 * p.W1, 2.0, 1e-4);
    // 12 mm below the reference top the reference is still on its corner arc (down to 13 mm).
    EXPECT_NEAR(1e3 * p.W2, -34.0 - (-23.0 - std::sqrt(13.0 * 13.0 - 1.0)), 1e-4);
    EXPECT_NEAR(1e3 * p.W4, 2.0, 1e-4);  // 12 mm below the worn top: both on their faces
    // Along the 45° normal: 13 − (√2·(13 − 2 − 8) + 8) mm.
    EXPECT_NEAR(1e3 * p.W3, 13.0 - (std::sqrt(2.0) * 3.0 + 8.0), 2e-3);
}

TEST(RailControlParameters, TopWearOnly) {
    // A flat cut 1 mm into the top: W1 = 1 mm; the face and the 45° point (3.8 mm down) untouched.
    const Profile reference = railHead(-36.0, 0.0, 13.0, "reference head");
    std::vector<Eigen::Vector2d> cut;
    for (const Eigen::Vector2d& p : reference.points()) cut.emplace_back(p.x(), std::min(p.y(), -1e-3));
    const RailControlParameters p = railControlParameters(Profile(ProfileKind::Rail, cut, "cut"), reference);
    EXPECT_NEAR(1e3 * p.W1, 1.0, 1e-4);
    EXPECT_NEAR(1e3 * p.W2, 0.0, 1e-4);
    EXPECT_NEAR(1e3 * p.W3, 0.0, 1e-4);
    EXPECT_NEAR(1e3 * p.W4, 0.0, 1e-4);
}

TEST(ControlParameters, ProfilesWithoutTheirPointsAreErrors) {
    Profile noBack = makeS1002();
    noBack.setFlangeBack(std::nullopt);
    EXPECT_THROW(wheelControlParameters(noBack), Error);
    WheelMeasuringPoints far;
    far.L2 = 0.300;  // datum beyond the rim
    EXPECT_THROW(wheelControlParameters(makeS1002(), nullptr, far), Error);
}
