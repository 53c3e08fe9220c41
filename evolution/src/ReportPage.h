// What the wheel-wear and rail-wear reports share: reading the results' CSV files with errors
// naming file and line, profile outlines as plot series, and the page around the plots
// (internal header).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "SvgPlot.h"
#include "railwear/contact/Profile.h"

namespace railwear::detail {

/// The comma-separated fields of a CSV line.
std::vector<std::string> csvFields(const std::string& line);

/// A numeric field of line `number` of `path`. @throws Error naming both
double numberAt(const std::string& text, const std::filesystem::path& path, int number);

/// The profile's points in mm.
PlotSeries outline(const Profile& profile, const std::string& name, bool dashed);

/// The page up to its first heading's end: `title` as <title> and <h1>, then `intro` (HTML).
std::string pageStart(const std::string& title, const std::string& intro);
/// Ends the page and writes it to DIR/report.html, atomically; returns that path.
std::string writePage(const std::filesystem::path& dir, std::string html);

}  // namespace railwear::detail
