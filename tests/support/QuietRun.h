#pragma once
// The options of a wear-evolution run in a test: results in `out`, no progress bar.

#include <filesystem>

#include "railwear/evolution/WheelWearEvolution.h"

namespace railwear::test {

inline EvolutionOptions quietRun(const std::filesystem::path& out, int threads, bool resume) {
    EvolutionOptions o;
    o.out = out.string();
    o.threads = threads;
    o.quiet = true;
    o.resume = resume;
    return o;
}

}  // namespace railwear::test
