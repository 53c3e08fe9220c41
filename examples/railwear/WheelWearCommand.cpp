// railwear wheel-wear: the wheel profile wear evolution of a project (reference manual 16.1):
// by default the project's quick setting, with --full as the project gives it.

#include <cstdio>

#include "CommandLine.h"
#include "Commands.h"
#include "EvolutionOptions.h"
#include "railwear/contact/Error.h"
#include "railwear/evolution/WheelWearEvolution.h"

namespace railwear::cli {
namespace {

constexpr const char* kHelp =
    "usage: railwear wheel-wear PROJECT.xml --out DIR [--threads N] [--continue] [--full] [--quiet]\n"
    "(--out may be left out where the project gives <results directory=...>)\n"
    "Runs the project's configurations and speeds in parallel in lock-step wear steps and writes\n"
    "DIR/control-parameters.csv, the profiles of every saved step, run.log and a state file that\n"
    "--continue resumes from. Without --full, the project's <quick> setting runs (fewer steps,\n"
    "shorter wear sections): the full project is one flag away.\n";

}  // namespace

int runWheelWear(const std::vector<std::string>& args) {
    const CommandLine cl(args, {"out", "threads"}, {"help", "continue", "full", "quiet"});
    if (cl.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (cl.positionals().size() != 1) throw Error("give exactly one PROJECT.xml (see railwear wheel-wear --help)");
    const WheelWearProject full = readWheelWearProject(cl.positionals().front());
    const auto out = cl.value("out") ? cl.value("out") : full.resultsDirectory;
    if (!out) throw Error("give --out DIR (the project names no <results directory=...>)");
    const WheelWearProject project = cl.flag("full") ? full : quickProject(full);
    const EvolutionResult r = railwear::runWheelWear(project, evolutionOptions(cl, *out));
    std::printf("%s: %d wear steps, %.0f km in %.1f s (%s); results in %s\n", project.name.c_str(), r.steps,
                r.mileage * 1e-3, r.wall, r.stopReason.c_str(), out->c_str());
    reportBursts(r.bursts, "wear steps", *out);
    return 0;
}

}  // namespace railwear::cli
