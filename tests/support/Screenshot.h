#pragma once
// A headless-Chromium screenshot of an HTML page, for tests that check a report renders
// (cmake/install-deps.sh --tests installs Chromium; callers skip without it).

#include <cstdlib>
#include <filesystem>
#include <string>

namespace railwear::test {

inline bool haveChromium() { return std::filesystem::exists("/usr/bin/chromium"); }

/// Renders `page` into `png` (1400 × 2000 pixels) with a profile directory under `scratch`;
/// returns Chromium's exit status.
inline int screenshot(const std::filesystem::path& page, const std::filesystem::path& png,
                      const std::filesystem::path& scratch) {
    const std::string command = "/usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --disable-quic --no-first-run "
                                "--disable-background-networking --disable-component-update --disable-sync "
                                "--user-data-dir=" + (scratch / "chromium").string() +
                                " --window-size=1400,2000 --screenshot=" + png.string() + " file://" +
                                std::filesystem::absolute(page).string() + " > /dev/null 2>&1";
    return std::system(command.c_str());
}

}  // namespace railwear::test
