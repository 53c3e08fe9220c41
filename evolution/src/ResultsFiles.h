#pragma once
// Files of a results directory that grow by appending (internal header).

#include <cstdint>
#include <filesystem>
#include <string>

namespace railwear::detail {

/// Appends `text` and flushes. @throws Error naming the file
void append(const std::filesystem::path& path, const std::string& text);

/// Cuts the file back to `size` bytes (to a saved step, on --continue). @throws Error naming the
/// file if it is shorter
void cutBack(const std::filesystem::path& path, std::uintmax_t size);

}  // namespace railwear::detail
