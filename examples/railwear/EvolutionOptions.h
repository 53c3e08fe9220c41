#pragma once
// What railwear wheel-wear and rail-wear read alike from their command lines.

#include <string>

#include "CommandLine.h"
#include "railwear/evolution/WheelWearEvolution.h"

namespace railwear::cli {

/// --threads, --continue and --quiet, with the results directory `out`.
inline EvolutionOptions evolutionOptions(const CommandLine& cl, const std::string& out) {
    EvolutionOptions o;
    o.out = out;
    o.threads = static_cast<int>(cl.number("threads", 0.0));
    o.resume = cl.flag("continue");
    o.quiet = cl.flag("quiet");
    return o;
}

}  // namespace railwear::cli
