#pragma once
/// @file
/// The wheel-wear evolution (reference manual 16.1, Figure 16.9): every (configuration, speed)
/// of a project is a task with its own Simbody system, run in parallel on a TBB task graph in
/// lock-step: in each wear step every task runs its next stretch of its wear section while
/// WearRecorders book the wear of every wheel; then the tasks meet, their wear is scaled to the
/// step's mileage (16.11), averaged for the symmetries (16.13, 16.14), summed with the weights
/// (16.15), smoothed, turned into depth (16.16) and applied to the shared wheel profiles
/// (16.17); the runs continue from their states with the new profiles — the contact tables
/// rebuilt for them at every step, or once the profiles have moved by more than the project's
/// table tolerance since the tables were last built. Each iteration restarts
/// the runs from the start of each configuration with the latest profiles. Everything that is
/// combined is combined in a fixed order, so results do not depend on the number of threads.
///
/// The wear section and its steps: a wear step is 1/N_ws of the stretch over which every
/// wheelset of the vehicle is inside [S_bi, S_i] (the car body from S_bi + l to S_i − l, l half
/// the vehicle's wheelset spread), so that every wheelset wears over the whole step and the
/// scale factor is c = km_step·N_ws/(S_i − S_bi − 2l), eq. 16.11 for that stretch.
///
/// Results in the output directory, each file written atomically: control-parameters.csv
/// (`step,mileage_km,wheelset,side,Sd_mm,Sh_mm,qR_mm,Tw_mm,St_mm,dSd_mm,dSt_mm`), profiles of
/// every wheel at every saved step (profiles/step-NNNNNN/wsK-left.prf), wear depth of the step
/// and accumulated (wear-depth/step-NNNNNN.csv, if asked), run.log, and state.rwstate, from
/// which a run resumes (--continue) at the last saved step with results identical to an
/// uninterrupted run.

#include <string>

#include "railwear/evolution/WheelWearProject.h"

namespace railwear {

struct EvolutionOptions {
    std::string out;      ///< results directory
    int threads = 0;      ///< 0: the project's, or all cores
    bool resume = false;  ///< continue from out/state.rwstate
    bool quiet = false;   ///< no progress bar
};

struct EvolutionResult {
    int steps = 0;            ///< wear steps done (all iterations)
    double mileage = 0.0;     ///< [m]
    std::string stopReason;   ///< finish condition met, or "done"
    double wall = 0.0;        ///< [s]
    /// Wear steps far deeper than the steps before them (WearBurstWatch.h), each warned of in
    /// the run log with the run it came from.
    int bursts = 0;
};

/// @throws Error for bad project data, a degenerated profile (when interrupting on it) or a run
/// that derails
EvolutionResult runWheelWear(const WheelWearProject& project, const EvolutionOptions& options);

}  // namespace railwear
