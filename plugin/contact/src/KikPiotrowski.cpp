#include "railwear/contact/KikPiotrowski.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "railwear/contact/RailSurface.h"
#include "ElementStations.h"
#include "HertzFactors.h"
#include "StripKernel.h"

namespace railwear {
namespace {

constexpr double pi = std::numbers::pi;

int paddedStride(int strips) { return (strips + 3) & ~3; }

// Pressure scale that makes the element pressures p = scale·√(a_j² − x²) at the element
// centres sum to the normal force exactly, so that the discrete patch carries N.
double discreteScale(const ContactPatch& p, double force) {
    const int n = p.elementsPerStrip;
    double sum = 0.0;
    for (int j = 0; j < p.strips; ++j) sum += p.stripHalfLength[j] * p.stripHalfLength[j];
    sum *= detail::elementStations(n).rootSum * 2.0 / n * p.stripWidth;
    return sum > 0.0 ? force / sum : 0.0;
}

// How a strip's surfaces part along the rolling direction. At x from the contact the wheel's
// cross-section is lifted by u = x²/(2r) straight up in the side frame (the wheel is a body of
// revolution): by u·cosδ along the patch normal and by u·sinδ along η, the section sliding
// along itself. With the section the circle of curvature κ that it is at the maximum, a strip
// leaves the rail by
//     g(u) = u·cosδ + ½κ·sin²δ·u²,
// x²·cosδ/(2r) at the tread, and finite at a vertical flank, where cosδ vanishes and the
// quadratic alone made the strips endless (and at δ > 90° empty, so that the force flickered
// between the two). The section's slope off the maximum, a term −u·sinδ·κ·(η − η0), is left
// out: exact on a torus, it took κ from the patch's ends across a wide conformal patch (a worn
// throat wrapping a gauge corner, 23 mm across, 35° to 67°), where it made strips 0.36 m long.
// Where the circle does not bound a strip (a hollow section at 90°), the slide does, as a last
// bound: it may carry into the strip wheel material from no further than a patch's width
// beyond the patch's edge, more only as the lift presses that material into the rail.
class StripLift {
public:
    // κ: the rail's curvature in the cross-section plus the overlap's, from the parabola
    // through the maximum and the patch's edges (where the overlap is δ and δ − δ0). `fall`:
    // the overlap's mean slope beyond the edge the slide comes from (η < etaLo for sinδ > 0).
    StripLift(double cosAngle, double sinAngle, double railCurvature, double delta0, double etaLo, double etaMax,
              double etaHi, double fall)
        : cos_(cosAngle), sin_(sinAngle), etaLo_(etaLo), etaHi_(etaHi) {
        const double below = etaMax - etaLo, above = etaHi - etaMax;
        const double curvature = railCurvature + (below > 0.0 && above > 0.0 ? 2.0 * delta0 / (below * above) : 0.0);
        quartic_ = 0.5 * std::max(0.0, curvature) * sin_ * sin_;
        // A lift at cosδ < 0 presses the material beyond the edge in by u·|cosδ|, against the
        // overlap's fall there: the room widens, fourfold at most.
        const double pressed = cos_ < 0.0 && fall > 0.0 ? -cos_ / fall : 0.0;
        perRoom_ = std::max(std::abs(sin_) - pressed, 0.25 * std::abs(sin_));
    }
    // The mean rate c = g/u at which a strip at η with the virtual interpenetration g > 0 parts
    // over the lift u that takes it apart: u·c = g (cosδ at the tread). Positive wherever the
    // patch has a width.
    double rate(double g, double eta) const {
        const double c = cos_, root = std::sqrt(c * c + 4.0 * quartic_ * g);
        const double r = c > 0.0 ? 0.5 * (c + root) : quartic_ > 0.0 ? 2.0 * quartic_ * g / (root - c) : 0.0;
        // The slide may cross the patch and as much again beyond its edge (where the wheel's
        // section, not the rail's, may bound it: a torus on a gauge corner slides so far).
        const double room = (sin_ > 0.0 ? eta - etaLo_ : etaHi_ - eta) + (etaHi_ - etaLo_);
        return std::max(r, g * perRoom_ / room);
    }

private:
    double cos_, sin_, etaLo_, etaHi_;
    double quartic_ = 0.0, perRoom_ = 0.0;
};

// The rail's normal at rail arc s, as a contact angle, and how fast it turns along the arc.
// Without the rail surface, turned from the point's by the rail's curvature there: a first
// order that fails where the maximum lies far down a gauge corner (on a gauge face conforming
// to a worn flank, 11 mm of arc gave 117° for the face's 89°, and a patch beyond 90°).
struct RailNormal {
    double angle, turnRate;
};
RailNormal railNormal(const ContactPoint& point, double s) {
    const ContactPointGeometry& g = point.geometry;
    if (!point.rail) return {g.contactAngle + g.railAngleRate * (s - g.railArc), g.railAngleRate};
    const Eigen::Vector2d t = point.rail->tangent(s);
    return {std::atan2(t.y(), t.x()), -point.rail->profile().curvature(s)};
}

void equivalentEllipse(ContactPatch& p) {
    // Kik-Piotrowski (2008): keep the area and the ratio of length to width.
    const double r = std::sqrt(p.area / pi);
    p.equivalentA = r * std::sqrt(p.length / p.width);
    p.equivalentB = r * std::sqrt(p.width / p.length);
}

}  // namespace

KikPiotrowski::KikPiotrowski(const ElasticMaterial& material,
                             const KikPiotrowskiParameters& parameters)
    : material_(material), parameters_(parameters) {}

bool KikPiotrowski::solve(const ContactPoint& point, const Interpenetration& overlap,
                          double approachRate, ContactPatch& patch) const {
    const SeparationView& h = point.separation;
    if (h.sourceCount() == 0) return false;
    const double lo = h.lower(), hi = h.upper(), step = h.step();
    auto o = [&](double eta) { return overlap.atPoint + overlap.slope * eta - h.separation(eta); };

    // Maximum of the rigid interpenetration: climb from the contact point.
    double etaMax = std::clamp(0.0, lo, hi), oMax = o(etaMax);
    for (double dir : {-1.0, 1.0}) {
        for (double e = etaMax + dir * step; e >= lo && e <= hi; e += dir * step) {
            const double v = o(e);
            if (v <= oMax) break;
            etaMax = e;
            oMax = v;
        }
    }
    if (oMax <= 0.0) return false;
    const double delta = oMax;
    // The patch's normal is the rail's where the surfaces interpenetrate most: off the contact
    // point where the pose is rolled from the rigid one, or the wheel has worn since the table.
    const SeparationNode maximum = h.at(etaMax);
    const RailNormal normal = railNormal(point, maximum.railArc);
    const double angle = normal.angle, cosAngle = std::cos(angle), sinAngle = std::sin(angle);

    // The run around the maximum where the virtual interpenetration is positive: stepped out
    // four nodes at a time, the crossing then found by regula falsi on the bracket.
    auto edge = [&](double dir, double threshold) {
        const double coarse = 4.0 * step;
        double inside = etaMax, gInside = oMax - threshold;
        for (double e = etaMax + dir * coarse;; e += dir * coarse) {
            if (e < lo || e > hi) {
                const double end = dir < 0 ? lo : hi;  // the separation function ends
                if (o(end) - threshold > 0.0) return end;
                e = end;
            }
            double gOut = o(e) - threshold;
            if (gOut > 0.0) {
                inside = e;
                gInside = gOut;
                continue;
            }
            double out = e;
            for (int i = 0; i < 3; ++i) {
                const double mid = inside + (out - inside) * gInside / (gInside - gOut);
                const double gMid = o(mid) - threshold;
                if (gMid > 0.0) {
                    inside = mid;
                    gInside = gMid;
                } else {
                    out = mid;
                    gOut = gMid;
                }
            }
            return inside + (out - inside) * gInside / (gInside - gOut);
        }
    };
    double across = parameters_.interpenetrationFactor, lengthScale = 1.0;
    double etaLo = edge(-1.0, (1.0 - across) * delta), etaHi = edge(1.0, (1.0 - across) * delta);
    auto lift = [&] {
        // The overlap's fall just beyond the edge the slide comes from (over one strip of the
        // smallest count): a flat face ending on a fillet falls steeply there, a torus as its
        // parabola.
        const bool upwards = sinAngle > 0.0;
        const double edgeEta = upwards ? etaLo : etaHi, reach = (etaHi - etaLo) / parameters_.minStrips;
        const double probe = std::clamp(edgeEta + (upwards ? -reach : reach), lo, hi);
        const double span = std::abs(probe - edgeEta), level = (1.0 - across) * delta;
        const double fall = span > 0.0 ? std::max(0.0, (level - o(probe)) / span) : 0.0;
        return StripLift(cosAngle, sinAngle, normal.turnRate, across * delta, etaLo, etaMax, etaHi, fall);
    };
    if (parameters_.scaling == KikPiotrowskiParameters::Scaling::HertzCalibrated) {
        // Effective curvatures: across, from the run of the current ε (ε·δ = B·(w/2)² for a
        // quadratic separation); along, the wheel's rolling circle seen along the normal.
        for (int pass = 0; pass < 2; ++pass) {
            const double half = 0.5 * (etaHi - etaLo);
            if (!(half > 0.0)) break;
            const double b = across * delta / (half * half);
            const double along = lift().rate(across * delta, etaMax) / (2.0 * maximum.radius);
            const detail::HertzFactors f = detail::hertzFactors(b / along);
            across = f.across;
            lengthScale = f.along / f.across;
            etaLo = edge(-1.0, (1.0 - across) * delta);
            etaHi = edge(1.0, (1.0 - across) * delta);
        }
    }
    const double delta0 = across * delta, threshold = delta - delta0;
    const double width = etaHi - etaLo;
    if (width <= 0.0) return false;
    const StripLift strip = lift();
    auto halfLength = [&](double g, double eta, double radius) {
        return g > 0.0 ? std::sqrt(2.0 * radius * g * lengthScale / strip.rate(g, eta)) : 0.0;
    };

    const int n = std::min(kMaxStrips, std::max(parameters_.minStrips,
                                                static_cast<int>(std::ceil(width / parameters_.stripWidth))));
    const double dEta = width / n;
    patch.strips = n;
    patch.stride = paddedStride(n);
    patch.elementsPerStrip = std::min(kMaxElementsPerStrip, parameters_.elementsPerStrip);
    patch.stripWidth = dEta;
    const detail::StripKernel& kernel = detail::stripKernel();
    std::array<SeparationNode, kMaxStrips> nodes;
    h.sampleCentres(etaLo, dEta, n, nodes.data());
    double d1 = 0.0, d3 = 0.0, area = 0.0, longest = 0.0;
    for (int j = 0; j < n; ++j) {
        const double eta = etaLo + (j + 0.5) * dEta;
        const SeparationNode& node = nodes[j];
        const double g = overlap.atPoint + overlap.slope * eta - node.h - threshold;
        const double a = halfLength(g, eta, node.radius);
        patch.stripEta[j] = eta;
        patch.stripHalfLength[j] = a;
        patch.stripWheelArc[j] = node.wheelArc;
        patch.stripRailArc[j] = node.railArc;
        patch.stripRadius[j] = node.radius;
        patch.stripCreepOffset[j] = 0.0;
        if (a <= 0.0) continue;
        d1 += 0.5 * pi * a * a * dEta;
        d3 += a * a * (kernel(eta + 0.5 * dEta - etaMax, a) - kernel(eta - 0.5 * dEta - etaMax, a));
        area += 2.0 * a * dEta;
        longest = std::max(longest, 2.0 * a);
    }
    for (int j = n; j < patch.stride; ++j) patch.stripHalfLength[j] = 0.0;
    if (d1 <= 0.0 || d3 <= 0.0) return false;

    const ElasticMaterial& m = material_;
    const double elastic = pi * m.youngsModulus * delta /
                           (2.0 * (1.0 - m.poissonRatio * m.poissonRatio)) * d1 / d3;
    const double damping = parameters_.dampingRatio * 1.5 * elastic / delta * approachRate;
    const double force = std::max(0.0, elastic + damping);
    patch.dampingPower = (force - elastic) * approachRate;

    // Reference point of the tangential problem and of the patch loads: the centre of pressure
    // (each strip carries a load ∝ a_j²), where the normal force acts.
    double moment = 0.0;
    for (int j = 0; j < n; ++j) moment += patch.stripEta[j] * patch.stripHalfLength[j] * patch.stripHalfLength[j];
    const double etaCentre = moment / (d1 / (0.5 * pi * dEta));
    const SeparationNode centre = h.at(etaCentre);
    patch.point = 0;
    patch.contactAngle = angle;
    patch.referenceEta = etaCentre;
    patch.maximumEta = etaMax;
    patch.railArc = centre.railArc;
    patch.wheelArc = centre.wheelArc;
    patch.rollingRadius = centre.radius;
    patch.approach = delta;
    patch.virtualPenetration = delta0;
    patch.normalForce = force;
    patch.maxPressure = force / d1 * halfLength(delta0, etaMax, maximum.radius);
    patch.pressureScale = discreteScale(patch, force);
    patch.area = area;
    patch.length = longest;
    patch.width = width;
    equivalentEllipse(patch);
    return true;
}

void makeHertzPatch(double a, double b, double normalForce, double maxPressure, int strips,
                    int elementsPerStrip, ContactPatch& patch) {
    const int n = std::min(kMaxStrips, strips);
    patch.strips = n;
    patch.stride = paddedStride(n);
    patch.elementsPerStrip = std::min(kMaxElementsPerStrip, elementsPerStrip);
    patch.stripWidth = 2.0 * b / n;
    for (int j = 0; j < patch.stride; ++j) {
        const double eta = -b + (j + 0.5) * patch.stripWidth;
        patch.stripEta[j] = eta;
        patch.stripCreepOffset[j] = 0.0;
        patch.stripHalfLength[j] = j < n ? a * std::sqrt(std::max(0.0, 1.0 - eta * eta / (b * b))) : 0.0;
    }
    patch.referenceEta = 0.0;
    patch.maximumEta = 0.0;
    patch.normalForce = normalForce;
    patch.maxPressure = maxPressure;
    patch.pressureScale = discreteScale(patch, normalForce);
    patch.area = pi * a * b;
    patch.length = 2.0 * a;
    patch.width = 2.0 * b;
    patch.equivalentA = a;
    patch.equivalentB = b;
}

}  // namespace railwear
