#pragma once
// A scratch directory per test process and whole-file reading, for tests that write result
// directories.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace railwear::test {

/// temp/railwear-test-<name>-<pid>, created once.
inline const std::filesystem::path& scratch(const std::string& name) {
    static const std::filesystem::path dir = [&] {
        const auto d = std::filesystem::temp_directory_path() / ("railwear-test-" + name + "-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace railwear::test
