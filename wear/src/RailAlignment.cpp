#include "railwear/wear/RailAlignment.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "railwear/contact/Error.h"

namespace railwear {
namespace {

constexpr int kMaxIterations = 50;
constexpr double kConverged = 1e-10;  // step in rotation [rad] and shift [m]

Eigen::Matrix2d rotationMatrix(double angle) {
    return Eigen::Rotation2Dd(angle).toRotationMatrix();
}

// Nearest point on a polyline and the unit normal of its segment.
struct Nearest {
    Eigen::Vector2d point, normal;
    double distance = std::numeric_limits<double>::infinity();
};

Nearest nearestOn(const std::vector<Eigen::Vector2d>& line, const Eigen::Vector2d& q) {
    Nearest best;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Eigen::Vector2d a = line[i], d = line[i + 1] - a;
        const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        const Eigen::Vector2d p = a + t * d;
        const double distance = (q - p).norm();
        if (distance < best.distance) best = {p, Eigen::Vector2d(-d.y(), d.x()).normalized(), distance};
    }
    return best;
}

}  // namespace

RailAlignment alignRail(const Profile& measured, const Profile& reference, const RailAlignmentOptions& o) {
    std::vector<Eigen::Vector2d> window;
    for (const Eigen::Vector2d& p : reference.points())
        if (p.x() >= o.windowFrom) window.push_back(p);
    if (window.size() < 10)
        throw Error("the reference rail '" + reference.name() + "' has no alignment window field-side of y = " +
                    std::to_string(1e3 * o.windowFrom) + " mm");
    Eigen::Vector2d pivot = Eigen::Vector2d::Zero();
    for (const auto& p : window) pivot += p;
    pivot /= static_cast<double>(window.size());

    RailAlignment a;
    std::vector<Eigen::Vector2d> moved(measured.points().size());
    auto move = [&] {
        const Eigen::Matrix2d R = rotationMatrix(a.rotation);
        for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = R * measured.points()[i] + a.shift;
    };
    // The first steps take every window point (an instrument may sit millimetres off), later
    // ones those within three times the last step's rms, or the reach.
    double gate = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        move();
        // Moving the measured curve by δt and δθ about the pivot moves its point c along the
        // normal n by n·(δt + δθ·perp(c − pivot)); the window point lies e = n·(r − c) from it.
        Eigen::Matrix3d lhs = Eigen::Matrix3d::Zero();  // the normal equations of the step
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        double squares = 0.0;
        int used = 0;
        for (const Eigen::Vector2d& r : window) {
            const Nearest c = nearestOn(moved, r);
            if (c.distance > gate) continue;
            const Eigen::Vector2d arm = c.point - pivot;
            const Eigen::Vector3d J(c.normal.dot(Eigen::Vector2d(-arm.y(), arm.x())), c.normal.x(), c.normal.y());
            const double e = c.normal.dot(r - c.point);
            lhs += J * J.transpose();
            rhs += J * e;
            squares += e * e;
            ++used;
        }
        if (used < 3) break;
        gate = std::max(o.reach, 3.0 * std::sqrt(squares / used));
        const Eigen::Vector3d step = lhs.ldlt().solve(rhs);
        // Compose: p ↦ R(δθ)(p − pivot) + pivot + δt after the current motion.
        const Eigen::Matrix2d dR = rotationMatrix(step[0]);
        a.rotation += step[0];
        a.shift = dR * (a.shift - pivot) + pivot + step.tail<2>();
        if (std::abs(step[0]) < kConverged && step.tail<2>().norm() < kConverged) break;
    }
    move();
    double squares = 0.0;
    for (const Eigen::Vector2d& r : window) {
        const Nearest c = nearestOn(moved, r);
        if (c.distance > o.reach) continue;
        squares += c.distance * c.distance;
        ++a.points;
    }
    if (2 * a.points < static_cast<int>(window.size()))
        throw Error("the measured rail '" + measured.name() + "' does not cover the alignment window (the head " +
                    "field-side of y = " + std::to_string(1e3 * o.windowFrom) + " mm on the reference '" +
                    reference.name() + "'): only " + std::to_string(a.points) + " of " +
                    std::to_string(window.size()) + " points lie within " + std::to_string(1e3 * o.reach) + " mm of it");
    a.rms = std::sqrt(squares / a.points);
    return a;
}

Profile aligned(const Profile& profile, const RailAlignment& a) {
    const Eigen::Matrix2d R = rotationMatrix(a.rotation);
    std::vector<Eigen::Vector2d> points;
    points.reserve(profile.size());
    for (const Eigen::Vector2d& p : profile.points()) points.push_back(R * p + a.shift);
    return Profile(profile.kind(), std::move(points), profile.name());
}

}  // namespace railwear
