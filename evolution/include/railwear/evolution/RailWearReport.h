#pragma once
/// @file
/// The report of a rail-wear run: one self-contained HTML page (inline SVG, no scripts) with the
/// left and right rail profiles, new and at chosen tonnages, with a close-up of the gauge corner;
/// the accumulated wear depth along the profile's arc (when the run saved it); W1–W4 against tonnage
/// for both rails; and a table of W1–W4 at the start and the end. Read from the results
/// directory that `railwear rail-wear` wrote (see RailWearEvolution.h).

#include <string>
#include <vector>

namespace railwear {

/// Writes DIR/report.html (atomically) and returns its path. `tonnages` [Mt]: where to draw the
/// profiles, each at the nearest saved iteration (empty: four evenly spaced), with the new
/// profiles and the last.
/// @throws Error naming the file when the directory lacks rail-control-parameters.csv or the
/// profiles of iteration 0, or a file in it is malformed
std::string writeRailWearReport(const std::string& resultsDir, const std::vector<double>& tonnages = {});

}  // namespace railwear
