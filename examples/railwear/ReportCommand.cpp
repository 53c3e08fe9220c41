// railwear report: the HTML report (SVG plots) of a wheel-wear results directory.

#include <cstdio>

#include "CommandLine.h"
#include "Commands.h"
#include "railwear/contact/Error.h"
#include "railwear/evolution/WheelWearReport.h"

namespace railwear::cli {

int runReport(const std::vector<std::string>& args) {
    const CommandLine cl(args, {}, {"help"});
    if (cl.flag("help")) {
        std::fputs("usage: railwear report RESULTS_DIR\n"
                   "Writes RESULTS_DIR/report.html: new and worn profiles with the flange close-up, wear depth\n"
                   "along the profile, Sd, Sh, qR and Tw against mileage for every wheel.\n",
                   stdout);
        return 0;
    }
    if (cl.positionals().size() != 1) throw Error("give exactly one RESULTS_DIR (see railwear report --help)");
    std::printf("%s\n", writeWheelWearReport(cl.positionals().front()).c_str());
    return 0;
}

}  // namespace railwear::cli
