#pragma once
// A line plot as an SVG element: axes with round-numbered ticks, a grid, labelled axes, one
// polyline per series and a legend (internal header of the reports).

#include <optional>
#include <string>
#include <vector>

namespace railwear::detail {

struct PlotSeries {
    std::string name;
    std::vector<double> x, y;
    bool dashed = false;
};

class SvgPlot {
public:
    SvgPlot(std::string title, std::string xLabel, std::string yLabel);

    void add(PlotSeries series) { series_.push_back(std::move(series)); }
    void setTitle(std::string title) { title_ = std::move(title); }
    /// Fixed ranges instead of the data's.
    void setXRange(double lo, double hi) { x_ = {lo, hi}; }
    void setYRange(double lo, double hi) { y_ = {lo, hi}; }
    /// One millimetre is as long along x as along y (profile drawings).
    void setEqualAspect() { equalAspect_ = true; }

    /// The <svg> element, width × height pixels; `id` must be unique in the page.
    std::string render(const std::string& id, int width = 640, int height = 400) const;

private:
    struct Range {
        double lo, hi;
    };
    Range dataRange(bool alongX) const;

    std::string title_, xLabel_, yLabel_;
    std::vector<PlotSeries> series_;
    std::optional<Range> x_, y_;
    bool equalAspect_ = false;
};

}  // namespace railwear::detail
