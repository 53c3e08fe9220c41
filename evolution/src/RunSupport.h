#pragma once
// What the wheel-wear and rail-wear runs share around their loops: the thread count, the
// progress bar and the grouping of alike items (internal header).

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "railwear/evolution/WheelWearEvolution.h"
#include "railwear/wear/WearBurstWatch.h"

namespace railwear::detail {

/// --threads, else the project's, else all cores.
inline int threadCount(const EvolutionOptions& options, int projectThreads) {
    return options.threads > 0 ? options.threads : projectThreads > 0 ? projectThreads : tbb::info::default_concurrency();
}

/// "[#####     ] " with the ETA from the time since `started`: "ETA m:ss".
inline std::string progressBar(int done, int total, std::chrono::steady_clock::time_point started) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    constexpr int width = 30;
    const int filled = total > 0 ? width * done / total : width;
    const int eta = static_cast<int>(done > 0 ? elapsed / done * (total - done) : 0.0);
    char b[32];
    std::snprintf(b, sizeof b, " ETA %d:%02d", eta / 60, eta % 60);
    return "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "]" + b;
}

/// A run loop's watch on its steps' largest depths (WearBurstWatch.h): a burst is warned of in
/// the run's log and, unless quiet, on the terminal, with the run that booked most of it.
class BurstReport {
public:
    /// `one`, `those`: what the loop's steps are called ("step", "steps"; "iteration", ...).
    BurstReport(const char* one, const char* those, bool quiet) : one_(one), those_(those), quiet_(quiet) {}

    /// Step `index` wore `depth` deep; `source`() names the run that booked most of it, asked
    /// for only if it is a burst.
    template <class Source>
    void next(int index, double depth, Source&& source, std::string& log) {
        const auto burst = watch_.next(depth);
        if (!burst) return;
        char b[400];
        std::snprintf(b, sizeof b,
                      "warning: %s %d wore %.4f mm deep, %.0f times the median of the %s before (%.4f mm), most "
                      "of it from %s: check that run (a wheelset chattering or sliding where its contact jumps)\n",
                      one_, index, 1e3 * depth, burst->ratio, those_, 1e3 * burst->median, source().c_str());
        log += b;
        ++count_;
        if (!quiet_) std::fprintf(stderr, "\n%s", b);
    }
    int count() const { return count_; }

private:
    WearBurstWatch watch_;
    const char *one_, *those_;
    bool quiet_;
    int count_ = 0;
};

/// For every item n < count, the first m ≤ n that is `same` (m, n) among those that are their
/// own: the item whose work (a contact table, a worn profile) item n takes over.
template <class Same>
std::vector<std::size_t> firstAlike(std::size_t count, Same&& same) {
    std::vector<std::size_t> source(count);
    for (std::size_t n = 0; n < count; ++n) {
        source[n] = n;
        for (std::size_t m = 0; m < n && source[n] == n; ++m)
            if (source[m] == m && same(m, n)) source[n] = m;
    }
    return source;
}

/// Runs `task`(m) for every m < count in parallel; an exception is rethrown after all have run,
/// the one of the lowest m, so that the error a run reports does not depend on the threads.
template <class Task>
void parallelForEach(std::size_t count, Task&& task) {
    std::vector<std::exception_ptr> failed(count);
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t m) {
        try {
            task(m);
        } catch (...) {
            failed[m] = std::current_exception();
        }
    });
    for (const auto& e : failed)
        if (e) std::rethrow_exception(e);
}

/// With `build` (n), the items that are their own source (firstAlike), in parallel; then with
/// `share` (n, source[n]) every other one, also in parallel (each share writes only its own item
/// and reads a built one). For contact tables, worn profiles and control parameters alike.
template <class Build, class Share>
void buildOnce(const std::vector<std::size_t>& source, Build&& build, Share&& share) {
    std::vector<std::size_t> own, shared;
    for (std::size_t n = 0; n < source.size(); ++n) (source[n] == n ? own : shared).push_back(n);
    parallelForEach(own.size(), [&](std::size_t m) { build(own[m]); });
    parallelForEach(shared.size(), [&](std::size_t m) { share(shared[m], source[shared[m]]); });
}

}  // namespace railwear::detail
