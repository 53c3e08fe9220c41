// Rail heads of EN 13674-1 60E1, the UIC 60 of the benchmark files and GOST R 51685 R65, built
// as the tangent chains their
// standards draw: crown arc, shoulder arc, gauge-corner arc, 1:20 side face, lower corner
// fillet, underside line. Only the head is generated: wheels touch nothing below it.

#include <algorithm>

#include "railwear/contact/ProfilePath.h"
#include "railwear/contact/StandardProfiles.h"

namespace railwear {
namespace {

struct RailHeadShape {
    const char* name;
    double crownRadius, crownEnd;        // crown arc, centred on the axis, to y = crownEnd
    double shoulderRadius, shoulderEnd;  // tangent shoulder arc to y = shoulderEnd
    double cornerRadius;                 // gauge-corner arc down to the side-face slope
    double sideSlope;                    // side face widens downwards by this per unit depth
    double lowerCornerRadius;            // fillet between side face and underside
    double undersideDepth, undersideSlope;  // underside line meets the axis at this depth
    double undersideLength;              // how much of the underside to keep
};

// EN 13674-1: widths 20.456 and 52.053 mm where R300 and R80 end; underside 1:2.75 through
// the axis 51 mm below the top.
constexpr RailHeadShape k60E1{"60E1", 300.0, 20.456 / 2, 80.0, 52.053 / 2, 13.0, 1.0 / 20.0,
                              3.0, 51.0, 1.0 / 2.75, 5.0};
// UIC 60 as the Manchester benchmark's "UIC60 v3" file and the Kik-Piotrowski reference code's
// uic60i00.rail draw it: the same radii, but R300 to ±10.5 mm and R80 to ±25.988 mm (their arcs
// fit those files to < 1 µm; the R13 then meets the 1:20 side at ±36.000 mm). It stands up to
// 40 µm above 60E1 on the shoulders.
constexpr RailHeadShape kUic60{"UIC60", 300.0, 21.0 / 2, 80.0, 51.976 / 2, 13.0, 1.0 / 20.0,
                               3.0, 51.0, 1.0 / 2.75, 5.0};
// GOST R 51685 App. Г: A = 20.0328, B = 49.0859 mm; underside 1:4 through the axis 45 mm below.
constexpr RailHeadShape kR65{"R65", 500.0, 20.0328 / 2, 80.0, 49.0859 / 2, 15.0, 1.0 / 20.0,
                             5.0, 45.0, 1.0 / 4.0, 5.0};

Profile makeRailHead(const RailHeadShape& shape) {
    // Right half from the crown top outwards, then mirrored: the head is symmetric.
    ProfilePath path({0.0, 0.0}, {1.0, 0.0});
    path.arcToLateral(shape.crownRadius, Turn::Clockwise, shape.crownEnd)
        .arcToLateral(shape.shoulderRadius, Turn::Clockwise, shape.shoulderEnd)
        .arcToHeading(shape.cornerRadius, Turn::Clockwise, {shape.sideSlope, -1.0})
        .filletToLine(shape.lowerCornerRadius, Turn::Clockwise, {0.0, -shape.undersideDepth},
                      {-1.0, -shape.undersideSlope})
        .line(shape.undersideLength);
    const std::vector<Eigen::Vector2d> half = path.points(0.1);
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(2 * half.size());
    for (auto it = half.rbegin(); it + 1 != half.rend(); ++it) pts.emplace_back(-it->x(), it->y());
    pts.insert(pts.end(), half.begin(), half.end());
    for (auto& p : pts) p *= 1e-3;
    return Profile(ProfileKind::Rail, std::move(pts), shape.name);
}

}  // namespace

Profile make60E1() { return makeRailHead(k60E1); }
Profile makeUic60() { return makeRailHead(kUic60); }
Profile makeR65() { return makeRailHead(kR65); }

}  // namespace railwear
