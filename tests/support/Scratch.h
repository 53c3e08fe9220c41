#pragma once
// A scratch directory per test process and whole-file reading, for tests that write result
// directories.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

namespace railwear::test {

/// A directory removed with everything in it when the test process ends, unless a test failed
/// or the environment sets RAILWEAR_KEEP_SCRATCH (to look at the files): each test process
/// writes result directories of up to tens of megabytes.
class ScratchDirectory {
public:
    explicit ScratchDirectory(std::filesystem::path path) : path_(std::move(path)) {
        std::filesystem::create_directories(path_);
    }
    ~ScratchDirectory() {
        if (std::getenv("RAILWEAR_KEEP_SCRATCH") || ::testing::UnitTest::GetInstance()->Failed()) return;
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

/// temp/railwear-test-<name>-<pid>, created once per process (by the first name asked for: a
/// test program uses one) and removed at its end.
inline const std::filesystem::path& scratch(const std::string& name) {
    static const ScratchDirectory dir(std::filesystem::temp_directory_path() /
                                      ("railwear-test-" + name + "-" + std::to_string(::getpid())));
    return dir.path();
}

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace railwear::test
