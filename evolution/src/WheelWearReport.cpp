#include "railwear/evolution/WheelWearReport.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "ReportPage.h"
#include "ResultsLayout.h"
#include "SvgPlot.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"

namespace railwear {
namespace {

namespace fs = std::filesystem;
using detail::numberAt;
using detail::outline;
using detail::PlotSeries;
using detail::SvgPlot;

// One row of control-parameters.csv: mileage [km] and Sd … dSt [mm].
struct ParameterRow {
    int step = 0;
    double mileage = 0.0;
    std::array<double, 7> values{};  // Sd, Sh, qR, Tw, St, dSd, dSt
};
constexpr const char* kParameterNames[] = {"Sd", "Sh", "qR", "Tw", "St", "dSd", "dSt"};

using Wheel = std::pair<int, std::string>;  // (wheelset, side)

std::string wheelName(const Wheel& w) { return detail::wheelName(w.first, w.second == "left" ? 0 : 1); }

std::map<Wheel, std::vector<ParameterRow>> readParameters(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw Error("no control parameters here (not a wheel-wear results directory?)", path.string());
    std::string line;
    std::getline(in, line);
    std::map<Wheel, std::vector<ParameterRow>> rows;
    for (int number = 2; std::getline(in, line); ++number) {
        const std::vector<std::string> f = detail::csvFields(line);
        if (f.size() != 11) throw Error("expected 11 comma-separated fields", path.string(), number);
        if (f[3] != "left" && f[3] != "right") throw Error("expected the side left or right", path.string(), number);
        ParameterRow r{static_cast<int>(numberAt(f[0], path, number)), numberAt(f[1], path, number), {}};
        for (int k = 0; k < 7; ++k) r.values[k] = numberAt(f[4 + k], path, number);
        rows[{static_cast<int>(numberAt(f[2], path, number)), f[3]}].push_back(r);
    }
    if (rows.empty()) throw Error("no rows", path.string());
    return rows;
}

// Accumulated depth [mm] against lateral position [mm] on the new profile, for every wheel.
std::map<std::string, PlotSeries> readDepth(const fs::path& path, const std::map<std::string, Profile>& fresh) {
    std::map<std::string, PlotSeries> out;
    std::ifstream in(path);
    if (!in) return out;
    std::string line;
    std::getline(in, line);
    for (int number = 2; std::getline(in, line); ++number) {
        const std::vector<std::string> f = detail::csvFields(line);
        const auto p = f.size() == 4 ? fresh.find(f[0]) : fresh.end();
        if (p == fresh.end()) throw Error("expected wheel,arc_mm,step_depth_mm,total_depth_mm of a known wheel", path.string(), number);
        PlotSeries& s = out[f[0]];
        s.name = f[0];
        s.x.push_back(1e3 * p->second.position(1e-3 * numberAt(f[1], path, number)).x());
        s.y.push_back(numberAt(f[3], path, number));
    }
    return out;
}

std::string table(const std::map<Wheel, std::vector<ParameterRow>>& rows) {
    std::string html = "<table><tr><th>wheel</th>";
    for (const char* n : kParameterNames) html += std::string("<th>") + n + " new</th><th>" + n + " worn</th>";
    html += "</tr>\n";
    char b[64];
    for (const auto& [wheel, r] : rows) {
        html += "<tr><td>" + wheelName(wheel) + "</td>";
        for (int k = 0; k < 7; ++k) {
            std::snprintf(b, sizeof b, "<td>%.3f</td><td>%.3f</td>", r.front().values[k], r.back().values[k]);
            html += b;
        }
        html += "</tr>\n";
    }
    return html + "</table>\n";
}

}  // namespace

std::string writeWheelWearReport(const std::string& resultsDir) {
    const fs::path dir(resultsDir);
    const auto rows = readParameters(dir / detail::kParametersFile);
    const int last = rows.begin()->second.back().step;
    const double mileage = rows.begin()->second.back().mileage;
    std::map<std::string, Profile> fresh, worn;
    for (const auto& [wheel, r] : rows) {
        const int side = wheel.second == "left" ? 0 : 1;
        fresh.emplace(wheelName(wheel), loadProfile(detail::profileFile(dir, 0, wheel.first, side).string(), ProfileKind::Wheel));
        worn.emplace(wheelName(wheel), loadProfile(detail::profileFile(dir, last, wheel.first, side).string(), ProfileKind::Wheel));
    }
    char b[256];
    std::snprintf(b, sizeof b, "Wheel wear after %.0f km (%d wear steps)", mileage, last);
    std::string html = detail::pageStart(b, "<p>Results in <code>" + dir.string() + "</code>. Profiles in the profile's own "
                                            "coordinates (y towards the field side, z up, mm); dashed: worn.</p>\n");
    html += "<h2>Control parameters [mm]</h2>\n" + table(rows);

    html += "<h2>Profiles: new and worn</h2>\n";
    const auto depth = readDepth(detail::depthFile(dir, last), fresh);
    std::map<int, std::vector<std::string>> wheelsets;
    for (const auto& [wheel, r] : rows) wheelsets[wheel.first].push_back(wheelName(wheel));
    for (const auto& [k, names] : wheelsets) {
        SvgPlot whole("Wheelset " + std::to_string(k), "y [mm]", "z [mm]");
        SvgPlot wear("Wheelset " + std::to_string(k) + ": accumulated wear depth", "y on the new profile [mm]", "depth [mm]");
        for (const std::string& n : names) {
            whole.add(outline(fresh.at(n), n + " new", false));
            whole.add(outline(worn.at(n), n + " worn", true));
            if (depth.count(n)) wear.add(depth.at(n));
        }
        whole.setEqualAspect();
        SvgPlot flange = whole;
        flange.setTitle("Wheelset " + std::to_string(k) + ": flange");
        const Profile& p = fresh.at(names.front());
        const double back = 1e3 * p.flangeBack().value_or(p.lateralMin());
        flange.setXRange(back - 2.0, back + 40.0);
        flange.setYRange(-32.0, 2.0);
        html += whole.render("profile" + std::to_string(k), 640, 300);
        html += flange.render("flange" + std::to_string(k), 440, 360);
        if (!depth.empty()) html += wear.render("depth" + std::to_string(k), 640, 300);
        html += "<br>\n";
    }

    html += "<h2>Control parameters against mileage</h2>\n";
    for (int k : {0, 1, 2, 3}) {
        SvgPlot plot(std::string(kParameterNames[k]) + " [mm]", "mileage [km]", kParameterNames[k]);
        for (const auto& [wheel, r] : rows) {
            PlotSeries s{wheelName(wheel), {}, {}, wheel.second == "right"};
            for (const ParameterRow& row : r) s.x.push_back(row.mileage), s.y.push_back(row.values[k]);
            plot.add(std::move(s));
        }
        html += plot.render(std::string("parameter-") + kParameterNames[k], 640, 320);
    }
    return detail::writePage(dir, std::move(html));
}

}  // namespace railwear
