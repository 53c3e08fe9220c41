#include "SideSearch.h"

#include "SmallSort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace railwear::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// floor/ceil for values well inside the int range, without a libm call.
int floorInt(double x) {
    const int i = static_cast<int>(x);
    return x < i ? i - 1 : i;
}
int ceilInt(double x) {
    const int i = static_cast<int>(x);
    return x > i ? i + 1 : i;
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

// The first index of the lowest finite value in [first, last), −1 if there is none: the minimum
// in four lanes, which vectorise, then its first place. A running arg-min waits on every compare.
int lowest(const double* __restrict d, std::size_t first, std::size_t last) {
    std::array<double, 4> lane{kInf, kInf, kInf, kInf};
    std::size_t i = first;
    for (; i + 4 <= last; i += 4)
        for (int k = 0; k < 4; ++k) lane[k] = d[i + k] < lane[k] ? d[i + k] : lane[k];
    double value = std::min(std::min(lane[0], lane[1]), std::min(lane[2], lane[3]));
    for (; i < last; ++i) value = d[i] < value ? d[i] : value;
    if (!(value < kInf)) return -1;
    // Its first place, four samples a test.
    for (i = first; i + 4 <= last && !(d[i] == value || d[i + 1] == value || d[i + 2] == value || d[i + 3] == value);)
        i += 4;
    while (d[i] != value) ++i;
    return static_cast<int>(i);
}

struct Basin {
    int minimum, low, high;  // sample indices
};

// Local minima of the separation; neighbours whose barrier rises less than `merge` above the
// higher of the two are one contact (profile ripple), and the higher minimum is dropped.
// Afterwards ws.minima[j] and ws.barriers[j] (between minima j and j+1) describe the basins.
void findBasins(const std::vector<double>& d, ContactWorkspace& ws, double merge) {
    const int n = static_cast<int>(d.size());
    ws.minima.clear();
    for (int i = 0; i < n; ++i) {
        if (!(d[i] < kInf)) continue;
        const double left = i > 0 ? d[i - 1] : kInf, right = i + 1 < n ? d[i + 1] : kInf;
        if (d[i] < left && d[i] <= right) ws.minima.push_back(i);
    }
    ws.barriers.clear();
    for (std::size_t j = 0; j + 1 < ws.minima.size(); ++j) {
        int arg = ws.minima[j] + 1;
        for (int i = arg; i < ws.minima[j + 1]; ++i)
            if (!(d[i] <= d[arg])) arg = i;  // +inf (no rail) is the highest barrier
        ws.barriers.push_back(arg);
    }
    for (;;) {
        int worst = -1;
        double lowestRise = merge;
        for (std::size_t j = 0; j < ws.barriers.size(); ++j) {
            const double rise = d[ws.barriers[j]] - std::max(d[ws.minima[j]], d[ws.minima[j + 1]]);
            if (rise < lowestRise) {
                lowestRise = rise;
                worst = static_cast<int>(j);
            }
        }
        if (worst < 0) return;
        const int drop = d[ws.minima[worst]] > d[ws.minima[worst + 1]] ? worst : worst + 1;
        const int last = static_cast<int>(ws.minima.size()) - 1;
        if (drop == 0) {
            ws.barriers.erase(ws.barriers.begin());
        } else if (drop == last) {
            ws.barriers.pop_back();
        } else {
            if (!(d[ws.barriers[drop]] <= d[ws.barriers[drop - 1]]))
                ws.barriers[drop - 1] = ws.barriers[drop];
            ws.barriers.erase(ws.barriers.begin() + drop);
        }
        ws.minima.erase(ws.minima.begin() + drop);
    }
}

Basin basinOf(const std::vector<double>& d, const ContactWorkspace& ws, int j) {
    const int n = static_cast<int>(d.size()), m = static_cast<int>(ws.minima.size());
    int lo = j > 0 ? ws.barriers[j - 1] : ws.minima[j];
    int hi = j + 1 < m ? ws.barriers[j] : ws.minima[j];
    if (j == 0)
        while (lo > 0 && d[lo - 1] < kInf) --lo;
    if (j + 1 == m)
        while (hi + 1 < n && d[hi + 1] < kInf) ++hi;
    return {ws.minima[j], lo, hi};
}

// A contact frame: its origin (the rail surface point) and direction (the contact angle).
struct ContactFrame {
    double lateral, vertical, cd, sd;
};

// The frame coordinates η (along the rail tangent in the cross-section) and ζ (along the
// normal) of the points (y[i], z[i]), i < n, and the reciprocal η spans of the chords between
// them: vectorised apart from the raster, which would wait on a division per chord.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void frameCoordinates(
    const ContactFrame f, const double* __restrict y, const double* __restrict z, std::size_t n,
    double* __restrict eta, double* __restrict zeta, double* __restrict perEta) {
    for (std::size_t i = 0; i < n; ++i) {
        eta[i] = (y[i] - f.lateral) * f.cd + (z[i] - f.vertical) * f.sd;
        zeta[i] = -(y[i] - f.lateral) * f.sd + (z[i] - f.vertical) * f.cd;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) perEta[i] = 1.0 / (eta[i + 1] - eta[i]);
}

