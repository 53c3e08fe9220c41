#include "SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace railwear::detail {
namespace {

constexpr int kLeft = 70, kRight = 20, kTop = 30, kBottom = 45;  // margins [px]
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                    "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else out += c;
    }
    return out;
}

// A tick spacing of 1, 2 or 5 × 10^k giving about five ticks over the span.
double tickStep(double span) {
    const double raw = span / 5.0, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * magnitude) return m * magnitude;
    return 10.0 * magnitude;
}

std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    return b;
}

}  // namespace

SvgPlot::SvgPlot(std::string title, std::string xLabel, std::string yLabel)
    : title_(std::move(title)), xLabel_(std::move(xLabel)), yLabel_(std::move(yLabel)) {}

SvgPlot::Range SvgPlot::dataRange(bool alongX) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const PlotSeries& s : series_)
        for (double v : alongX ? s.x : s.y)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(lo <= hi)) return {0.0, 1.0};
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {  // a flat line: give it room
        const double pad = std::max(std::abs(hi) * 0.01, 1e-3);
        return {lo - pad, hi + pad};
    }
    const double pad = 0.03 * (hi - lo);
    return {lo - pad, hi + pad};
}

std::string SvgPlot::render(const std::string& id, int width, int height) const {
    Range x = x_.value_or(dataRange(true)), y = y_.value_or(dataRange(false));
    const double w = width - kLeft - kRight, h = height - kTop - kBottom;
    if (equalAspect_) {  // widen the range that is too short for the box
        const double scale = std::max((x.hi - x.lo) / w, (y.hi - y.lo) / h);
        const double cx = 0.5 * (x.lo + x.hi), cy = 0.5 * (y.lo + y.hi);
        x = {cx - 0.5 * scale * w, cx + 0.5 * scale * w};
        y = {cy - 0.5 * scale * h, cy + 0.5 * scale * h};
    }
    auto px = [&](double v) { return kLeft + (v - x.lo) / (x.hi - x.lo) * w; };
    auto py = [&](double v) { return kTop + (y.hi - v) / (y.hi - y.lo) * h; };
    char b[256];
    std::string svg;
    std::snprintf(b, sizeof b,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
                  "font-family=\"sans-serif\" font-size=\"12\">\n",
                  width, height, width, height);
    svg += b;
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    std::snprintf(b, sizeof b, "<text x=\"%d\" y=\"18\" font-size=\"14\" font-weight=\"bold\">", kLeft);
    svg += b + escape(title_) + "</text>\n";
    // Grid and ticks.
    for (int axis = 0; axis < 2; ++axis) {
        const Range r = axis == 0 ? x : y;
        const double step = tickStep(r.hi - r.lo);
        for (double t = std::ceil(r.lo / step) * step; t <= r.hi + 1e-9 * step; t += step) {
            if (axis == 0)
                std::snprintf(b, sizeof b,
                              "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                              "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
                              px(t), kTop, px(t), kTop + h, px(t), kTop + h + 16, number(t).c_str());
            else
                std::snprintf(b, sizeof b,
                              "<line x1=\"%d\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                              "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n",
                              kLeft, py(t), kLeft + w, py(t), kLeft - 6, py(t) + 4, number(t).c_str());
            svg += b;
        }
    }
    std::snprintf(b, sizeof b, "<rect x=\"%d\" y=\"%d\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"black\"/>\n",
                  kLeft, kTop, w, h);
    svg += b;
    std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">", kLeft + 0.5 * w, height - 8);
    svg += b + escape(xLabel_) + "</text>\n";
    std::snprintf(b, sizeof b, "<text transform=\"translate(16 %.1f) rotate(-90)\" text-anchor=\"middle\">",
                  kTop + 0.5 * h);
    svg += b + escape(yLabel_) + "</text>\n";
    // Series, clipped to the axes box.
    std::snprintf(b, sizeof b, "<clipPath id=\"%s\"><rect x=\"%d\" y=\"%d\" width=\"%.1f\" height=\"%.1f\"/></clipPath>\n",
                  id.c_str(), kLeft, kTop, w, h);
    svg += b;
    for (std::size_t k = 0; k < series_.size(); ++k) {
        const PlotSeries& s = series_[k];
        const char* colour = kColours[k % std::size(kColours)];
        svg += "<polyline clip-path=\"url(#" + id + ")\" fill=\"none\" stroke-width=\"1.5\" stroke=\"" + colour +
               "\"" + (s.dashed ? " stroke-dasharray=\"6 3\"" : "") + " points=\"";
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            std::snprintf(b, sizeof b, "%.2f,%.2f ", px(s.x[i]), py(s.y[i]));
            svg += b;
        }
        svg += "\"/>\n";
        const double ly = kTop + 14 + 16.0 * k;
        std::snprintf(b, sizeof b,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s/>"
                      "<text x=\"%.1f\" y=\"%.1f\">",
                      kLeft + w - 150, ly - 4, kLeft + w - 125, ly - 4, colour, s.dashed ? " stroke-dasharray=\"6 3\"" : "",
                      kLeft + w - 120, ly);
        svg += b + escape(s.name) + "</text>\n";
    }
    svg += "</svg>\n";
    return svg;
}

}  // namespace railwear::detail
