#include "railwear/contact/FastSim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ElementStations.h"
#include "railwear/contact/KalkerCoefficients.h"

namespace railwear {

namespace {

constexpr double tiny = 1e-150;

// Per-strip data of the march, in arrays over the strips so that one element step of all
// strips is a vectorisable loop.
struct Strips {
    double a[kMaxStrips];        // half-length
    double dx[kMaxStrips];       // element length
    double inverseDx[kMaxStrips];
    double dy[kMaxStrips];       // η − η_ref
    double xi[kMaxStrips];       // longitudinal creepage of the strip at x = 0
    double tx[kMaxStrips], ty[kMaxStrips];  // traction carried from the previous element
    // ∫ dx along the strip of τx, τy and x·τy − η'·τx; with elements, the dissipation and the
    // slipping elements
    double fx[kMaxStrips], fy[kMaxStrips], mz[kMaxStrips], power[kMaxStrips];
    double slips[kMaxStrips];
};

struct ElementOutputs {
    double* __restrict pressure;
    double* __restrict tractionX;
    double* __restrict tractionY;
    double* __restrict slipX;
    double* __restrict slipY;
    double* __restrict power;
};

struct MarchConstants {
    double scale, mu, inverseL1, ky, ks, eta, phi, speed;
};

// One element step of every strip side by side: no dependence between strips, so the loop
// vectorises (sqrt included, with -fno-math-errno). Traction lives at element centres
// (x/a = xf); the step into the first element is half an element long (or a whole one,
// MarchStart), the others a whole one, and the traction rate is taken at the middle of the step
// (x/a = xfStep). With Elements the step also finds every element's slip and dissipation and
// writes the distributions; without, it carries only what the forces need, which halves its
// square roots.
template <bool Elements>
[[gnu::always_inline]] inline void marchStep(int strips, double xf, double xfStep, double root, double stepFraction,
                                             const MarchConstants& m, Strips& __restrict s, ElementOutputs o, int row) {
    const double inverseStepFraction = 1.0 / stepFraction;
    for (int j = 0; j < strips; ++j) {
        const double h = stepFraction * s.dx[j];
        const double pn = m.scale * s.a[j] * root;
        const double bound = m.mu * pn;
        const double xs = s.a[j] * xfStep;
        const double gx = s.xi[j] * m.inverseL1 - m.ks * s.dy[j], gy = m.ky + m.ks * xs;
        const double prevX = s.tx[j], prevY = s.ty[j];
        const double trialX = prevX - gx * h, trialY = prevY - gy * h;
        const double trial = std::sqrt(trialX * trialX + trialY * trialY);
        const double trialGuarded = trial + tiny, gSquared = gx * gx + gy * gy + tiny;
        // One division for both 1/|trial| and 1/|g|² (the divider is the loop's bottleneck);
        // tiny = 1e-150 keeps their product clear of underflow. Both details cut alike, so
        // their forces are the same to the bit.
        const double inverseProduct = 1.0 / (trialGuarded * gSquared);
        const double inverseTrial = inverseProduct * gSquared;
        const double kept = std::min(trial, bound);
        const double cut = kept * inverseTrial;  // 1 in adhesion
        const double newX = trialX * cut, newY = trialY * cut;
        s.tx[j] = newX;
        s.ty[j] = newY;
        const double x = s.a[j] * xf;
        s.fx[j] += newX * s.dx[j];
        s.fy[j] += newY * s.dx[j];
        s.mz[j] += (x * newY - s.dy[j] * newX) * s.dx[j];
        if constexpr (Elements) {
            const double wx = s.xi[j] - m.phi * s.dy[j], wy = m.eta + m.phi * xs;
            // Flexibility |w|/|g| times V: the rate at which excess traction becomes slip.
            const double rate =
                m.speed * std::sqrt((wx * wx + wy * wy) * gSquared) * inverseProduct * trialGuarded;
            const double slip = rate * (trial - kept) * s.inverseDx[j] * inverseStepFraction;
            // Dissipation of the step: the work of the traction on the rigid slip, less the
            // elastic energy the material carries on ((L/2)|τ|² per unit area at speed V):
            // zero in adhesion.
            const double work = -0.5 * m.speed * ((prevX + newX) * wx + (prevY + newY) * wy) * h;
            const double stored = 0.5 * rate * (prevX * prevX + prevY * prevY - newX * newX - newY * newY);
            const double dissipated = std::max(0.0, work + stored);  // per unit strip width
            s.power[j] += dissipated;
            s.slips[j] += slip > 0.0 ? 1.0 : 0.0;
            o.pressure[row + j] = pn;
            o.tractionX[row + j] = newX;
            o.tractionY[row + j] = newY;
            o.slipX[row + j] = -slip * inverseTrial * trialX;
            o.slipY[row + j] = -slip * inverseTrial * trialY;
            o.power[row + j] = dissipated * s.inverseDx[j];
        }
    }
}

// The whole march, element row by element row, in one function so that the out-of-order core
// overlaps a row's divisions with the next row's (the rows are a dependence chain through the
// carried traction, the strips of a row are not). The step into the first element starts at
// the leading edge, or one whole element before its centre (MarchStart); either way the traction
// rate is taken at its middle.
template <bool Elements>
[[gnu::always_inline]] inline void marchRows(int strips, const detail::ElementStations& stations, double firstStep,
                                             const MarchConstants& m, Strips& __restrict s, ElementOutputs o) {
    const int nx = stations.count;
    marchStep<Elements>(strips, stations.xf[0], 1.0 - (1.0 - firstStep) / nx, stations.root[0], firstStep, m, s, o, 0);
    for (int k = 1; k < nx; ++k)
        marchStep<Elements>(strips, stations.xf[k], 1.0 - 2.0 * k / nx, stations.root[k], 1.0, m, s, o, k * strips);
}

// The two details as functions of their own, cloned for AVX-512 (x86-64-v4) and AVX2 with
// run-time dispatch where the machine has them (on an EPYC with AVX-512, AVX-512 took the full
// march from 2.2 to 1.5 µs per 20 × 20 patch).
#define RAILWEAR_MARCH_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
RAILWEAR_MARCH_CLONES void marchElements(int strips, const detail::ElementStations& stations, double firstStep,
                                         const MarchConstants& m, Strips& __restrict s, ElementOutputs o) {
    marchRows<true>(strips, stations, firstStep, m, s, o);
}
RAILWEAR_MARCH_CLONES void marchForces(int strips, const detail::ElementStations& stations, double firstStep,
                                       const MarchConstants& m, Strips& __restrict s, ElementOutputs o) {
    marchRows<false>(strips, stations, firstStep, m, s, o);
}
#undef RAILWEAR_MARCH_CLONES

// The last half element, to the trailing edge where the pressure vanishes: the traction runs on
// (cut to the bound at the half element's middle) and is then released at the edge,
// dissipating the elastic energy it stored, booked to the last element. Returns the patch's
// slip estimate of the dissipation (the strips' and these releases) [W].
double releaseAtTrailingEdge(ContactPatch& p, const Strips& st, const MarchConstants& m) {
    const int nx = p.elementsPerStrip, last = (nx - 1) * p.stride;
    const double quarter = std::sqrt(1.0 - (1.0 - 0.5 / nx) * (1.0 - 0.5 / nx));  // √(1 − (x/a)²)
    double dissipation = 0.0;
    for (int j = 0; j < p.strips; ++j) {
        if (st.a[j] <= 0.0) continue;
        const double x = -st.a[j] + 0.25 * st.dx[j], h = 0.5 * st.dx[j];
        const double gx = st.xi[j] * m.inverseL1 - m.ks * st.dy[j], gy = m.ky + m.ks * x;
        const double wx = st.xi[j] - m.phi * st.dy[j], wy = m.eta + m.phi * x;
        const double rate = m.speed * std::sqrt((wx * wx + wy * wy) / (gx * gx + gy * gy + tiny));
        const double tx = st.tx[j], ty = st.ty[j];
        const double ex = tx - gx * h, ey = ty - gy * h;
        const double bound = m.mu * m.scale * st.a[j] * quarter;
        const double cut = std::min(1.0, bound / (std::sqrt(ex * ex + ey * ey) + tiny));
        const double work = -0.5 * m.speed * ((tx + cut * ex) * wx + (ty + cut * ey) * wy) * h;
        const double released = std::max(0.0, work + 0.5 * rate * (tx * tx + ty * ty));
        p.powerDensity[last + j] += released * st.inverseDx[j];
        dissipation += (st.power[j] + released) * p.stripWidth;
    }
    return dissipation;
}

}  // namespace

FastSim::FastSim(const ElasticMaterial& material, FlexibilityModel model, MarchStart start)
    : material_(material), model_(model), start_(start) {}

FastSim::Flexibilities FastSim::flexibilities(const ContactPatch& p, const Creepages& c,
                                              double mu) const {
    const double a = p.equivalentA, b = p.equivalentB, g = material_.shearModulus();
    const CreepCoefficients k = kalkerCoefficients(a / b, material_.poissonRatio);
    Flexibilities f{8.0 * a / (3.0 * k.c11 * g), 8.0 * a / (3.0 * k.c22 * g),
                    std::numbers::pi * a * std::sqrt(a / b) / (4.0 * k.c23 * g)};
    if (model_ == FlexibilityModel::Single) {
        // One elastic law for all creepages (Kalker 1982), weighted by them; c = √(ab).
        const double cc = std::sqrt(a * b);
        const double norm = std::sqrt(c.xi * c.xi + c.eta * c.eta + cc * cc * c.phi * c.phi);
        if (norm > 0.0) {
            const double l = (f.l1 * std::abs(c.xi) + f.l2 * std::abs(c.eta) +
                              f.l3 * cc * std::abs(c.phi)) / norm;
            f = {l, l, l};
        }
    } else if (model_ == FlexibilityModel::ContactBlend) {
        // CONTACT (m_hertz.f90, simpflex): blend towards one combined flexibility as the
        // creepage approaches three times the one that saturates the linear theory.
        const double cc = std::sqrt(a * b), fn = mu * p.normalForce;
        const double chXi = fn / (cc * cc * g * k.c11), chEta = fn / (cc * cc * g * k.c22),
                     chPhi = fn / (cc * cc * cc * g * k.c23);
        const double f3 = 8.0 * a / 3.0, f4 = std::numbers::pi * a * a / 4.0;
        const double sp = c.phi * f4 / f3;
        const double cross = (c.xi * c.xi + c.eta * c.eta + sp * sp) /
                             (c.xi * c.xi / f.l1 + c.eta * c.eta / f.l2 + sp * sp / f.l3);
        // CONTACT adds spin to the creepages in 1/mm: keep its weighting.
        const double phiMm = 1e-3 * c.phi, chPhiMm = 1e-3 * chPhi;
        const double size = std::sqrt((c.xi * c.xi + c.eta * c.eta + phiMm * phiMm) /
                                      (chXi * chXi + chEta * chEta + chPhiMm * chPhiMm));
        const double w = std::clamp(size / 3.0, 0.0, 1.0);
        if (std::isfinite(cross)) {
            f.l1 = (1.0 - w) * f.l1 + w * cross;
            f.l2 = (1.0 - w) * f.l2 + w * cross;
            f.l3 = (1.0 - w) * f.l3 + w * cross;
        }
    }
    return f;
}

void FastSim::solve(ContactPatch& p, const Creepages& c, double mu, double speed, PatchDetail detail) const {
    p.xi = c.xi;
    p.eta = c.eta;
    p.phi = c.phi;
    p.friction = mu;
    p.speed = speed;
    const Flexibilities f = flexibilities(p, c, mu);
    const int ns = p.stride, nx = p.elementsPerStrip;

    const detail::ElementStations& stations = detail::elementStations(nx);
    alignas(64) Strips st;
    for (int j = 0; j < ns; ++j) {
        st.a[j] = p.stripHalfLength[j];
        st.dx[j] = 2.0 * st.a[j] / nx;
        st.inverseDx[j] = st.dx[j] > 0.0 ? 1.0 / st.dx[j] : 0.0;
        st.dy[j] = p.stripEta[j] - p.referenceEta;
        st.xi[j] = c.xi + p.stripCreepOffset[j];
        st.tx[j] = st.ty[j] = st.fx[j] = st.fy[j] = st.mz[j] = st.power[j] = 0.0;
        st.slips[j] = 0.0;
    }
    ElementOutputs out{p.pressure.data(), p.tractionX.data(), p.tractionEta.data(),
                       p.slipX.data(), p.slipEta.data(), p.powerDensity.data()};
    const MarchConstants mc{p.pressureScale, mu, 1.0 / f.l1, c.eta / f.l2, c.phi / f.l3, c.eta, c.phi, speed};
    const bool elements = detail == PatchDetail::Elements;
    const auto march = elements ? marchElements : marchForces;
    march(ns, stations, start_ == MarchStart::LeadingEdge ? 0.5 : 1.0, mc, st, out);

    double fx = 0.0, fy = 0.0, mz = 0.0, rigidWork = 0.0;
    for (int j = 0; j < p.strips; ++j) {
        fx += st.fx[j] * p.stripWidth;
        fy += st.fy[j] * p.stripWidth;
        mz += st.mz[j] * p.stripWidth;
        // The work of the tractions on the rigid slip, in the forces' own quadrature (the
        // strip's ξ with its conformal offset): Σ work = −V·(ξ·Fx + η·Fη + φ·Mz).
        rigidWork -= speed * (st.xi[j] * st.fx[j] + c.eta * st.fy[j] + c.phi * st.mz[j]) * p.stripWidth;
    }
    p.forceX = fx;
    p.forceEta = fy;
    p.spinMoment = mz;
    // In steady rolling all that work is dissipated (the traction vanishes at the trailing
    // edge, so no elastic energy leaves the patch): exactly the power the creep forces take
    // from the bodies.
    p.frictionalPower = std::max(0.0, rigidWork);
    p.slipPower = 0.0;
    p.slipElements = 0;
    if (!elements) return;
    int slipping = 0;
    for (int j = 0; j < p.strips; ++j) slipping += static_cast<int>(st.slips[j]);
    p.slipElements = slipping;
    p.slipPower = releaseAtTrailingEdge(p, st, mc);
    normalisePower(p);
}

void FastSim::normalisePower(ContactPatch& p) {
    // The element densities keep the distribution of the slip estimate and take the balance's
    // total.
    const double scale = p.slipPower > 0.0 ? p.frictionalPower / p.slipPower : 0.0;
    for (int k = 0; k < p.elementsPerStrip; ++k)
        for (int j = 0; j < p.strips; ++j) p.powerDensity[p.index(j, k)] *= scale;
}

}  // namespace railwear