// Makes the scratch arrays hold at least n values (never shrinking them: a resize up fills).
void atLeast(std::size_t n, std::vector<double>& a) {
    if (a.size() < n) a.resize(n);
}

void toFrame(const ContactFrame& f, const double* y, const double* z, std::size_t n, FramedChords& out) {
    for (auto* a : {&out.eta, &out.zeta, &out.perEta}) atLeast(n, *a);
    frameCoordinates(f, y, z, n, out.eta.data(), out.zeta.data(), out.perEta.data());
}

// Separation function of one contact point in its contact frame. Both surfaces are rastered
// onto the η grid, keeping the lower envelope of the wheel and the upper of the rail. Returns
// the node count written to `nodes` (0 if the basin is too small to sample).
int buildSeparation(const ContactPointGeometry& c, Basin basin, const WheelLocus& L,
                    const WheelSurface& wheel, const RailSurface& rail,
                    const WheelsetContactGeometry::Options& o, ContactWorkspace& ws,
                    SeparationNode* nodes, double& origin) {
    const double cd = std::cos(c.contactAngle);
    const ContactFrame frame{c.lateral, c.vertical, cd, std::sin(c.contactAngle)};
    // Only wheel samples whose vertical separation can give a normal one below the limit.
    const double reach = (o.separationMax + 2.0 * o.separationStep) / std::max(cd, 0.2) + 0.5e-3;
    const double dMin = L.gap[basin.minimum];
    while (basin.low < basin.minimum && !(L.gap[basin.low] - dMin < reach)) ++basin.low;
    while (basin.high > basin.minimum && !(L.gap[basin.high] - dMin < reach)) --basin.high;
    FramedChords& w = ws.wheelChords;
    toFrame(frame, L.y.data() + basin.low, L.z.data() + basin.low, basin.high - basin.low + 1, w);
    const double* gap = L.gap.data() + basin.low;

    double etaLo = kInf, etaHi = -kInf, yLo = kInf, yHi = -kInf;
    for (int i = 0; i <= basin.high - basin.low; ++i) {
        if (!(gap[i] < kInf)) continue;
        etaLo = std::min(etaLo, w.eta[i]);
        etaHi = std::max(etaHi, w.eta[i]);
        yLo = std::min(yLo, L.y[basin.low + i]);
        yHi = std::max(yHi, L.y[basin.low + i]);
    }
    const double step = o.separationStep, inverseStep = 1.0 / step;
    const int half = o.separationMaxNodes / 2;
    const int k0 = std::max(-half, ceilInt(etaLo * inverseStep));
    const int k1 = std::min(half, floorInt(etaHi * inverseStep));
    if (k1 - k0 < 2) return 0;
    const int count = k1 - k0 + 1;
    ws.nodeWheel.assign(count, kInf);
    ws.nodeRail.assign(count, -kInf);
    // Read only where the envelopes were written.
    for (auto* a : {&ws.nodeRadius, &ws.nodeWheelArc, &ws.nodeRailArc}) atLeast(count, *a);
    // The grid nodes on chord i of `ch`, each with the chord's ζ and its fraction there.
    auto raster = [&](const FramedChords& ch, int i, auto&& keep) {
        const double ea = ch.eta[i], eb = ch.eta[i + 1], za = ch.zeta[i], zb = ch.zeta[i + 1];
        const double lo = std::min(ea, eb), hi = std::max(ea, eb);
        const int a = std::max(k0, ceilInt(lo * inverseStep));
        const int b = std::min(k1, floorInt(hi * inverseStep));
        const double perEta = hi > lo ? ch.perEta[i] : 0.0;
        for (int k = a; k <= b; ++k) {
            const double f = (k * step - ea) * perEta;
            keep(k - k0, lerp(za, zb, f), f);
        }
    };
    const auto& samples = wheel.samples();
    const auto& arcs = wheel.arcs();
    for (int i = 0; i < basin.high - basin.low; ++i) {
        if (!(gap[i] < kInf && gap[i + 1] < kInf)) continue;
        const int m = basin.low + i;
        raster(w, i, [&](int k, double zeta, double f) {
            if (zeta < ws.nodeWheel[k]) {
                ws.nodeWheel[k] = zeta;
                ws.nodeRadius[k] = lerp(samples[m].radius, samples[m + 1].radius, f);
                ws.nodeWheelArc[k] = lerp(arcs[m], arcs[m + 1], f);
            }
        });
    }
    // Rail samples (uniform in arc, every other one: 0.1 mm chords deviate from the R13 gauge
    // corner by 0.1 µm) between the arcs under the wheel window, with margin for the turn of
    // the rail surface away from the contact tangent.
    const auto& rs = rail.samples();
    constexpr int stride = 2;
    const double pad = 2.0 * o.separationMax + 2.0 * step;
    double zr, sLo, sHi;
    if (!rail.surfaceAt(yLo - pad, zr, sLo)) sLo = 0.0;
    if (!rail.surfaceAt(yHi + pad, zr, sHi)) sHi = rail.profile().length();
    const double perArc = (rs.size() - 1) / rail.profile().length();
    const double margin = 1.5e-3;
    const int j0 = std::max(0, floorInt((std::min(sLo, sHi) - margin) * perArc));
    const int j1 = std::min(static_cast<int>(rs.size()) - 1, ceilInt((std::max(sLo, sHi) + margin) * perArc));
    const int points = (j1 - j0 + stride - 1) / stride + 1;  // j0, j0 + stride, ..., j1
    auto point = [&](int i) -> const RailSurface::Sample& { return rs[std::min(j0 + i * stride, j1)]; };
    for (auto* a : {&ws.railY, &ws.railZ}) atLeast(points, *a);
    for (int i = 0; i < points; ++i) {
        ws.railY[i] = point(i).y;
        ws.railZ[i] = point(i).z;
    }
    FramedChords& r = ws.railChords;
    toFrame(frame, ws.railY.data(), ws.railZ.data(), points, r);
    for (int i = 0; i + 1 < points; ++i)
        raster(r, i, [&](int k, double zeta, double f) {
            if (zeta > ws.nodeRail[k]) {
                ws.nodeRail[k] = zeta;
                ws.nodeRailArc[k] = lerp(point(i).s, point(i + 1).s, f);
            }
        });
    // Keep the run around the minimum where the separation stays below separationMax.
    for (int k = 0; k < count; ++k) {
        const bool both = ws.nodeWheel[k] < kInf && ws.nodeRail[k] > -kInf;
        ws.nodeWheel[k] = both ? ws.nodeWheel[k] - ws.nodeRail[k] : kInf;
    }
    const int best = lowest(ws.nodeWheel.data(), 0, count);
    if (best < 0) return 0;
    const double hMin = ws.nodeWheel[best];
    int lo = best, hi = best;
    while (lo > 0 && ws.nodeWheel[lo - 1] - hMin < o.separationMax) --lo;
    while (hi + 1 < count && ws.nodeWheel[hi + 1] - hMin < o.separationMax) ++hi;
    if (hi - lo < 1) return 0;
    for (int k = lo; k <= hi; ++k)
        nodes[k - lo] = {ws.nodeWheel[k] - hMin, ws.nodeRadius[k], ws.nodeWheelArc[k],
                         ws.nodeRailArc[k]};
    origin = (k0 + lo) * step;
    return hi - lo + 1;
}

