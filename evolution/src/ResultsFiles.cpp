#include "ResultsFiles.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "railwear/contact/AtomicFile.h"
#include "railwear/contact/Error.h"
#include "railwear/wear/WearDepth.h"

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

AppendedFiles::AppendedFiles(const fs::path& dir, const std::string& csvName) : csv_(dir / csvName), log_(dir / "run.log") {}

void AppendedFiles::start(const std::string& header) {
    writeFileAtomically(csv_.string(), header);
    writeFileAtomically(log_.string(), "");
    csvBytes_ = header.size();
    logBytes_ = 0;
}

void AppendedFiles::appendCsv(const std::string& rows) {
    append(csv_, rows);
    csvBytes_ += rows.size();
}

void AppendedFiles::appendLog(std::string& log) {
    append(log_, log);
    logBytes_ += log.size();
    log.clear();
}

void AppendedFiles::writeLengths(std::ostream& out) const { out << " " << csvBytes_ << " " << logBytes_; }

void AppendedFiles::readLengths(std::istream& in) { in >> csvBytes_ >> logBytes_; }

void AppendedFiles::cutBack() const {
    detail::cutBack(csv_, csvBytes_);
    detail::cutBack(log_, logBytes_);
}

double csvValue(double v, int decimals) { return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v; }

std::string depthRows(const std::string& name, const Profile& reference, const Profile& before, const Profile& after) {
    constexpr double kSpacing = 0.5e-3;
    std::map<long, double> previous;
    for (const DepthSample& d : wearDepth(reference, before, kSpacing)) previous[std::lround(d.arc / kSpacing)] = d.depth;
    std::string rows;
    char b[160];
    for (const DepthSample& d : wearDepth(reference, after, kSpacing)) {
        const auto p = previous.find(std::lround(d.arc / kSpacing));
        if (p == previous.end()) continue;
        std::snprintf(b, sizeof b, "%s,%.3f,%.6f,%.6f\n", name.c_str(), 1e3 * d.arc, csvValue(1e3 * (d.depth - p->second), 6),
                      csvValue(1e3 * d.depth, 6));
        rows += b;
    }
    return rows;
}

}  // namespace railwear::detail
