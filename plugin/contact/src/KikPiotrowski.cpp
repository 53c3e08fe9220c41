#include "railwear/contact/KikPiotrowski.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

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
    const ContactPointGeometry& g = point.geometry;
    const double angle = g.contactAngle + g.railAngleRate * (maximum.railArc - g.railArc);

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
    const double cosDelta = std::cos(angle);
    if (parameters_.scaling == KikPiotrowskiParameters::Scaling::HertzCalibrated) {
        // Effective curvatures: across, from the run of the current ε (ε·δ = B·(w/2)² for a
        // quadratic separation); along, the wheel's rolling circle seen along the normal.
        const double along = cosDelta / (2.0 * maximum.radius);
        for (int pass = 0; pass < 2; ++pass) {
            const double half = 0.5 * (etaHi - etaLo);
            if (!(half > 0.0)) break;
            const double b = across * delta / (half * half);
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
        const double a = std::sqrt(std::max(0.0, 2.0 * node.radius * g * lengthScale / cosDelta));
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
    patch.maxPressure = force / d1 * std::sqrt(2.0 * maximum.radius * delta0 * lengthScale / cosDelta);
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
