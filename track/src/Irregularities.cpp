#include "railwear/track/Irregularities.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>

#include "railwear/contact/AtomicFile.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/TextFile.h"

namespace railwear {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::array<IrregularityChannel, 4> kChannels{
    IrregularityChannel::Alignment, IrregularityChannel::Level, IrregularityChannel::CrossLevel,
    IrregularityChannel::Gauge};

std::size_t index(IrregularityChannel c) { return static_cast<std::size_t>(c); }

// Uniform phase in [0, 2π) from the top 53 bits, identical on every platform (the standard
// distributions are not).
double phase(std::mt19937_64& random) {
    return kTwoPi * static_cast<double>(random() >> 11) * 0x1.0p-53;
}

// Raised-cosine weight rising from 0 at `distance` = 0 to 1 at `distance` = fade.
double fadeWeight(double distance, double fade) {
    if (fade <= 0.0 || distance >= fade) return 1.0;
    if (distance <= 0.0) return 0.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * distance / fade));
}

std::vector<std::string> splitColumns(std::string_view line) {
    std::vector<std::string> out;
    std::size_t begin = 0;
    while (begin <= line.size()) {
        const std::size_t end = std::min(line.find(',', begin), line.size());
        out.emplace_back(io::lower(io::trim(line.substr(begin, end - begin))));
        begin = end + 1;
    }
    return out;
}

// The two accepted column sets, in file order.
const std::vector<std::string> kChannelHeader{"s_m", "alignment_mm", "level_mm", "crosslevel_mm",
                                              "gauge_mm"};
const std::vector<std::string> kRailHeader{"s_m", "left_lateral_mm", "left_vertical_mm",
                                           "right_lateral_mm", "right_vertical_mm"};

// Linear resampling of the channels over s to a uniform grid of the smallest step of s, which
// is returned.
double resampleUniformly(const std::vector<double>& s, std::array<std::vector<double>, 4>& channels) {
    double step = INFINITY, largest = 0.0;
    for (std::size_t i = 1; i < s.size(); ++i) {
        step = std::min(step, s[i] - s[i - 1]);
        largest = std::max(largest, s[i] - s[i - 1]);
    }
    if (largest - step <= 1e-6 * step) return (s.back() - s.front()) / static_cast<double>(s.size() - 1);
    const std::size_t n = static_cast<std::size_t>(std::floor((s.back() - s.front()) / step)) + 1;
    std::array<std::vector<double>, 4> out;
    for (auto& c : out) c.resize(n);
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double si = s.front() + static_cast<double>(i) * step;
        while (j + 2 < s.size() && s[j + 1] < si) ++j;
        const double f = std::clamp((si - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0);
        for (std::size_t c = 0; c < 4; ++c)
            out[c][i] = channels[c][j] + f * (channels[c][j + 1] - channels[c][j]);
    }
    channels = std::move(out);
    return step;
}

}  // namespace

Irregularities::Irregularities(double start, double step,
                               std::array<std::vector<double>, 4> channels, double fadeIn)
    : start_(start), step_(step), samples_(channels[0].size()), channels_(std::move(channels)) {
    const double length = end() - start_;
    for (std::size_t i = 0; i < samples_; ++i) {
        const double d = static_cast<double>(i) * step_;
        const double w = fadeWeight(d, fadeIn) * fadeWeight(length - d, fadeIn);
        for (auto& c : channels_) c[i] *= w;
    }
}

Irregularities Irregularities::named(const std::string& spectrum, double length, std::uint64_t seed) {
    if (spectrum == "none") return {};
    IrregularityGeneration g;
    g.length = length;
    g.seed = seed;
    return generate(IrregularitySpectrum::byName(spectrum), g);
}

Irregularities Irregularities::generate(const IrregularitySpectrum& spectrum,
                                        const IrregularityGeneration& o) {
    const double shortest = o.shortestWavelength > 0.0 ? o.shortestWavelength : spectrum.shortestWavelength();
    const double longest = o.longestWavelength > 0.0 ? o.longestWavelength : spectrum.longestWavelength();
    if (!(o.length > 0.0)) throw Error("irregularity length must be positive", "", 0, "length");
    if (!(longest > shortest && shortest > 0.0))
        throw Error("the wavelength band must have 0 < shortest < longest", "", 0, "wavelengths");
    if (!(o.step > 0.0) || o.step > 0.25 * shortest)
        throw Error("the sample step must be positive and at most a quarter of the shortest "
                    "wavelength (" + std::to_string(shortest) + " m)", "", 0, "step");
    std::size_t n = 1024;
    while (static_cast<double>(n) * o.step < o.length) n *= 2;
    const double period = static_cast<double>(n) * o.step, dOmega = kTwoPi / period;
    const std::size_t kLow = static_cast<std::size_t>(std::ceil(period / longest));
    const std::size_t kHigh = static_cast<std::size_t>(std::floor(period / shortest));
    const std::size_t samples = static_cast<std::size_t>(std::ceil(o.length / o.step)) + 1;

    std::mt19937_64 random(o.seed);
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::array<std::vector<double>, 4> channels;
    for (IrregularityChannel c : kChannels) {
        // x_m = (1/n) Σ X_k e^{2πikm/n}: a harmonic of amplitude a is X_k = (n/2)·a·e^{iφ}.
        std::vector<std::complex<double>> spectrumBins(n / 2 + 1, 0.0);
        for (std::size_t k = kLow; k <= kHigh && k < n / 2; ++k) {
            const double amplitude = std::sqrt(2.0 * spectrum.density(c, k * dOmega) * dOmega);
            spectrumBins[k] = std::polar(0.5 * static_cast<double>(n) * amplitude, phase(random));
        }
        std::vector<double> values;
        fft.inv(values, spectrumBins, static_cast<int>(n));
        values.resize(std::min(samples, n));
        channels[index(c)] = std::move(values);
    }
    return Irregularities(o.start, o.step, std::move(channels), o.fadeIn);
}

