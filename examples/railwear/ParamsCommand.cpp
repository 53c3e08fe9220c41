// railwear params: wear control parameters of a wheel or rail profile (mm), optionally against
// a reference profile: Sd, Sh, qR, St (and Tw, dSd, dSt) for wheels, W1–W4 for rails.

#include <cmath>
#include <cstdio>

#include "CommandLine.h"
#include "Commands.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/wear/ControlParameters.h"
#include "railwear/wear/RailAlignment.h"

namespace railwear::cli {
namespace {

constexpr const char* kHelp =
    "usage: railwear params PROFILE [--reference PROFILE] (--wheel|--rail)\n"
    "                       [--flange-back MM] [--L1 2] [--L2 70] [--L3 10] [--st-depth 18]\n"
    "                       [--H 12] [--alpha 45] [--align [--align-from 28]]\n"
    "Prints the wear control parameters as CSV, 'name,value_mm': for a wheel Sd, Sh, qR, St\n"
    "(and Tw, dSd, dSt against the reference); for a rail W1, W2, W3, W4 (a reference is needed).\n"
    "--align: a measured rail is first put onto the reference by the unworn field side of its\n"
    "head (lateral y >= --align-from mm on the reference); the motion found goes to stderr.\n"
    "PROFILE is a file or a standard name (S1002, GOST10791, 60E1, R65).\n";

void row(const char* name, double metres) { std::printf("%s,%.3f\n", name, 1e3 * metres); }

int wheel(const CommandLine& cl, const std::string& path) {
    ProfileReadOptions options;
    if (const auto fb = cl.number("flange-back")) options.flangeBack = *fb * 1e-3;
    const Profile profile = loadProfile(path, ProfileKind::Wheel, options);
    std::optional<Profile> reference;
    if (const auto r = cl.value("reference")) reference = loadProfile(*r, ProfileKind::Wheel, options);
    WheelMeasuringPoints m;
    m.L1 = 1e-3 * cl.number("L1", 1e3 * m.L1);
    m.L2 = 1e-3 * cl.number("L2", 1e3 * m.L2);
    m.L3 = 1e-3 * cl.number("L3", 1e3 * m.L3);
    m.stDepth = 1e-3 * cl.number("st-depth", 1e3 * m.stDepth);
    const WheelControlParameters p = wheelControlParameters(profile, reference ? &*reference : nullptr, m);
    std::printf("name,value_mm\n");
    row("Sd", p.Sd);
    row("Sh", p.Sh);
    row("qR", p.qR);
    row("St", p.St);
    if (p.Tw) {
        row("Tw", *p.Tw);
        row("dSd", *p.dSd);
        row("dSt", *p.dSt);
    }
    return 0;
}

int rail(const CommandLine& cl, const std::string& path) {
    const auto referencePath = cl.value("reference");
    if (!referencePath) throw Error("rail wear parameters are measured against a reference: give --reference", "", 0, "--reference");
    RailMeasuringPoints m;
    m.H = 1e-3 * cl.number("H", 1e3 * m.H);
    m.alpha = cl.number("alpha", 45.0) * M_PI / 180.0;
    const Profile reference = loadProfile(*referencePath, ProfileKind::Rail);
    Profile measured = loadProfile(path, ProfileKind::Rail);
    if (cl.flag("align")) {
        RailAlignmentOptions o;
        o.windowFrom = 1e-3 * cl.number("align-from", 1e3 * o.windowFrom);
        const RailAlignment a = alignRail(measured, reference, o);
        std::fprintf(stderr, "aligned: turned %.3f mrad, shifted %.3f mm laterally and %.3f mm vertically; %.1f um rms over %d points\n",
                     1e3 * a.rotation, 1e3 * a.shift.x(), 1e3 * a.shift.y(), 1e6 * a.rms, a.points);
        measured = aligned(measured, a);
    }
    const RailControlParameters p = railControlParameters(measured, reference, m);
    std::printf("name,value_mm\n");
    row("W1", p.W1);
    row("W2", p.W2);
    row("W3", p.W3);
    row("W4", p.W4);
    return 0;
}

}  // namespace

int runParams(const std::vector<std::string>& args) {
    const CommandLine cl(args, {"reference", "flange-back", "L1", "L2", "L3", "st-depth", "H", "alpha", "align-from"},
                         {"help", "wheel", "rail", "align"});
    if (cl.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (cl.positionals().size() != 1) throw Error("give exactly one PROFILE (see railwear params --help)");
    if (cl.flag("wheel") == cl.flag("rail")) throw Error("say whether the profile is a --wheel or a --rail");
    const std::string& path = cl.positionals().front();
    return cl.flag("wheel") ? wheel(cl, path) : rail(cl, path);
}

}  // namespace railwear::cli
