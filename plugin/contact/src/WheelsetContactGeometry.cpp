#include "railwear/contact/WheelsetContactGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "SideSearch.h"
#include "railwear/contact/Error.h"

namespace railwear {
namespace {

std::array<WheelSurface, 2> mountWheels(const Profile& left, const Profile& right,
                                        const WheelsetDimensions& d, double spacing) {
    return {WheelSurface(left, mountWheel(left, d), spacing),
            WheelSurface(right, mountWheel(right, d), spacing)};
}

std::array<RailSurface, 2> mountRails(const Profile& left, const Profile& right,
                                      const TrackGauge& g) {
    return {RailSurface(left, mountRail(left, g)), RailSurface(right, mountRail(right, g))};
}

}  // namespace

WheelsetContactGeometry::WheelsetContactGeometry(const Profile& leftWheel,
                                                 const Profile& rightWheel,
                                                 const Profile& leftRail,
                                                 const Profile& rightRail,
                                                 const WheelsetDimensions& dimensions,
                                                 const TrackGauge& gauge, const Options& options)
    : wheels_(mountWheels(leftWheel, rightWheel, dimensions, options.wheelSampleSpacing)),
      rails_(mountRails(leftRail, rightRail, gauge)),
      dimensions_(dimensions),
      gauge_(gauge),
      options_(options) {
    if (leftWheel.kind() != ProfileKind::Wheel || rightWheel.kind() != ProfileKind::Wheel ||
        leftRail.kind() != ProfileKind::Rail || rightRail.kind() != ProfileKind::Rail)
        throw Error("wheelset geometry needs two wheel and two rail profiles");
}

void WheelsetContactGeometry::setWheelProfile(Side side, const Profile& profile) {
    auto& w = wheels_[static_cast<int>(side)];
    w = WheelSurface(profile, w.mounting(), options_.wheelSampleSpacing);
}

void WheelsetContactGeometry::setRailProfile(Side side, const Profile& profile) {
    auto& r = rails_[static_cast<int>(side)];
    r = RailSurface(profile, r.mounting());
}

bool WheelsetContactGeometry::sharesRailsWith(const WheelsetContactGeometry& other) const {
    for (int i = 0; i < 2; ++i)
        if (rails_[i].profile().points() != other.rails_[i].profile().points() ||
            !(rails_[i].mounting() == other.rails_[i].mounting()) || !(wheels_[i].mounting() == other.wheels_[i].mounting()))
            return false;
    return dimensions_ == other.dimensions_ && gauge_ == other.gauge_ && options_ == other.options_;
}

void WheelsetContactGeometry::prepare(WheelsetContact& out) const {
    const std::size_t needed = 2 * kMaxContactPoints * (options_.separationMaxNodes + 1);
    if (out.storage.size() < needed) out.storage.resize(needed);
}

void WheelsetContactGeometry::evaluate(const WheelsetPose& pose, WheelsetContact& out,
                                       ContactWorkspace& ws) const {
    prepare(out);
    out.pose = pose;
    std::size_t used = 0;
    for (Side s : {Side::Left, Side::Right}) {
        const int i = static_cast<int>(s);
        detail::findContactPoints(wheels_[i], rails_[i], detail::sidePose(pose, s), options_, ws,
                                  ws.locus[i], out.sides[i], out.storage, used);
    }
}

WheelsetPose WheelsetContactGeometry::solveRigid(double y, double yaw, std::optional<double> roll,
                                                 ContactWorkspace& ws, double rollGuess) const {
    // Height enters every vertical separation additively, so at a trial roll both gaps are
    // found at one height; the roll that equalises them is the root of the continuous,
    // increasing (but kinked where the contact jumps between tread and flange) function
    // F(φ) = gap_L − gap_R, solved by Newton steps kept inside a bracket.
    WheelsetPose pose{y, dimensions_.nominalRadius, roll.value_or(rollGuess), yaw};
    struct Gaps {
        double left, right;
        double slope;  // dF/dφ
    };
    // Sample windows: after a full pass, only samples within 3 mm of the lowest separation are
    // recomputed, until the roll has moved more than 2 mrad from that pass.
    std::array<std::pair<std::size_t, std::size_t>, 2> window;
    double windowRoll = pose.roll;
    auto fullWindows = [&] {
        for (int i = 0; i < 2; ++i) window[i] = {0, wheels_[i].samples().size()};
    };
    auto narrowWindows = [&](double lowestLeft, double lowestRight) {
        for (int i = 0; i < 2; ++i) {
            const auto& d = ws.locus[i].gap;
            const double lowest = i == 0 ? lowestLeft : lowestRight;
            // From each end to the first sample within: the window lies inside.
            auto within = [&](std::size_t k) { return d[k] < lowest + 3e-3; };
            std::size_t first = 0, last = d.size();
            while (first < last && !within(first)) ++first;
            while (last > first && !within(last - 1)) --last;
            window[i] = {first > 0 ? first - 1 : 0, std::min(d.size(), last + 1)};
        }
    };
    fullWindows();
    auto gaps = [&](double r) {
        pose.roll = r;
        Gaps g{};
        for (Side s : {Side::Left, Side::Right}) {
            const int i = static_cast<int>(s);
            WheelLocus& L = ws.locus[i];
            const detail::SidePose sp = detail::sidePose(pose, s);
            int k = detail::computeLocus(wheels_[i], rails_[i], sp, L, window[i].first, window[i].second);
            if (k < 0 && (window[i].first > 0 || window[i].second < wheels_[i].samples().size())) {
                // The narrowed window lost the contact (it moved across the wheel, as it does
                // on a worn flank at yaw): search the whole wheel before giving up.
                window[i] = {0, wheels_[i].samples().size()};
                k = detail::computeLocus(wheels_[i], rails_[i], sp, L, 0, window[i].second);
            }
            if (k < 0)
                throw Error(std::string("no contact between the ") + toString(s) +
                            " wheel and rail at y = " + std::to_string(y * 1e3) + " mm");
            const auto m = detail::refineMinimum(L, k);
            // A side-frame roll dφ moves the wheel point by (r dφ, (Y − y_s) dφ); on a rail of
            // slope tan δ its vertical gap changes by ((Y − y_s) − r tan δ) dφ. In flange
            // contact the lateral part wins: the gap grows as that wheel is lowered.
            const double h = 0.05e-3;
            double z0, z1, sr;
            const bool ok = rails_[i].surfaceAt(m.lateral - h, z0, sr) && rails_[i].surfaceAt(m.lateral + h, z1, sr);
            const double railSlope = ok ? (z1 - z0) / (2.0 * h) : 0.0;
            const double radius = wheels_[i].samples()[k].radius;
            const double dGap = (m.lateral - sp.y) - railSlope * radius;
            if (s == Side::Left) {
                g.left = m.gap;
                g.slope += dGap;
            } else {
                g.right = m.gap;
                g.slope += dGap;  // side roll is −φ, and F subtracts the right gap
            }
        }
        return g;
    };
    Gaps g = gaps(pose.roll);
    narrowWindows(g.left, g.right);
    if (roll) {
        pose.z -= std::min(g.left, g.right);
        return pose;
    }
    constexpr double tolerance = 1e-11;
    double lo = -1.0, hi = 1.0;  // roll bracket [rad]
    bool haveLo = false, haveHi = false;
    double r = pose.roll, previous = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < 100; ++iteration) {
        const double f = g.left - g.right;
        // Converged, or bracketed to nothing: the sampled surfaces make the gap difference step
        // by up to nanometres, so it may never fall below the tolerance exactly.
        if (std::abs(f) < tolerance || (haveLo && haveHi && hi - lo < 1e-12)) {
            pose.z -= std::min(g.left, g.right);
            return pose;
        }
        if (f < 0.0) {
            lo = r, haveLo = true;
        } else {
            hi = r, haveHi = true;
        }
        // A Newton step at most kMaxStep: next to a kink the slope may be nearly zero, and a
        // step of radians leaves the profiles (no contact at all) before a bracket is found.
        constexpr double kMaxStep = 2e-3;
        double next = g.slope > 0.0 ? r - std::clamp(f / g.slope, -kMaxStep, kMaxStep) : r - (f < 0.0 ? -1e-3 : 1e-3);
        // Bisect where Newton leaves the bracket or stalls on a kink.
        if (haveLo && haveHi && (!(next > lo && next < hi) || std::abs(f) > 0.5 * previous))
            next = 0.5 * (lo + hi);
        previous = std::abs(f);
        r = next;
        if (std::abs(r - windowRoll) > 2e-3) {
            fullWindows();
            g = gaps(r);
            narrowWindows(g.left, g.right);
            windowRoll = r;
        } else {
            g = gaps(r);
        }
    }
    throw Error("rigid contact search did not converge at y = " + std::to_string(y * 1e3) +
                " mm, yaw = " + std::to_string(yaw * 1e3) + " mrad");
}

}  // namespace railwear
