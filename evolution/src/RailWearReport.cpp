#include "railwear/evolution/RailWearReport.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "ReportPage.h"
#include "ResultsLayout.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"

namespace railwear {
namespace {

namespace fs = std::filesystem;
using detail::numberAt;
using detail::PlotSeries;
using detail::SvgPlot;

constexpr const char* kNames[] = {"W1", "W2", "W3", "W4"};

// One row of rail-control-parameters.csv.
struct RailRow {
    int iteration = 0;
    double tonnage = 0.0;        // [Mt]
    std::array<double, 4> w{};   // W1 … W4 [mm]
};

// Rows per rail (0 left, 1 right), in the file's order.
std::array<std::vector<RailRow>, 2> readParameters(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw Error("no rail control parameters here (not a rail-wear results directory?)", path.string());
    std::string line;
    std::getline(in, line);
    std::array<std::vector<RailRow>, 2> rows;
    for (int number = 2; std::getline(in, line); ++number) {
        const auto f = detail::csvFields(line);
        if (f.size() != 7) throw Error("expected 7 comma-separated fields", path.string(), number);
        if (f[2] != "left" && f[2] != "right") throw Error("expected the rail left or right", path.string(), number);
        RailRow r{static_cast<int>(numberAt(f[0], path, number)), numberAt(f[1], path, number), {}};
        for (int k = 0; k < 4; ++k) r.w[k] = numberAt(f[3 + k], path, number);
        rows[f[2] == "left" ? 0 : 1].push_back(r);
    }
    if (rows[0].empty() || rows[1].empty()) throw Error("expected rows of both rails", path.string());
    return rows;
}

// The saved rows to draw: the nearest to each asked tonnage, or four evenly spaced; always the
// new profile and the last.
std::vector<RailRow> chosen(const std::vector<RailRow>& rows, const std::vector<double>& tonnages) {
    std::set<std::size_t> picked{0, rows.size() - 1};
    auto nearest = [&](double t) {
        std::size_t best = 0;
        for (std::size_t i = 0; i < rows.size(); ++i)
            if (std::abs(rows[i].tonnage - t) < std::abs(rows[best].tonnage - t)) best = i;
        return best;
    };
    if (tonnages.empty())
        for (int k = 1; k <= 4; ++k) picked.insert(nearest(rows.back().tonnage * k / 4.0));
    for (double t : tonnages) picked.insert(nearest(t));
    std::vector<RailRow> out;
    for (std::size_t i : picked) out.push_back(rows[i]);
    return out;
}

// Accumulated depth [mm] against the arc of the new profile [mm], per rail: along the arc the
// gauge face, nearly vertical, is as wide as its wear needs.
std::array<PlotSeries, 2> readDepth(const fs::path& path) {
    std::array<PlotSeries, 2> out{PlotSeries{"left", {}, {}, false}, PlotSeries{"right", {}, {}, true}};
    std::ifstream in(path);
    if (!in) return out;
    std::string line;
    std::getline(in, line);
    for (int number = 2; std::getline(in, line); ++number) {
        const auto f = detail::csvFields(line);
        if (f.size() != 4 || (f[0] != "left" && f[0] != "right"))
            throw Error("expected rail,arc_mm,iteration_depth_mm,total_depth_mm", path.string(), number);
        const int m = f[0] == "left" ? 0 : 1;
        out[m].x.push_back(numberAt(f[1], path, number));
        out[m].y.push_back(numberAt(f[3], path, number));
    }
    return out;
}

std::string table(const std::array<std::vector<RailRow>, 2>& rows) {
    std::string html = "<table><tr><th>rail</th>";
    for (const char* n : kNames) html += std::string("<th>") + n + " new</th><th>" + n + " worn</th>";
    html += "</tr>\n";
    char b[64];
    for (int m = 0; m < 2; ++m) {
        html += std::string("<tr><td>") + detail::sideName(m) + "</td>";
        for (int k = 0; k < 4; ++k) {
            std::snprintf(b, sizeof b, "<td>%.3f</td><td>%.3f</td>", rows[m].front().w[k], rows[m].back().w[k]);
            html += b;
        }
        html += "</tr>\n";
    }
    return html + "</table>\n";
}

// The profiles of one rail at the chosen iterations, whole and the gauge corner close up.
std::string profilePlots(const fs::path& dir, int side, const std::vector<RailRow>& picked) {
    const std::string rail = detail::sideName(side);
    SvgPlot whole(rail + " rail", "y [mm]", "z [mm]");
    for (std::size_t i = 0; i < picked.size(); ++i) {
        const Profile p = loadProfile(detail::railProfileFile(dir, picked[i].iteration, side).string(), ProfileKind::Rail);
        char name[64];
        std::snprintf(name, sizeof name, "%.3g Mt", picked[i].tonnage);
        whole.add(detail::outline(p, i == 0 ? "new" : name, i > 0));
    }
    whole.setEqualAspect();
    SvgPlot corner = whole;
    corner.setTitle(rail + " rail: gauge corner");
    corner.setXRange(-40.0, -10.0);  // the gauge side of the head (profile coordinates)
    corner.setYRange(-22.0, 2.0);
    return whole.render("profile-" + rail, 640, 300) + corner.render("corner-" + rail, 440, 360);
}

}  // namespace

std::string writeRailWearReport(const std::string& resultsDir, const std::vector<double>& tonnages) {
    const fs::path dir(resultsDir);
    const auto rows = readParameters(dir / detail::kRailParametersFile);
    const RailRow& last = rows[0].back();
    char title[128];
    std::snprintf(title, sizeof title, "Rail wear after %.4g Mt (%d iterations)", last.tonnage, last.iteration);
    std::string html = detail::pageStart(title, "<p>Results in <code>" + dir.string() + "</code>. Profiles in the rail's own "
                                                "coordinates (y towards the field side, z up, mm; the rail's inclination "
                                                "not drawn); dashed: worn.</p>\n");
    html += "<h2>Control parameters [mm]</h2>\n" + table(rows);
    html += "<h2>Profiles: new and worn</h2>\n";
    for (int m = 0; m < 2; ++m) html += profilePlots(dir, m, chosen(rows[m], tonnages)) + "<br>\n";

    auto depth = readDepth(detail::railDepthFile(dir, last.iteration));
    if (!depth[0].x.empty() || !depth[1].x.empty()) {
        SvgPlot plot("Accumulated wear depth", "arc of the new profile from its gauge-side end [mm]", "depth [mm]");
        for (PlotSeries& s : depth) plot.add(std::move(s));
        html += "<h2>Wear depth along the profile</h2>\n" + plot.render("depth", 640, 300);
    }

    html += "<h2>Control parameters against tonnage</h2>\n";
    for (int k = 0; k < 4; ++k) {
        SvgPlot plot(std::string(kNames[k]) + " [mm]", "tonnage [Mt]", kNames[k]);
        for (int m = 0; m < 2; ++m) {
            PlotSeries s{detail::sideName(m), {}, {}, m == 1};
            for (const RailRow& r : rows[m]) s.x.push_back(r.tonnage), s.y.push_back(r.w[k]);
            plot.add(std::move(s));
        }
        html += plot.render(std::string("parameter-") + kNames[k], 640, 320);
    }
    return detail::writePage(dir, std::move(html));
}

}  // namespace railwear