// Geometry of the contact point at the bottom of a basin.
ContactPointGeometry pointGeometry(const WheelLocus& L, int minimum, const WheelSurface& wheel,
                                   const RailSurface& rail) {
    const RefinedMinimum m = refineMinimum(L, minimum);
    const auto& samples = wheel.samples();
    const int j = std::clamp(m.offset >= 0.0 ? minimum + 1 : minimum - 1, 0,
                             static_cast<int>(samples.size()) - 1);
    const double f = std::abs(m.offset);
    ContactPointGeometry g;
    g.gap = m.gap;
    g.lateral = m.lateral;
    double zr = 0.0, sr = 0.0;
    rail.surfaceAt(m.lateral, zr, sr);
    g.vertical = zr;
    g.railArc = sr;
    const Eigen::Vector2d rp = rail.profile().position(sr);
    g.railLateral = rp.x();
    g.railVertical = rp.y();
    const Eigen::Vector2d t = rail.tangent(sr);
    g.contactAngle = std::atan2(t.y(), t.x());
    // The arc runs towards the field side: on a convex crown the normal turns away from the
    // track centre along it.
    g.railAngleRate = -rail.profile().curvature(sr);
    g.wheelArc = lerp(wheel.arcs()[minimum], wheel.arcs()[j], f);
    const Eigen::Vector2d wp = wheel.profile().position(g.wheelArc);
    g.wheelLateral = wp.x();
    g.wheelVertical = wp.y();
    g.rollingRadius = wheel.mounting().radiusAtZero - wp.y();
    g.longitudinal = lerp(L.x[minimum], L.x[j], f);
    return g;
}

}  // namespace

