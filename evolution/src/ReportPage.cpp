#include "ReportPage.h"

#include <sstream>

#include "railwear/contact/AtomicFile.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/TextFile.h"

namespace railwear::detail {

std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    return out;
}

double numberAt(const std::string& text, const std::filesystem::path& path, int number) {
    try {
        return io::parseNumber(text, "");
    } catch (const Error& e) {
        throw Error(e.message(), path.string(), number);
    }
}

PlotSeries outline(const Profile& p, const std::string& name, bool dashed) {
    PlotSeries s{name, {}, {}, dashed};
    for (const Eigen::Vector2d& q : p.points()) s.x.push_back(1e3 * q.x()), s.y.push_back(1e3 * q.y());
    return s;
}

std::string pageStart(const std::string& title, const std::string& intro) {
    return "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + title +
           "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1400px}"
           "svg{margin:4px;border:1px solid #eee;vertical-align:top}table{border-collapse:collapse;font-size:12px}"
           "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}</style></head><body>\n<h1>" +
           title + "</h1>\n" + intro;
}

std::string writePage(const std::filesystem::path& dir, std::string html) {
    html += "</body></html>\n";
    const std::string out = (dir / "report.html").string();
    writeFileAtomically(out, html);
    return out;
}

}  // namespace railwear::detail
