#pragma once
// Files of a results directory: those that grow by appending, and the rows of the wear-depth
// files (internal header).

#include <cstdint>
#include <filesystem>
#include <istream>
#include <ostream>
#include <string>

#include "railwear/contact/Profile.h"

namespace railwear::detail {

/// Appends `text` and flushes. @throws Error naming the file
void append(const std::filesystem::path& path, const std::string& text);

/// Cuts the file back to `size` bytes (to a saved step, on --continue). @throws Error naming the
/// file if it is shorter
void cutBack(const std::filesystem::path& path, std::uintmax_t size);

/// The two files of a results directory that grow by appending — the control parameters' CSV
/// and run.log — with the lengths a state file records, so that --continue can cut them back.
class AppendedFiles {
public:
    AppendedFiles(const std::filesystem::path& dir, const std::string& csvName);
    /// A fresh run: the CSV with its header, an empty log.
    void start(const std::string& header);
    void appendCsv(const std::string& rows);
    /// Appends and empties `log`.
    void appendLog(std::string& log);
    /// " csvBytes logBytes" for a state file, and read back from one.
    void writeLengths(std::ostream& out) const;
    void readLengths(std::istream& in);
    /// Back to the lengths read (a continued run drops what an interrupted append left).
    void cutBack() const;

private:
    std::filesystem::path csv_, log_;
    std::uintmax_t csvBytes_ = 0, logBytes_ = 0;
};

/// v as a CSV shows it with `decimals` decimals, but 0 where that would read "-0.000…": a profile
/// update's sub-resolution noise is no wear, not negative wear.
double csvValue(double v, int decimals);
/// A length in metres as the control-parameter CSVs print it: millimetres to four decimals.
inline double csvMillimetres(double metres) { return csvValue(1e3 * metres, 4); }

/// CSV rows "name,arc_mm,step_depth_mm,total_depth_mm" every 0.5 mm of the new profile's arc: the
/// depth of `after` below `reference` along its normal (WearDepth.h), and that less the depth of
/// `before` (the profile of the previous saved step). Arcs where either depth is not defined are
/// left out.
std::string depthRows(const std::string& name, const Profile& reference, const Profile& before, const Profile& after);

}  // namespace railwear::detail