SidePose sidePose(const WheelsetPose& p, Side side) {
    if (side == Side::Left) return {p.y, p.z, p.roll, p.yaw};
    return {-p.y, p.z, -p.roll, -p.yaw};
}

namespace {

// The wheel's orientation in the side frame, R = Rz(yaw)·Rx(roll), with what the locus needs.
struct LocusFrame {
    double r11, r12, r13, r21, r22, r23, r32, r33;
    double y, z;       // the wheelset centre
    double rhsScale;   // sψ cφ
    double rho;        // |(r11, r13)|
    double cb, sb;     // β = atan2(−sψ sφ, cψ)
};

// One locus point per sample in [first, last). Branch-free and on restrict parameters, so that
// it vectorises. The wheel point (r sinθ, a, −r cosθ) has its normal in the track cross-section
// when ty·(cψ sinθ − sψ sφ cosθ) = sψ cφ tz, i.e. θ = asin(q) − β; with no yaw θ = 0 for every
// sample, even a vertical one (ty = 0). Where the normal cannot turn into the cross-section,
// |q| ≥ 1 (or q is NaN): such a sample gets a finite point at q = 0 and no gap.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void locusPoints(
    const WheelSurface::Sample* __restrict w, std::size_t first, std::size_t last,
    const LocusFrame f, double* __restrict x, double* __restrict y, double* __restrict z,
    double* __restrict gap) {
    for (std::size_t i = first; i < last; ++i) {
        const double ratio = f.rhsScale * w[i].tz / (w[i].ty * f.rho);
        const double q0 = f.r21 == 0.0 ? 0.0 : ratio;  // r21 = sψ (a double test: it vectorises)
        const bool turns = std::abs(q0) < 1.0;
        const double q = turns ? q0 : 0.0, cq = std::sqrt(1.0 - q * q);
        const double st = q * f.cb - cq * f.sb, ct = cq * f.cb + q * f.sb;
        const double px = w[i].radius * st, py = w[i].axial, pz = -w[i].radius * ct;
        x[i] = f.r11 * px + f.r12 * py + f.r13 * pz;
        y[i] = f.y + f.r21 * px + f.r22 * py + f.r23 * pz;
        z[i] = f.z + f.r32 * py + f.r33 * pz;
        gap[i] = turns ? 0.0 : kInf;
    }
}

// locusPoints() at zero yaw, where every sample's normal lies in the cross-section (θ = 0): the
// same values without its division and square root, half its time (the zero-yaw row is half of
// a tangent track's contact table).
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void uprightLocusPoints(
    const WheelSurface::Sample* __restrict w, std::size_t first, std::size_t last,
    const LocusFrame f, double* __restrict x, double* __restrict y, double* __restrict z,
    double* __restrict gap) {
    for (std::size_t i = first; i < last; ++i) {
        const double py = w[i].axial, pz = -w[i].radius;
        x[i] = 0.0;
        y[i] = f.y + f.r22 * py + f.r23 * pz;
        z[i] = f.z + f.r32 * py + f.r33 * pz;
        gap[i] = 0.0;
    }
}

// The vertical gaps of the locus points: +inf where the rail has no surface under one, or where
// locusPoints found none (restrict and cloned for the gathers of AVX2 and AVX-512).
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void locusGaps(
    const RailSurface::HeightGrid grid, const double* __restrict heights, std::size_t first, std::size_t last,
    const double* __restrict y, const double* __restrict z, double* __restrict gap) {
    for (std::size_t i = first; i < last; ++i) {
        const double d = z[i] - grid.at(heights, y[i]);
        gap[i] = d == d ? gap[i] + d : kInf;
    }
}

}  // namespace

