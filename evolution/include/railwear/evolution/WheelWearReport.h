#pragma once
/// @file
/// The report of a wheel-wear run: one self-contained HTML page (inline SVG, no scripts) with
/// what a railway engineer looks at first — new against worn profiles of every wheelset and
/// their flange close-up, the accumulated wear depth along the profile, Sd, Sh, qR and Tw against
/// mileage for every wheel, and a table of the control parameters at the start and the end.
/// Read from the results directory that `railwear wheel-wear` wrote (see WheelWearEvolution.h).

#include <string>

namespace railwear {

/// Writes DIR/report.html (atomically) and returns its path.
/// @throws Error naming the file when the directory lacks control-parameters.csv or the profiles
/// of step 0, or a file in it is malformed
std::string writeWheelWearReport(const std::string& resultsDir);

}  // namespace railwear
