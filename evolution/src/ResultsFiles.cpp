#include "ResultsFiles.h"

#include <fstream>

#include "railwear/contact/Error.h"

namespace railwear::detail {

namespace fs = std::filesystem;

// The CSV and the log grow by appending (rewriting them at every step would cost I/O growing with
// the square of the step count); the state file records their lengths, and --continue cuts them
// back to those, so what an interrupted append left is dropped.
void append(const fs::path& path, const std::string& text) {
    std::ofstream f(path, std::ios::app | std::ios::binary);
    f << text;
    f.flush();
    if (!f) throw Error("cannot append to the file", path.string());
}

void cutBack(const fs::path& path, std::uintmax_t size) {
    std::error_code ec;
    if (!fs::exists(path) || fs::file_size(path) < size)
        throw Error("the results file is shorter than the state file says: it was changed after the run", path.string());
    fs::resize_file(path, size, ec);
    if (ec) throw Error("cannot cut the file back to its saved length: " + ec.message(), path.string());
}


}  // namespace railwear::detail
