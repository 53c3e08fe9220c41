#include "railwear/wear/ProfileWear.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "railwear/contact/Error.h"
#include "railwear/wear/WearHistogram.h"

namespace railwear {
namespace {

// Length per unit area of worn surface over which the volume is spread at arc s: 2πR(s) for a
// wheel, L for a rail.
using Spread = std::function<double(const Eigen::Vector2d& point)>;

struct Sampled {
    std::vector<double> arc, depth, spread;
};

// The profile's own points, with points added where they are further apart than `spacing`:
// without wear the profile stays exactly what it was.
Sampled sample(const Profile& p, const WearDistribution& wear, const Spread& spread, double spacing) {
    Sampled out;
    auto add = [&](double s) {
        const double length = spread(p.position(s));
        out.arc.push_back(s);
        out.spread.push_back(length);
        out.depth.push_back(wear.density(s) / length);  // eq. 16.8 / 16.9
    };
    add(0.0);
    for (std::size_t i = 1; i < p.size(); ++i) {
        const double a = p.arcOfPoint(i - 1), b = p.arcOfPoint(i);
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / spacing)));
        for (int k = 1; k <= pieces; ++k) add(a + (b - a) * k / pieces);
    }
    return out;
}

// Trapezoid volume of a depth field: Σ δ·spread·ds.
double volume(const Sampled& x, const std::vector<double>& depth) {
    double v = 0.0;
    for (std::size_t i = 1; i < x.arc.size(); ++i)
        v += 0.5 * (depth[i - 1] * x.spread[i - 1] + depth[i] * x.spread[i]) * (x.arc[i] - x.arc[i - 1]);
    return v;
}

Profile moved(const Profile& p, const Sampled& x, const std::vector<double>& depth) {
    std::vector<Eigen::Vector2d> points;
    points.reserve(x.arc.size());
    for (std::size_t i = 0; i < x.arc.size(); ++i)
        points.push_back(p.position(x.arc[i]) - depth[i] * p.normal(x.arc[i]));  // eq. 16.10
    Profile out(p.kind(), std::move(points), p.name());
    out.setFlangeBack(p.flangeBack());
    return out;
}

std::string describe(const std::vector<ProfileIssue>& issues) {
    std::string s;
    for (const ProfileIssue& i : issues)
        s += (s.empty() ? "" : "; ") + i.message + " (arc " + std::to_string(1e3 * i.arcBegin) + "–" +
             std::to_string(1e3 * i.arcEnd) + " mm)";
    return s;
}

// The old profile's arc at a new profile's arc: point i of the new profile is the image of the
// old profile at arc x.arc[i], and wear changes arc lengths, so arcs map through the points.
double oldArc(const Profile& after, const Sampled& x, double arc) {
    std::size_t i = 0;
    while (i + 1 < after.size() && after.arcOfPoint(i + 1) <= arc) ++i;
    if (i + 1 >= after.size()) return x.arc.back();
    const double f = (arc - after.arcOfPoint(i)) / (after.arcOfPoint(i + 1) - after.arcOfPoint(i));
    return x.arc[i] + f * (x.arc[i + 1] - x.arc[i]);
}

// Whether one of `sections` holds the issue (same type, within 1 mm of arc).
bool covered(const ProfileIssue& issue, const std::vector<ProfileIssue>& sections) {
    constexpr double tolerance = 1e-3;  // [m] of arc
    return std::any_of(sections.begin(), sections.end(), [&](const ProfileIssue& b) {
        return b.type == issue.type && issue.arcBegin >= b.arcBegin - tolerance && issue.arcEnd <= b.arcEnd + tolerance;
    });
}

// The new profile's issues, in old arcs, that the old one did not have: a rail's head
// underside, for one, is multi-valued by nature.
std::vector<ProfileIssue> degenerations(const Profile& after, const Sampled& x, const std::vector<ProfileIssue>& before) {
    std::vector<ProfileIssue> out;
    for (ProfileIssue issue : after.diagnose()) {
        issue.arcBegin = oldArc(after, x, issue.arcBegin);
        issue.arcEnd = oldArc(after, x, issue.arcEnd);
        if (!covered(issue, before)) out.push_back(issue);
    }
    return out;
}

