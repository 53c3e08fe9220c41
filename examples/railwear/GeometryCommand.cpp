// railwear geometry: rigid contact points of a wheelset against its lateral displacement.
// Output follows CONTACT's conventions so that rows compare directly with CONTACT's: the
// wheelset displacement y and the positions on the profiles are positive to the RIGHT of the
// track, the contact angle is the rotation of the contact frame about the track x axis (flange
// contact: positive on the left wheel, negative on the right), and yaw is positive clockwise
// seen from above.

#include <cstdio>

#include "CommandLine.h"
#include "Commands.h"
#include "TrackOptions.h"
#include "railwear/contact/Conicity.h"
#include "railwear/contact/Error.h"

namespace railwear::cli {
namespace {

constexpr const char* kHelp =
    "usage: railwear geometry [--wheel NAME|FILE] [--wheel-right NAME|FILE] [--rail NAME|FILE]\n"
    "                         [--rail-right NAME|FILE] [--inclination 1:40] [--gauge 1435]\n"
    "                         [--gauge-depth 14] [--back-to-back 1360] [--radius 460]\n"
    "                         [--flange-back MM] [--y 0:0.5:10] [--yaw MRAD] [--roll RAD]\n"
    "Prints one CSV row per lateral displacement and contact point (lengths in mm).\n"
    "Standard profiles: S1002, GOST10791 (wheels), 60E1, UIC60, R65 (rails).\n"
    "The equivalent conicity at 3 mm amplitude (EN 15302 harmonic linearisation) goes to stderr.\n";

}  // namespace

int runGeometry(const std::vector<std::string>& args) {
    const CommandLine cl(args, wheelsetOptionNames({"y", "yaw", "roll"}), {"help"});
    if (cl.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const WheelsetContactGeometry geometry = wheelsetGeometryFrom(cl);
    const std::vector<double> ys = parseRange(cl.value("y", "0:0.5:10"), "--y");
    const double yaw = -cl.number("yaw", 0.0) * 1e-3;  // CONTACT's yaw is about z down
    const std::optional<double> roll = cl.number("roll");

    ContactWorkspace ws;
    WheelsetContact contact;
    std::printf("y_mm,side,point,rail_y_mm,wheel_y_mm,contact_angle_rad,rolling_radius_mm,roll_rad\n");
    for (double yMm : ys) {
        const WheelsetPose pose = geometry.solveRigid(-yMm * 1e-3, yaw, roll, ws);
        geometry.evaluate(pose, contact, ws);
        for (Side side : {Side::Left, Side::Right}) {
            const double mirror = side == Side::Left ? -1.0 : 1.0;  // profile y → track right
            const SideContact& sc = contact.side(side);
            // With a prescribed roll only one wheel touches; like CONTACT, each wheel is then
            // taken as lowered onto its own rail, so points are measured from its own lowest.
            const double lowest = sc.points[sc.closest()].geometry.gap;
            int index = 0;
            for (int k = 0; k < sc.count; ++k) {
                const auto& g = sc.points[k].geometry;
                if (g.gap - lowest > kTouchingGap) continue;
                std::printf("%.4f,%s,%d,%.4f,%.4f,%.5f,%.4f,%.6f\n", yMm, toString(side), ++index,
                            mirror * g.railLateral * 1e3, mirror * g.wheelLateral * 1e3,
                            -mirror * g.contactAngle, g.rollingRadius * 1e3, pose.roll);
            }
        }
    }
    std::fprintf(stderr, "equivalent conicity at 3 mm amplitude: %.4f\n",
                 equivalentConicity(geometry, 3e-3, roll));
    return 0;
}

}  // namespace railwear::cli
