#pragma once
/// @file
/// The rail-wear evolution (reference manual 16.2): one iteration runs every numerical
/// experiment of every family (RailWearProject.h) on the unchanged rail profiles, each with its
/// own Simbody system, in parallel; an experiment ends when its last wheelset has passed S_e.
/// The rails' wear, booked between S_b and S_e, is summed with the weights α_i·β_ij in a fixed
/// order (16.20), scaled by c_scale = M_it / Σ α_i·β_ij·M_v — the tonnage of an iteration over
/// the mass of the weighted mean vehicle the experiments stand for (16.18) —, smoothed, turned
/// into depth δ = w̃/((S_e − S_b)·h) (16.21) and applied to both rails; the total tonnage is
/// N_it·M_it (16.19). Rails keep the mounting of the new profiles.
///
/// Results in the output directory, every saved iteration (RailWearOutputs) and the last:
/// - rail-control-parameters.csv (`iteration,tonnage_Mt,rail,W1_mm,W2_mm,W3_mm,W4_mm`, iteration
///   0 the new profiles) and profiles/iteration-NNNNNN/{left,right}.prf;
/// - experiments.csv: the numerical experiments (number, family, weight α_i·β_ij, speed, mass,
///   alternatives), written at the start;
/// - wear-depth/iteration-NNNNNN.csv when asked: `rail,arc_mm,iteration_depth_mm,total_depth_mm`
///   along the new profile's normal, of the iteration and in total;
/// - rcf/iteration-NNNNNN/experiment-NNN-{left,right}.csv, the rails' RCF data sets when asked:
///   the patches under every wheelset as it passes each rail section (RcfRecorder.h's columns);
/// - variables/iteration-NNNNNN/experiment-NNN.csv, the list of variables every
///   `variablesEvery` iterations (TimeHistory.h's columns);
/// - run.log, and state.rwstate (the rail profiles and the position), from which --continue
///   resumes at the last saved iteration with results identical to an uninterrupted run. The CSV
///   and log grow by appending (see WheelWearEvolution.h), the rest is written atomically.

#include "railwear/evolution/RailWearProject.h"
#include "railwear/evolution/WheelWearEvolution.h"

namespace railwear {

struct RailWearResult {
    int iterations = 0;       ///< done
    double tonnage = 0.0;     ///< [kg]
    std::string stopReason;   ///< "done", or why it stopped
    double wall = 0.0;        ///< [s]
    /// Iterations far deeper than the iterations before them (WearBurstWatch.h), each warned of
    /// in the run log with the experiment it came from.
    int bursts = 0;
};

/// @throws Error for bad project data, a degenerated profile (when interrupting on it) or a run
/// that derails
RailWearResult runRailWear(const RailWearProject& project, const EvolutionOptions& options);

}  // namespace railwear
