#include "railwear/track/TrackLayout.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "railwear/contact/Error.h"

namespace railwear {
namespace {

constexpr double kStep = 0.05;  // sampling of the centre line [m]

// Trapezoid ramp of one curve starting at `start`: 0 → value over the entry transition, value
// over the arc, value → 0 over the exit transition.
double ramp(const CurveParameters& c, double start, double value, double s) {
    const double s0 = start + c.leadTangent, s1 = s0 + c.entryTransition, s2 = s1 + c.arc,
                 s3 = s2 + c.exitTransition;
    if (s <= s0 || s >= s3) return 0.0;
    if (s < s1) return value * (s - s0) / c.entryTransition;
    if (s <= s2) return value;
    return value * (s3 - s) / c.exitTransition;
}

// Centred moving average over `window` metres of the samples in [first, last).
void smooth(std::vector<double>& v, std::size_t first, std::size_t last, double window) {
    const long half = std::lround(0.5 * window / kStep);
    if (half <= 0) return;
    const long n = static_cast<long>(v.size());
    std::vector<double> prefix(v.size() + 1, 0.0);
    for (long i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + v[i];
    for (long i = static_cast<long>(first); i < static_cast<long>(last) && i < n; ++i) {
        const long a = std::max(0L, i - half), b = std::min(n - 1, i + half);
        v[i] = (prefix[b + 1] - prefix[a]) / static_cast<double>(b - a + 1);
    }
}

void check(const CurveParameters& c, std::size_t index) {
    const std::string where = "curve " + std::to_string(index + 1);
    auto fail = [&](const char* field, const char* what) { throw Error(what, where, 0, field); };
    if (c.radius == 0.0) fail("R1", "radius must not be zero (sign gives the direction)");
    if (std::abs(c.radius) < 50.0) fail("R1", "radius below 50 m is outside railway practice");
    if (c.leadTangent < 0.0) fail("L1", "length must not be negative");
    if (c.entryTransition < 0.0) fail("P11", "length must not be negative");
    if (c.arc < 0.0) fail("S1", "length must not be negative");
    if (c.exitTransition < 0.0) fail("R12", "length must not be negative");
    if (c.smoothing < 0.0) fail("smoothing", "length must not be negative");
    if (c.cant < 0.0 || c.cant > 0.25)
        fail("H1", "cant must lie between 0 and 250 mm");
    if (c.gaugeWidening < 0.0 || c.gaugeWidening > 0.035)
        fail("dY1", "gauge widening must lie between 0 and 35 mm");
    if ((c.entryTransition == 0.0 || c.exitTransition == 0.0) && c.smoothing == 0.0)
        fail("smoothing", "a curve without transitions needs smoothing of its joints");
}

}  // namespace

Eigen::Matrix3d TrackPoint::rotation() const {
    return (Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(cant, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

TrackLayout::TrackLayout(double length, std::vector<double> curvature, std::vector<double> cant,
                         std::vector<double> widening)
    : length_(length),
      curvature_(std::move(curvature)),
      cant_(std::move(cant)),
      widening_(std::move(widening)) {
    const std::size_t n = curvature_.size();
    // Cant slopes at the samples (central differences) for C¹ Hermite interpolation: the cant
    // rate prescribes the roll rate of frames that follow the track, which must not jump.
    cantSlope_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = i > 0 ? i - 1 : i, b = std::min(i + 1, n - 1);
        cantSlope_[i] = (cant_[b] - cant_[a]) / (static_cast<double>(b - a) * kStep);
    }
    heading_.assign(n, 0.0);
    x_.assign(n, 0.0);
    y_.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
        // Heading: exact for curvature linear between samples; position by the heading at the
        // middle of the step (error of order (κ·step)² per step).
        heading_[i] = heading_[i - 1] + 0.5 * (curvature_[i - 1] + curvature_[i]) * kStep;
        const double mid = heading_[i - 1] + (0.375 * curvature_[i - 1] + 0.125 * curvature_[i]) * kStep;
        x_[i] = x_[i - 1] + std::cos(mid) * kStep;
        y_[i] = y_[i - 1] + std::sin(mid) * kStep;
    }
}

TrackLayout TrackLayout::tangent(double length) { return curves({}, length); }

TrackLayout TrackLayout::curves(const std::vector<CurveParameters>& curves, double length,
                                double cantBase) {
    if (!(length > 0.0) || !std::isfinite(length))
        throw Error("track length must be positive", "", 0, "length");
    if (!(cantBase > 0.0)) throw Error("cant base must be positive", "", 0, "cant base");
    const std::size_t n = static_cast<std::size_t>(std::ceil(length / kStep)) + 1;
    std::vector<double> kappa(n, 0.0), cant(n, 0.0), widening(n, 0.0);
    double start = 0.0;
    for (std::size_t c = 0; c < curves.size(); ++c) {
        const CurveParameters& curve = curves[c];
        check(curve, c);
        if (start + curve.length() > length + 1e-9)
            throw Error("the curves are longer than the track", "curve " + std::to_string(c + 1),
                        0, "length");
        // The outer rail is raised: for a curve to the left that is the right rail.
        const double angle = (curve.radius > 0.0 ? -1.0 : 1.0) * std::asin(curve.cant / cantBase);
        const std::size_t first = static_cast<std::size_t>(start / kStep);
        const std::size_t last = std::min(n, static_cast<std::size_t>((start + curve.length()) / kStep) + 2);
        for (std::size_t i = first; i < last; ++i) {
            const double s = std::min(length, static_cast<double>(i) * kStep);
            kappa[i] += ramp(curve, start, 1.0 / curve.radius, s);
            cant[i] += ramp(curve, start, angle, s);
            widening[i] += ramp(curve, start, curve.gaugeWidening, s);
        }
        const long reach = std::lround(curve.smoothing / kStep) + 1;
        const std::size_t a = first > static_cast<std::size_t>(reach) ? first - reach : 0;
        const std::size_t b = std::min(n, last + static_cast<std::size_t>(reach));
        for (std::vector<double>* v : {&kappa, &cant, &widening}) smooth(*v, a, b, curve.smoothing);
        start += curve.length();
    }
    return TrackLayout(length, std::move(kappa), std::move(cant), std::move(widening));
}

TrackPoint TrackLayout::at(double s) const {
    const double u = std::clamp(s, 0.0, length_) / kStep;
    const std::size_t last = curvature_.size() - 2;
    const std::size_t i = std::min(static_cast<std::size_t>(u), last);
    const double f = u - static_cast<double>(i), ds = f * kStep;
    auto lerp = [&](const std::vector<double>& v) { return v[i] + f * (v[i + 1] - v[i]); };
    TrackPoint p;
    p.curvature = lerp(curvature_);
    p.curvatureRate = (curvature_[i + 1] - curvature_[i]) / kStep;
    // Exact integrals of the linearly interpolated curvature, as the samples were built.
    p.heading = heading_[i] + curvature_[i] * ds + 0.5 * p.curvatureRate * ds * ds;
    const double mid = heading_[i] + 0.5 * ds * (curvature_[i] + 0.25 * p.curvatureRate * ds);
    p.position = {x_[i] + std::cos(mid) * ds, y_[i] + std::sin(mid) * ds};
    // Cubic Hermite between the samples: value, rate and acceleration.
    const double c0 = cant_[i], c1 = cant_[i + 1];
    const double m0 = cantSlope_[i] * kStep, m1 = cantSlope_[i + 1] * kStep;
    const double f2 = f * f, f3 = f2 * f;
    p.cant = (2 * f3 - 3 * f2 + 1) * c0 + (f3 - 2 * f2 + f) * m0 + (-2 * f3 + 3 * f2) * c1 + (f3 - f2) * m1;
    p.cantRate = ((6 * f2 - 6 * f) * c0 + (3 * f2 - 4 * f + 1) * m0 + (-6 * f2 + 6 * f) * c1 +
                  (3 * f2 - 2 * f) * m1) / kStep;
    p.cantAcceleration = ((12 * f - 6) * c0 + (6 * f - 4) * m0 + (6 - 12 * f) * c1 + (6 * f - 2) * m1) /
                         (kStep * kStep);
    p.gaugeWidening = lerp(widening_);
    return p;
}

TrackProjection TrackLayout::project(const Eigen::Vector2d& point, double guess) const {
    double s = std::clamp(guess, 0.0, length_);
    double lateral = 0.0;
    for (int it = 0; it < 30; ++it) {
        const TrackPoint p = at(s);
        const Eigen::Vector2d t(std::cos(p.heading), std::sin(p.heading));
        const Eigen::Vector2d d = point - p.position;
        const double along = d.dot(t);
        lateral = t.x() * d.y() - t.y() * d.x();
        // Newton on (point − r(s))·t(s) = 0, whose derivative is −(1 − κ·lateral).
        const double step = along / std::max(0.1, 1.0 - p.curvature * lateral);
        const double next = std::clamp(s + step, 0.0, length_);
        if (std::abs(next - s) < 1e-10) return {next, lateral};
        s = next;
    }
    return {s, lateral};
}

TrackProjection TrackLayout::project(const Eigen::Vector2d& point) const {
    // Nearest sample of a 1 m grid, then Newton.
    double best = 0.0, bestDistance = INFINITY;
    const std::size_t every = static_cast<std::size_t>(1.0 / kStep);
    for (std::size_t i = 0; i < x_.size(); i += every) {
        const double d = (Eigen::Vector2d(x_[i], y_[i]) - point).squaredNorm();
        if (d < bestDistance) bestDistance = d, best = static_cast<double>(i) * kStep;
    }
    return project(point, best);
}

}  // namespace railwear