int computeLocus(const WheelSurface& wheel, const RailSurface& rail, const SidePose& p,
                 WheelLocus& L, std::size_t first, std::size_t last) {
    const std::size_t n = wheel.samples().size();
    if (L.gap.size() != n) {
        L.x.assign(n, 0.0);
        L.y.assign(n, 0.0);
        L.z.assign(n, 0.0);
        L.gap.assign(n, kInf);
    }
    const double cy = std::cos(p.yaw), sy = std::sin(p.yaw);
    const double cr = std::cos(p.roll), sr = std::sin(p.roll);
    const double rho = std::hypot(cy, sy * sr);
    const LocusFrame f{cy, -sy * cr, sy * sr, sy, cy * cr, -cy * sr, sr, cr, p.y, p.z, sy * cr, rho, cy / rho, -sy * sr / rho};
    (p.yaw == 0.0 ? uprightLocusPoints : locusPoints)(wheel.samples().data(), first, last, f, L.x.data(), L.y.data(),
                                                     L.z.data(), L.gap.data());
    locusGaps(rail.heightGrid(), rail.heights(), first, last, L.y.data(), L.z.data(), L.gap.data());
    return lowest(L.gap.data(), first, last);
}

RefinedMinimum refineMinimum(const WheelLocus& L, int i) {
    const int n = static_cast<int>(L.gap.size());
    const double d0 = L.gap[i];
    if (i == 0 || i + 1 >= n || !(L.gap[i - 1] < kInf) || !(L.gap[i + 1] < kInf))
        return {d0, 0.0, L.y[i]};
    const double dm = L.gap[i - 1], dp = L.gap[i + 1];
    const double curv = dm - 2.0 * d0 + dp;
    const double t = curv > 0.0 ? std::clamp(0.5 * (dm - dp) / curv, -1.0, 1.0) : 0.0;
    const double gap = d0 - 0.25 * (dm - dp) * t;
    const int j = t >= 0.0 ? i + 1 : i - 1;
    return {std::min(gap, d0), t, lerp(L.y[i], L.y[j], std::abs(t))};
}

void findContactPoints(const WheelSurface& wheel, const RailSurface& rail, const SidePose& pose,
                       const WheelsetContactGeometry::Options& o, ContactWorkspace& ws,
                       WheelLocus& L, SideContact& out, std::vector<SeparationNode>& storage,
                       std::size_t& used) {
    out.count = 0;
    if (computeLocus(wheel, rail, pose, L, 0, wheel.samples().size()) < 0) return;
    findBasins(L.gap, ws, o.candidateMergeBarrier);
    const int nb = static_cast<int>(ws.minima.size());
    double lowest = kInf;
    for (int j = 0; j < nb; ++j) lowest = std::min(lowest, L.gap[ws.minima[j]]);
    // The lowest basins within the gap limit, then in lateral order.
    std::array<int, kMaxContactPoints + 1> chosen;  // the lowest, kept sorted while filling
    int candidates = 0;
    for (int j = 0; j < nb; ++j) {
        if (L.gap[ws.minima[j]] - lowest > o.candidateGapLimit) continue;
        chosen[candidates++] = j;
        detail::insertionSort(chosen.begin(), chosen.begin() + candidates,
                              [&](int a, int b) { return L.gap[ws.minima[a]] < L.gap[ws.minima[b]]; });
        candidates = std::min(candidates, kMaxContactPoints);
    }
    detail::insertionSort(chosen.begin(), chosen.begin() + candidates, std::less<int>());

    for (int c = 0; c < candidates; ++c) {
        const Basin b = basinOf(L.gap, ws, chosen[c]);
        ContactPoint& p = out.points[out.count++];
        p.geometry = pointGeometry(L, b.minimum, wheel, rail);
        p.rail = &rail;
        p.separation.clear();
        p.separation.setStep(o.separationStep);
        // Storage is sized by WheelsetContactGeometry::prepare(); views keep pointers into it.
        double origin = 0.0;
        const int count = buildSeparation(p.geometry, b, L, wheel, rail, o, ws,
                                          storage.data() + used, origin);
        if (count >= 2) {
            p.separation.add({storage.data() + used, count, origin, 0.0, 1.0});
            used += count;
        }
    }
}

}  // namespace railwear::detail