WornProfile wear(const Profile& p, const WearDistribution& w, const Spread& spread,
                 const ProfileWearOptions& o) {
    // A distribution booked on another profile would put the wear at the wrong arcs.
    if (std::abs(w.arcLength() - p.length()) > 1e-6 * p.length())
        throw Error("the wear distribution covers " + std::to_string(1e3 * w.arcLength()) + " mm of arc, the profile '" +
                    p.name() + "' " + std::to_string(1e3 * p.length()) + " mm: it was booked on another profile");
    const Sampled x = sample(p, w, spread, o.spacing);
    const std::vector<ProfileIssue> natural = p.diagnose();
    std::vector<double> depth = x.depth;
    WornProfile out{moved(p, x, depth), volume(x, depth), 0.0, 0.0, {}};
    for (int attempt = 0; attempt < 8; ++attempt) {
        const std::vector<ProfileIssue> issues = degenerations(out.profile, x, natural);
        if (issues.empty()) break;
        if (o.degeneration == DegenerationPolicy::Stop)
            throw Error("the wear step makes the " + std::string(toString(p.kind())) + " profile '" + p.name() +
                        "' degenerate: " + describe(issues) + "; reduce the wear per step or let it roll back");
        if (attempt == 7) throw Error("rolling back did not repair the profile '" + p.name() + "': " + describe(issues));
        // Take the wear back over every section found so far and fade it in again over a margin
        // that widens with every attempt (a hard cut would leave a step that overhangs in its
        // turn); each attempt starts from the step's own wear.
        for (const ProfileIssue& issue : issues)
            if (!covered(issue, out.rolledBack)) out.rolledBack.push_back(issue);
        const double margin = o.rollBackMargin * (1 << attempt);
        for (std::size_t i = 0; i < x.arc.size(); ++i) {
            double keep = 1.0;
            for (const ProfileIssue& section : out.rolledBack) {
                const double d = std::max(section.arcBegin - x.arc[i], x.arc[i] - section.arcEnd);
                if (d < margin) keep = std::min(keep, d <= 0.0 ? 0.0 : 0.5 * (1.0 - std::cos(M_PI * d / margin)));
            }
            depth[i] = keep * x.depth[i];
        }
        out.profile = moved(p, x, depth);
        out.appliedVolume = volume(x, depth);
    }
    out.rolledBackVolume = volume(x, x.depth) - out.appliedVolume;
    out.maxDepth = *std::max_element(depth.begin(), depth.end());
    return out;
}

}  // namespace

WornProfile wearWheelProfile(const Profile& wheel, const WearDistribution& w, double radiusAtZero,
                             const ProfileWearOptions& o) {
    const Spread circumference = [radiusAtZero](const Eigen::Vector2d& q) {
        return 2.0 * std::numbers::pi * (radiusAtZero - q.y());
    };
    return wear(wheel, w, circumference, o);
}

WornProfile wearRailProfile(const Profile& rail, const WearDistribution& w, double sectionLength,
                            const ProfileWearOptions& o) {
    if (!(sectionLength > 0.0)) throw Error("the wear section length must be positive", "", 0, "L");
    return wear(rail, w, [sectionLength](const Eigen::Vector2d&) { return sectionLength; }, o);
}

WornProfile wearRailByGaussians(const Profile& rail, const std::vector<GaussianWear>& bumps, double binWidth,
                                const ProfileWearOptions& options) {
    WearHistogram h(rail.length(), binWidth);
    for (std::size_t i = 0; i < h.bins(); ++i) {
        const double s = h.centre(i);
        double depth = 0.0;
        for (const GaussianWear& b : bumps) depth += b.depth * std::exp(-0.5 * std::pow((s - b.centre) / b.sigma, 2));
        h.add(s, depth * h.width());
    }
    return wearRailProfile(rail, WearDistribution(h), 1.0, options);
}

}  // namespace railwear
