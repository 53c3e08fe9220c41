#pragma once
// What railwear wheel-wear and rail-wear read alike from their command lines, and say alike.

#include <cstdio>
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

/// The last line of a run with bursts of wear (`what`: "wear steps", "iterations").
inline void reportBursts(int bursts, const char* what, const std::string& out) {
    if (bursts > 0)
        std::printf("warning: %d %s far deeper than the %s before them (see %s/run.log)\n", bursts, what, what,
                    out.c_str());
}

}  // namespace railwear::cli