Irregularities Irregularities::read(const std::string& path, double fadeIn) {
    std::vector<double> s;
    std::array<std::vector<double>, 4> channels;
    bool perRail = false, haveHeader = false;
    std::vector<double> row;
    int lastLine = 0;
    for (const io::TextLine& line : io::readLines(path)) {
        const std::string_view text = io::trim(line.text);
        if (text.empty() || text.front() == '#') continue;
        lastLine = line.number;
        if (!haveHeader) {
            const std::vector<std::string> columns = splitColumns(text);
            perRail = columns == kRailHeader;
            if (!perRail && columns != kChannelHeader)
                throw Error("expected the header 's_m,alignment_mm,level_mm,crosslevel_mm,gauge_mm'"
                            " or 's_m,left_lateral_mm,left_vertical_mm,right_lateral_mm,"
                            "right_vertical_mm'", path, line.number);
            haveHeader = true;
            continue;
        }
        if (!io::parseNumbers(text, row) || row.size() != 5)
            throw Error("expected five numbers: s [m] and four channels [mm]", path, line.number);
        if (!s.empty() && !(row[0] > s.back()))
            throw Error("s must increase strictly (" + std::to_string(row[0]) + " m follows " +
                        std::to_string(s.back()) + " m)", path, line.number, "s_m");
        s.push_back(row[0]);
        const double a = 1e-3 * row[1], b = 1e-3 * row[2], c = 1e-3 * row[3], d = 1e-3 * row[4];
        // Per rail (left lateral a, left vertical b, right lateral c, right vertical d) becomes
        // alignment, level, cross-level and gauge.
        const std::array<double, 4> v = perRail
            ? std::array<double, 4>{0.5 * (a + c), 0.5 * (b + d), b - d, a - c}
            : std::array<double, 4>{a, b, c, d};
        for (std::size_t k = 0; k < 4; ++k) channels[k].push_back(v[k]);
    }
    if (s.size() < 4)
        throw Error("at least four samples are needed", path, lastLine);
    const double step = resampleUniformly(s, channels);
    return Irregularities(s.front(), step, std::move(channels), fadeIn);
}

void Irregularities::write(const std::string& path) const {
    std::string out = "# RailWear track irregularities (track frame: lateral + left, vertical + up)\n";
    out += "s_m,alignment_mm,level_mm,crosslevel_mm,gauge_mm\n";
    char line[160];
    for (std::size_t i = 0; i < samples_; ++i) {
        std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f,%.6f\n",
                      start_ + static_cast<double>(i) * step_, 1e3 * channels_[0][i],
                      1e3 * channels_[1][i], 1e3 * channels_[2][i], 1e3 * channels_[3][i]);
        out += line;
    }
    writeFileAtomically(path, out);
}

double Irregularities::at(IrregularityChannel channel, double s) const {
    if (samples_ < 2) return 0.0;
    const double u = (s - start_) / step_;
    if (!(u >= 0.0) || u > static_cast<double>(samples_ - 1)) return 0.0;
    const std::vector<double>& v = channels_[index(channel)];
    const std::size_t i = std::min(static_cast<std::size_t>(u), samples_ - 2);
    const double t = u - static_cast<double>(i);
    // Catmull-Rom: passes through the samples, continuous slope.
    const double p0 = v[i > 0 ? i - 1 : i], p1 = v[i], p2 = v[i + 1];
    const double p3 = v[std::min(i + 2, samples_ - 1)];
    return p1 + 0.5 * t * ((p2 - p0) + t * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) +
                                           t * (3.0 * (p1 - p2) + p3 - p0)));
}

RailDeviation Irregularities::rail(Side side, double s) const {
    if (empty()) return {};
    const double sign = side == Side::Left ? 0.5 : -0.5;
    return {at(IrregularityChannel::Alignment, s) + sign * at(IrregularityChannel::Gauge, s),
            at(IrregularityChannel::Level, s) + sign * at(IrregularityChannel::CrossLevel, s)};
}

void Irregularities::scale(double lateral, double vertical) {
    for (IrregularityChannel c : kChannels) {
        const bool isLateral = c == IrregularityChannel::Alignment || c == IrregularityChannel::Gauge;
        for (double& x : channels_[index(c)]) x *= isLateral ? lateral : vertical;
    }
}

}  // namespace railwear
