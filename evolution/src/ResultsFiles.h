#pragma once
// Files of a results directory: those that grow by appending, and the rows of the wear-depth
// files (internal header).

#include <cstdint>
#include <filesystem>
#include <string>

#include "railwear/contact/Profile.h"

namespace railwear::detail {

/// Appends `text` and flushes. @throws Error naming the file
void append(const std::filesystem::path& path, const std::string& text);

/// Cuts the file back to `size` bytes (to a saved step, on --continue). @throws Error naming the
/// file if it is shorter
void cutBack(const std::filesystem::path& path, std::uintmax_t size);

/// CSV rows "name,arc_mm,step_depth_mm,total_depth_mm" every 0.5 mm of the new profile's arc: the
/// depth of `after` below `reference` along its normal (WearDepth.h), and that less the depth of
/// `before` (the profile of the previous saved step). Arcs where either depth is not defined are
/// left out.
std::string depthRows(const std::string& name, const Profile& reference, const Profile& before, const Profile& after);

}  // namespace railwear::detail
