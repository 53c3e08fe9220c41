#include "railwear/wear/WearDepth.h"

#include <cmath>
#include <optional>
#include <utility>

namespace railwear {
namespace {

// Deeper than any wheel or rail is worn in service: a crossing this far is another part of
// the profile [m].
constexpr double kFarthest = 15e-3;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Arc of the worn profile's point on the line through p along n, by Newton's method on
// f(u) = (q(u) − p) × n from `guess`; empty if it leaves the profile or does not converge.
std::optional<double> onNormal(const Profile& worn, const Eigen::Vector2d& p, const Eigen::Vector2d& n, double guess) {
    double u = guess;
    for (int it = 0; it < 30; ++it) {
        const double f = cross(worn.position(u) - p, n);
        if (std::abs(f) < 1e-10) return u;
        const double df = cross(worn.tangent(u), n);
        if (std::abs(df) < 0.1) return std::nullopt;  // tangent nearly along the normal line
        u -= f / df;
        if (u < 0.0 || u > worn.length()) return std::nullopt;
    }
    return std::nullopt;
}

}  // namespace

std::vector<DepthSample> wearDepth(const Profile& reference, const Profile& worn, double spacing) {
    std::vector<DepthSample> out;
    double guess = 0.0;
    const double stretch = worn.length() / reference.length();
    for (double s = 0.0; s <= reference.length(); s += spacing) {
        const Eigen::Vector2d p = reference.position(s), n = reference.normal(s);
        // The last point found is the best guess for the next; the arc ratio restarts the march
        // after a gap.
        // A crossing further than kFarthest is another one of the normal line: try the other guess.
        auto crossing = [&](double start) -> std::optional<std::pair<double, double>> {
            const auto u = onNormal(worn, p, n, start);
            if (!u) return std::nullopt;
            const double depth = (p - worn.position(*u)).dot(n);
            if (std::abs(depth) > kFarthest) return std::nullopt;
            return std::make_pair(*u, depth);
        };
        auto hit = crossing(out.empty() ? s * stretch : guess + spacing * stretch);
        if (!hit) hit = crossing(s * stretch);
        if (!hit) continue;
        guess = hit->first;
        out.push_back({s, hit->second});
    }
    return out;
}

}  // namespace railwear
