#include "railwear/contact/WheelsetGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "railwear/contact/Error.h"

namespace railwear {

Eigen::Vector2d RailMounting::rotate(const Eigen::Vector2d& v) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

RailMounting mountRail(const Profile& rail, const TrackGauge& gauge) {
    if (gauge.gauge <= 0.0 || gauge.measuringDepth < 0.0)
        throw Error("gauge must be positive and its measuring depth not negative", rail.name());
    RailMounting m;
    // Inclined towards the track centre: the crown normal turns towards -y (the gauge side).
    m.angle = std::atan(gauge.inclination);
    const int n = static_cast<int>(std::ceil(rail.length() / 0.01e-3)) + 1;
    std::vector<Eigen::Vector2d> q(n);
    double top = -std::numeric_limits<double>::max();
    for (int i = 0; i < n; ++i) {
        q[i] = m.rotate(rail.position(rail.length() * i / (n - 1)));
        top = std::max(top, q[i].y());
    }
    // Gauge point: innermost point no deeper than the measuring depth (EN 13848-1).
    const double level = top - gauge.measuringDepth;
    double inner = std::numeric_limits<double>::max();
    for (int i = 0; i < n; ++i) {
        if (q[i].y() >= level) inner = std::min(inner, q[i].x());
        if (i > 0 && (q[i - 1].y() - level) * (q[i].y() - level) < 0.0) {
            const double f = (level - q[i - 1].y()) / (q[i].y() - q[i - 1].y());
            inner = std::min(inner, q[i - 1].x() + f * (q[i].x() - q[i - 1].x()));
        }
    }
    m.offset = {0.5 * gauge.gauge - inner, -top};
    return m;
}

WheelMounting mountWheel(const Profile& wheel, const WheelsetDimensions& d) {
    if (!wheel.flangeBack())
        throw Error("the wheel profile does not give its flange back position", wheel.name());
    const double datum = *wheel.flangeBack() + d.datumDistance;
    const auto zDatum = wheel.heightAt(datum);
    if (!zDatum)
        throw Error("the tread datum (" + std::to_string(d.datumDistance * 1e3) +
                        " mm from the flange back) lies outside the profile",
                    wheel.name());
    return {0.5 * d.backToBack - *wheel.flangeBack(), d.nominalRadius + *zDatum};
}

double SeparationView::lower() const {
    double lo = -std::numeric_limits<double>::max();
    for (int i = 0; i < count_; ++i) lo = std::max(lo, sources_[i].origin - sources_[i].shift);
    return lo;
}

double SeparationView::upper() const {
    double hi = std::numeric_limits<double>::max();
    for (int i = 0; i < count_; ++i) {
        const auto& s = sources_[i];
        hi = std::min(hi, s.origin + (s.count - 1) * step_ - s.shift);
    }
    return hi;
}

namespace {

// Where η falls in source s: the node k below it and the fraction f to node k + 1 (clamped to
// the source's range).
struct Interval {
    int k;
    double f;
};
[[gnu::always_inline]] inline Interval interval(const SeparationView::Source& s, double inverseStep, double eta) {
    const double u = std::clamp((eta + s.shift - s.origin) * inverseStep, 0.0, s.count - 1.0);
    const int k = std::min(static_cast<int>(u), s.count - 2);
    return {k, u - k};
}

// Adds source s's weighted, linearly interpolated sample at η to out.
[[gnu::always_inline]] inline void addSample(const SeparationView::Source& s, double inverseStep, double eta, SeparationNode& out) {
    const auto [k, f] = interval(s, inverseStep, eta);
    const SeparationNode &a = s.nodes[k], &b = s.nodes[k + 1];
    out.h += s.weight * (a.h + f * (b.h - a.h));
    out.radius += s.weight * (a.radius + f * (b.radius - a.radius));
    out.wheelArc += s.weight * (a.wheelArc + f * (b.wheelArc - a.wheelArc));
    out.railArc += s.weight * (a.railArc + f * (b.railArc - a.railArc));
}

// The worn surface lies the depth further from the rail and nearer the axle.
void addWear(const UntabledWear& wear, SeparationNode& node) {
    const auto [depth, radial] = wear.at(node.wheelArc);
    node.h += depth;
    node.radius -= radial;
}

}  // namespace

SeparationNode SeparationView::at(double eta) const {
    SeparationNode out{0.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < count_; ++i) addSample(sources_[i], inverseStep_, eta, out);
    if (wear_) addWear(*wear_, out);
    return out;
}

void SeparationView::sampleCentres(double first, double spacing, int n, SeparationNode* out) const {
    for (int j = 0; j < n; ++j) out[j] = {0.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < count_; ++i)
        for (int j = 0; j < n; ++j) addSample(sources_[i], inverseStep_, first + (j + 0.5) * spacing, out[j]);
    if (wear_)
        for (int j = 0; j < n; ++j) addWear(*wear_, out[j]);
}

double SeparationView::separation(double eta) const {
    if (wear_) return at(eta).h;  // the wear is read at the blended wheel arc
    double h = 0.0;
    for (int i = 0; i < count_; ++i) {
        const Source& s = sources_[i];
        const auto [k, f] = interval(s, inverseStep_, eta);
        h += s.weight * (s.nodes[k].h + f * (s.nodes[k + 1].h - s.nodes[k].h));
    }
    return h;
}

int SideContact::closest() const {
    int best = -1;
    for (int i = 0; i < count; ++i)
        if (best < 0 || points[i].geometry.gap < points[best].geometry.gap) best = i;
    return best;
}

}  // namespace railwear
