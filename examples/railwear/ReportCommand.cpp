// railwear report: the HTML report (SVG plots) of a wheel-wear or rail-wear results directory.

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "CommandLine.h"
#include "Commands.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/TextFile.h"
#include "railwear/evolution/RailWearReport.h"
#include "railwear/evolution/WheelWearReport.h"

namespace railwear::cli {
namespace {

// "10,50,100" [Mt].
std::vector<double> tonnages(const std::string& text) {
    std::vector<double> out;
    std::istringstream in(text);
    for (std::string t; std::getline(in, t, ',');) out.push_back(io::parseNumber(t, "--tonnages"));
    return out;
}

}  // namespace

int runReport(const std::vector<std::string>& args) {
    const CommandLine cl(args, {"tonnages"}, {"help"});
    if (cl.flag("help")) {
        std::fputs("usage: railwear report RESULTS_DIR [--tonnages T1,T2,...]\n"
                   "Writes RESULTS_DIR/report.html. Wheel wear: new and worn profiles with the flange close-up,\n"
                   "wear depth along the profile, Sd, Sh, qR and Tw against mileage for every wheel. Rail wear:\n"
                   "both rails new and at the tonnages asked [Mt] (default: four evenly spaced and the last),\n"
                   "the gauge corner close-up, wear depth along the profile, W1-W4 against tonnage.\n",
                   stdout);
        return 0;
    }
    if (cl.positionals().size() != 1) throw Error("give exactly one RESULTS_DIR (see railwear report --help)");
    const std::string dir = cl.positionals().front();
    const bool rail = std::filesystem::exists(std::filesystem::path(dir) / "rail-control-parameters.csv");
    if (!rail && cl.value("tonnages")) throw Error("--tonnages is for rail-wear results", dir);
    const std::string page = rail ? writeRailWearReport(dir, tonnages(cl.value("tonnages", ""))) : writeWheelWearReport(dir);
    std::printf("%s\n", page.c_str());
    return 0;
}

}  // namespace railwear::cli
