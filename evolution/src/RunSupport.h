#pragma once
// What the wheel-wear and rail-wear runs share around their loops: the thread count and the
// progress bar (internal header).

#include <oneapi/tbb/info.h>

#include <cstdio>
#include <string>

#include "railwear/evolution/WheelWearEvolution.h"

namespace railwear::detail {

/// --threads, else the project's, else all cores.
inline int threadCount(const EvolutionOptions& options, int projectThreads) {
    return options.threads > 0 ? options.threads : projectThreads > 0 ? projectThreads : tbb::info::default_concurrency();
}

/// "[#####     ] " with the ETA from the time so far: "ETA m:ss".
inline std::string progressBar(int done, int total, double elapsed) {
    constexpr int width = 30;
    const int filled = total > 0 ? width * done / total : width;
    const int eta = static_cast<int>(done > 0 ? elapsed / done * (total - done) : 0.0);
    char b[32];
    std::snprintf(b, sizeof b, " ETA %d:%02d", eta / 60, eta % 60);
    return "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "]" + b;
}

}  // namespace railwear::detail
