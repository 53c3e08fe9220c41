#include "railwear/wear/ControlParameters.h"

#include <cmath>
#include <string>

#include "railwear/contact/Error.h"

namespace railwear {
namespace {

constexpr double kScan = 0.1e-3;  // scanning step along the arc [m]

std::string mm(double metres) { return std::to_string(1e3 * metres) + " mm"; }

// Arc of the first point, going from `from` towards `to`, where f changes sign; refined by
// bisection. Empty if f keeps its sign.
template <class F>
std::optional<double> firstRoot(const F& f, double from, double to) {
    const int n = std::max(1, static_cast<int>(std::abs(to - from) / kScan));
    double a = from, fa = f(a);
    for (int i = 1; i <= n; ++i) {
        double b = from + (to - from) * i / n;
        const double fb = f(b);
        if (fa == 0.0) return a;
        if ((fa < 0.0) != (fb < 0.0)) {
            for (int it = 0; it < 60; ++it) {
                const double m = 0.5 * (a + b), fm = f(m);
                if ((fa < 0.0) != (fm < 0.0)) {
                    b = m;
                } else {
                    a = m;
                    fa = fm;
                }
            }
            return 0.5 * (a + b);
        }
        a = b;
        fa = fb;
    }
    return std::nullopt;
}

// The point of the branch from arc `from` to `to` at height z (first crossing from `from`).
Eigen::Vector2d atHeight(const Profile& p, double z, double from, double to, const char* what) {
    const auto s = firstRoot([&](double u) { return p.position(u).y() - z; }, from, to);
    if (!s) throw Error(std::string(what) + ": no point of profile '" + p.name() + "' at height " + mm(z));
    return p.position(*s);
}

// Arc of the lowest point (a wheel's flange vertex) between two arcs.
double lowest(const Profile& p, double from, double to) {
    double best = from, z = p.position(from).y();
    for (double s = from; s <= to; s += kScan)
        if (p.position(s).y() < z) z = p.position(s).y(), best = s;
    return best;
}

struct Flange {
    double back, datumHeight, tipArc, tipHeight, datumArc;
};

Flange flangeOf(const Profile& wheel, const WheelMeasuringPoints& m) {
    if (!wheel.flangeBack())
        throw Error("the wheel profile '" + wheel.name() + "' does not know its flange back", "", 0, "flange back");
    Flange f;
    f.back = *wheel.flangeBack();
    const auto datum = wheel.arcAtLateral(f.back + m.L2);
    if (!datum) throw Error("the tread datum " + mm(m.L2) + " from the flange back is off the profile '" + wheel.name() + "'");
    f.datumArc = *datum;
    f.datumHeight = wheel.position(f.datumArc).y();
    f.tipArc = lowest(wheel, 0.0, f.datumArc);
    f.tipHeight = wheel.position(f.tipArc).y();
    return f;
}

// Horizontal position of the flank (between tip and datum) at height z.
double flankAt(const Profile& wheel, const Flange& f, double z, const char* what) {
    return atHeight(wheel, z, f.tipArc, f.datumArc, what).x();
}

// The rail's gauge-side branch: from the profile's start to its top on the axis.
double topArc(const Profile& rail) {
    const auto s = rail.arcAtLateral(0.0);
    if (!s) throw Error("the rail profile '" + rail.name() + "' does not cross its axis y = 0");
    return *s;
}

double gaugeFaceAt(const Profile& rail, double z, const char* what) {
    // From the top down the gauge side: the first point at that height.
    return atHeight(rail, z, topArc(rail), 0.0, what).x();
}

}  // namespace

WheelControlParameters wheelControlParameters(const Profile& wheel, const Profile* reference,
                                              const WheelMeasuringPoints& m) {
    const Flange f = flangeOf(wheel, m);
    WheelControlParameters out;
    out.Sh = f.datumHeight - f.tipHeight;
    const double sd = flankAt(wheel, f, f.datumHeight - m.L3, "Sd");
    out.Sd = sd - f.back;
    out.qR = sd - flankAt(wheel, f, f.tipHeight + m.L1, "qR");
    out.St = flankAt(wheel, f, f.tipHeight + m.stDepth, "St") - f.back;
    if (reference) {
        const WheelControlParameters ref = wheelControlParameters(*reference, nullptr, m);
        const Flange fr = flangeOf(*reference, m);
        out.Tw = f.datumHeight - fr.datumHeight;
        out.dSd = ref.Sd - out.Sd;
        out.dSt = ref.St - out.St;
    }
    return out;
}

RailControlParameters railControlParameters(const Profile& rail, const Profile& reference,
                                            const RailMeasuringPoints& m) {
    RailControlParameters out;
    topArc(reference), topArc(rail);  // both must cross the axis: a clear error if not
    const double topRef = *reference.heightAt(0.0), top = *rail.heightAt(0.0);
    out.W1 = topRef - top;
    out.W2 = gaugeFaceAt(rail, topRef - m.H, "W2") - gaugeFaceAt(reference, topRef - m.H, "W2");
    out.W4 = gaugeFaceAt(rail, top - m.H, "W4") - gaugeFaceAt(reference, top - m.H, "W4");
    // W3: the reference's gauge-corner point whose outward normal is (−cos α, sin α), and the
    // worn profile along that normal.
    const Eigen::Vector2d n(-std::cos(m.alpha), std::sin(m.alpha));
    const auto corner = firstRoot(
        [&](double s) {
            const Eigen::Vector2d q = reference.normal(s);
            return q.x() * n.y() - q.y() * n.x();  // zero where the normal is parallel to n
        },
        topArc(reference), 0.0);
    if (!corner) throw Error("W3: the reference rail has no gauge-corner point with its normal at α");
    const Eigen::Vector2d origin = reference.position(*corner);
    const auto cut = firstRoot(
        [&](double s) {
            const Eigen::Vector2d d = rail.position(s) - origin;
            return d.x() * n.y() - d.y() * n.x();  // zero on the line through origin along n
        },
        topArc(rail), 0.0);
    if (!cut) throw Error("W3: the worn rail does not cross the 45° line of the gauge corner");
    out.W3 = (origin - rail.position(*cut)).dot(n);
    return out;
}

}  // namespace railwear
