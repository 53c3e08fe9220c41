#include "railwear/contact/Profile.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "railwear/contact/Error.h"

namespace railwear {

const char* toString(ProfileKind kind) { return kind == ProfileKind::Wheel ? "wheel" : "rail"; }

Profile::Profile(ProfileKind kind, std::vector<Eigen::Vector2d> points, std::string name)
    : kind_(kind), name_(std::move(name)), points_(std::move(points)) {
    const std::string who = name_.empty() ? std::string("profile") : name_;
    if (points_.size() < 4)
        throw Error("needs at least 4 points, has " + std::to_string(points_.size()), who);
    s_.resize(points_.size());
    std::vector<double> ys(points_.size()), zs(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const auto& p = points_[i];
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            throw Error("point " + std::to_string(i + 1) + " is not finite", who);
        if (i > 0) {
            const double ds = (p - points_[i - 1]).norm();
            if (ds < 1e-9)
                throw Error("points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                " coincide (duplicate point)",
                            who);
            s_[i] = s_[i - 1] + ds;
        }
        ys[i] = p.x();
        zs[i] = p.y();
    }
    y_ = CubicSpline(s_, ys);
    z_ = CubicSpline(s_, zs);
    const auto [lo, hi] = std::minmax_element(ys.begin(), ys.end());
    yMin_ = *lo;
    yMax_ = *hi;
}

Eigen::Vector2d Profile::position(double s) const { return {y_.value(s), z_.value(s)}; }

Eigen::Vector2d Profile::tangent(double s) const {
    return Eigen::Vector2d(y_.derivative(s), z_.derivative(s)).normalized();
}

Eigen::Vector2d Profile::normal(double s) const {
    const Eigen::Vector2d t = tangent(s);
    // Rail material lies to the right of the direction of travel, wheel material to the left.
    return kind_ == ProfileKind::Rail ? Eigen::Vector2d(-t.y(), t.x())
                                      : Eigen::Vector2d(t.y(), -t.x());
}

double Profile::curvature(double s) const {
    const double dy = y_.derivative(s), dz = z_.derivative(s);
    const double ddy = y_.secondDerivative(s), ddz = z_.secondDerivative(s);
    const double ccw = (dy * ddz - dz * ddy) / std::pow(dy * dy + dz * dz, 1.5);
    return kind_ == ProfileKind::Rail ? -ccw : ccw;
}

std::optional<double> Profile::arcAtLateral(double y) const {
    if (y < yMin_ || y > yMax_) return std::nullopt;
    std::optional<double> best;
    double bestZ = 0.0;
    for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
        const double y0 = points_[i].x() - y, y1 = points_[i + 1].x() - y;
        if ((y0 > 0.0 && y1 > 0.0) || (y0 < 0.0 && y1 < 0.0)) continue;
        // Bisection on the spline between the bracketing knots.
        double a = s_[i], b = s_[i + 1], fa = y0;
        for (int it = 0; it < 60 && b - a > 1e-13; ++it) {
            const double m = 0.5 * (a + b);
            const double fm = y_.value(m) - y;
            if ((fm <= 0.0) == (fa <= 0.0)) {
                a = m;
                fa = fm;
            } else {
                b = m;
            }
        }
        const double s = 0.5 * (a + b);
        const double z = z_.value(s);
        const bool better = kind_ == ProfileKind::Rail ? z > bestZ : z < bestZ;
        if (!best || better) {
            best = s;
            bestZ = z;
        }
    }
    return best;
}

std::optional<double> Profile::heightAt(double y) const {
    const auto s = arcAtLateral(y);
    if (!s) return std::nullopt;
    return z_.value(*s);
}

Profile Profile::resampled(double spacing) const {
    const int n = std::max(4, static_cast<int>(std::ceil(length() / spacing)) + 1);
    std::vector<Eigen::Vector2d> pts(n);
    for (int i = 0; i < n; ++i) pts[i] = position(length() * i / (n - 1));
    Profile out(kind_, std::move(pts), name_);
    out.flangeBack_ = flangeBack_;
    return out;
}

namespace {

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        return u.x() * v.y() - u.y() * v.x();
    };
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
           d4 != 0;
}

std::string mm(double v) {
    std::ostringstream os;
    os.precision(4);
    os << std::fixed << v * 1e3;
    return os.str();
}

}  // namespace

std::vector<ProfileIssue> Profile::diagnose(double tolerance) const {
    std::vector<ProfileIssue> issues;
    const std::size_t n = points_.size();
    // Multi-valued runs: the lateral coordinate falls back below its running maximum.
    double yRunMax = points_[0].x();
    std::size_t runStart = 0;
    bool inRun = false;
    for (std::size_t i = 1; i < n; ++i) {
        const double y = points_[i].x();
        if (y < yRunMax - tolerance) {
            if (!inRun) runStart = i - 1;
            inRun = true;
        } else if (inRun && y >= yRunMax) {
            issues.push_back({ProfileIssue::Type::MultiValued, s_[runStart], s_[i],
                              "multi-valued in y between arc " + mm(s_[runStart]) + " and " +
                                  mm(s_[i]) + " mm (y " + mm(y) + " mm)"});
            inRun = false;
        }
        yRunMax = std::max(yRunMax, y);
    }
    if (inRun)
        issues.push_back({ProfileIssue::Type::MultiValued, s_[runStart], s_.back(),
                          "multi-valued in y from arc " + mm(s_[runStart]) + " mm to the end"});
    // Self-intersection: a sweep along y over the segments in the order of their lower ends,
    // each checked against those still open there. A profile is single-valued in y nearly
    // everywhere, so few are open at a time; checking all pairs took 3 ms of each wear update.
    const std::size_t segments = n - 1;
    auto lowY = [&](std::size_t i) { return std::min(points_[i].x(), points_[i + 1].x()); };
    auto highY = [&](std::size_t i) { return std::max(points_[i].x(), points_[i + 1].x()); };
    std::vector<std::size_t> order(segments);
    for (std::size_t i = 0; i < segments; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return lowY(a) < lowY(b) || (lowY(a) == lowY(b) && a < b);
    });
    std::vector<std::size_t> open;
    std::vector<std::pair<std::size_t, std::size_t>> crossings;
    for (const std::size_t i : order) {
        const double y = lowY(i);
        open.erase(std::remove_if(open.begin(), open.end(), [&](std::size_t j) { return highY(j) < y; }), open.end());
        for (const std::size_t j : open) {
            const std::size_t a = std::min(i, j), c = std::max(i, j);
            if (c < a + 2) continue;  // neighbours share a point
            const double zLo = std::min(points_[i].y(), points_[i + 1].y()), zHi = std::max(points_[i].y(), points_[i + 1].y());
            if (std::max(points_[j].y(), points_[j + 1].y()) < zLo || std::min(points_[j].y(), points_[j + 1].y()) > zHi)
                continue;
            if (segmentsCross(points_[a], points_[a + 1], points_[c], points_[c + 1])) crossings.emplace_back(a, c);
        }
        open.push_back(i);
    }
    std::sort(crossings.begin(), crossings.end());
    for (const auto& [i, j] : crossings)
        issues.push_back({ProfileIssue::Type::SelfIntersection, s_[i], s_[j + 1],
                          "self-intersection between arc " + mm(s_[i]) + " and " + mm(s_[j]) + " mm"});
    return issues;
}

}  // namespace railwear
