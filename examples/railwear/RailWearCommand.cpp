// railwear rail-wear: the rail profile wear evolution of a project (reference manual 16.2).

#include <cstdio>

#include "CommandLine.h"
#include "Commands.h"
#include "EvolutionOptions.h"
#include "railwear/contact/Error.h"
#include "railwear/evolution/RailWearEvolution.h"
#include "railwear/evolution/RailWearProject.h"

namespace railwear::cli {
namespace {

constexpr const char* kHelp =
    "usage: railwear rail-wear PROJECT.xml --out DIR [--threads N] [--continue] [--full] [--quiet] [--dry-run]\n"
    "Runs every numerical experiment of every vehicle family on the track's rails, iteration by\n"
    "iteration, and writes DIR/rail-control-parameters.csv, the rail profiles of every saved\n"
    "iteration, experiments.csv, run.log and a state file that --continue resumes from; as the\n"
    "project's <results> ask, wear depth, the list of variables and RCF data sets (see README).\n"
    "railwear report DIR draws the results. --dry-run lists the tree of\n"
    "alternatives (experiments and weights) and stops. Without --full the project's <quick>\n"
    "setting runs.\n";

}  // namespace

int runRailWear(const std::vector<std::string>& args) {
    const CommandLine cl(args, {"out", "threads"}, {"help", "continue", "full", "quiet", "dry-run"});
    if (cl.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (cl.positionals().size() != 1) throw Error("give exactly one PROJECT.xml (see railwear rail-wear --help)");
    const RailWearProject full = readRailWearProject(cl.positionals().front());
    const RailWearProject project = cl.flag("full") ? full : quickProject(full);
    if (cl.flag("dry-run")) {
        std::fputs(describeAlternatives(project).c_str(), stdout);
        return 0;
    }
    const auto out = cl.value("out");
    if (!out) throw Error("--out DIR is required");
    const RailWearResult r = railwear::runRailWear(project, evolutionOptions(cl, *out));
    std::printf("%s: %d iterations, %.1f Mt in %.1f s (%s); results in %s\n", project.name.c_str(), r.iterations,
                r.tonnage * 1e-9, r.wall, r.stopReason.c_str(), out->c_str());
    reportBursts(r.bursts, "iterations", *out);
    return 0;
}

}  // namespace railwear::cli
