// Contact mechanics against references nobody here wrote: Kalker's creepage coefficients and
// linear theory, Hertz, Carter's 2D creep curve, the frictional power balance, and Hertz as
// the limit of Kik-Piotrowski.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "railwear/contact/EllipticIntegrals.h"
#include "railwear/contact/FastSim.h"
#include "railwear/contact/HertzContact.h"
#include "railwear/contact/KalkerCoefficients.h"
#include "railwear/contact/KikPiotrowski.h"
#include "railwear/contact/RailSurface.h"
#include "railwear/contact/WheelsetContactGeometry.h"

using namespace railwear;
constexpr double pi = std::numbers::pi;

namespace {

ElasticMaterial steel(double nu = 0.28) {
    ElasticMaterial m;
    m.poissonRatio = nu;
    m.youngsModulus = 2.0 * 82e9 * (1.0 + nu);  // G = 82 GPa
    return m;
}

ContactPatch hertzPatch(double a, double b, double n = 1e4, int strips = 20, int elements = 20) {
    ContactPatch p;
    makeHertzPatch(a, b, n, 3.0 * n / (2.0 * pi * a * b), strips, elements, p);
    return p;
}

}  // namespace

TEST(KalkerCoefficients, TableValuesAndNuInterpolation) {
    // Kalker 1990 Table E.3 at ν = 0.25, including the row some copies misprint (1.15).
    const CreepCoefficients c = kalkerCoefficients(0.8, 0.25);
    EXPECT_NEAR(c.c11, 3.91, 1e-9);
    EXPECT_NEAR(c.c22, 3.41, 1e-9);
    EXPECT_NEAR(c.c23, 1.25, 1e-9);
    EXPECT_NEAR(kalkerCoefficients(1.0, 0.25).c11, 4.12, 1e-9);
    EXPECT_NEAR(kalkerCoefficients(1.0 / 0.3, 0.25).c22, 6.40, 1e-9);
    // ν = 0.28 by quadratic interpolation of 1/C (values of the shared reference table).
    const std::vector<std::array<double, 4>> at28{{0.5, 3.734, 3.026, 0.943},
                                                  {1.0, 4.226, 3.705, 1.488},
                                                  {2.0, 5.204, 4.971, 2.657},
                                                  {10.0, 11.832, 13.112, 14.945}};
    for (const auto& r : at28) {
        const CreepCoefficients k = kalkerCoefficients(r[0], 0.28);
        EXPECT_NEAR(k.c11, r[1], 1.5e-3) << "a/b = " << r[0];
        EXPECT_NEAR(k.c22, r[2], 1.5e-3) << "a/b = " << r[0];
        EXPECT_NEAR(k.c23, r[3], 1.5e-3) << "a/b = " << r[0];
    }
    // Linear in g between table rows, and continuous into the slender asymptotes.
    EXPECT_NEAR(kalkerCoefficients(0.35, 0.25).c11, 0.5 * (3.44 + 3.53), 1e-9);
    const CreepCoefficients edge = kalkerCoefficients(0.1, 0.25), below = kalkerCoefficients(0.0999, 0.25);
    EXPECT_NEAR(below.c11, edge.c11, 0.02 * edge.c11);
    EXPECT_NEAR(below.c22, edge.c22, 0.03 * edge.c22);
}

TEST(EllipticIntegrals, KnownValues) {
    const auto zero = completeEllipticIntegrals(0.0);
    EXPECT_NEAR(zero.k, pi / 2, 1e-15);
    EXPECT_NEAR(zero.e, pi / 2, 1e-15);
    const auto half = completeEllipticIntegrals(std::sqrt(0.5));  // K(1/√2), E(1/√2)
    EXPECT_NEAR(half.k, 1.8540746773013719, 1e-14);
    EXPECT_NEAR(half.e, 1.3506438810476755, 1e-14);
}

TEST(Hertz, CircularCaseOfTheContactReference) {
    // CONTACT's Hertzian creep-curve case: A = B = 0.0005145 /mm, FN = 10 kN, G = 82 GPa,
    // ν = 0.28 → a = b = 4.0 mm, approach 0.01646 mm, p_max = 298.3 MPa.
    const HertzSolution s = hertzFromForce(0.5145, 0.5145, 1e4, steel());
    EXPECT_NEAR(s.a, 4.0e-3, 0.005e-3);
    EXPECT_NEAR(s.b, 4.0e-3, 0.005e-3);
    EXPECT_NEAR(s.approach, 0.01646e-3, 0.00005e-3);
    EXPECT_NEAR(s.maxPressure, 298.3e6, 0.3e6);
    const HertzSolution back = hertzFromApproach(0.5145, 0.5145, s.approach, steel());
    EXPECT_NEAR(back.normalForce, 1e4, 1e-6 * 1e4);
}

TEST(Hertz, EllipticPressureGivesTheRightSurfaceDisplacement) {
    // Independent check: the Boussinesq displacement of the Hertz pressure must be δ at the
    // centre and δ − A·x² − B·y² inside the ellipse (integrated in polar coordinates around
    // the point, where the 1/r kernel cancels the area element).
    const double A = 1.0 / (2.0 * 0.46), B = 1.0 / (2.0 * 0.08);
    const ElasticMaterial m = steel();
    const HertzSolution s = hertzFromForce(A, B, 5e4, m);
    ASSERT_GT(s.a, s.b);  // longer in the direction of the smaller curvature
    auto displacement = [&](double x0, double y0) {
        const int nt = 720, nr = 400;
        double sum = 0.0;
        for (int i = 0; i < nt; ++i) {
            const double t = 2.0 * pi * (i + 0.5) / nt, c = std::cos(t), sn = std::sin(t);
            // distance from (x0, y0) to the ellipse boundary along direction t
            const double qa = c * c / (s.a * s.a) + sn * sn / (s.b * s.b);
            const double qb = 2.0 * (x0 * c / (s.a * s.a) + y0 * sn / (s.b * s.b));
            const double qc = x0 * x0 / (s.a * s.a) + y0 * y0 / (s.b * s.b) - 1.0;
            const double rho = (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
            for (int k = 0; k < nr; ++k) {
                const double r = rho * (1.0 - std::cos(pi * (k + 0.5) / nr)) / 2.0;  // clustered at the edge
                const double w = rho * pi / (2.0 * nr) * std::sin(pi * (k + 0.5) / nr);
                const double x = x0 + r * c, y = y0 + r * sn;
                const double q = 1.0 - x * x / (s.a * s.a) - y * y / (s.b * s.b);
                sum += s.maxPressure * std::sqrt(std::max(0.0, q)) * w;
            }
        }
        return sum * (2.0 * pi / nt) / (pi * m.contactModulus());
    };
    EXPECT_NEAR(displacement(0.0, 0.0), s.approach, 2e-3 * s.approach);
    const double x = 0.5 * s.a, y = 0.3 * s.b;
    EXPECT_NEAR(displacement(x, y), s.approach - A * x * x - B * y * y, 2e-3 * s.approach);
}

TEST(FastSim, CONTACTsMarchStartAddsOneElementOfDisplacementPerStrip) {
    // In full adhesion a strip's traction grows linearly from where the march starts,
    // τ = (ξ/L1)(x0 − x): from the leading edge x0 = a the strip carries ∫(a − x) dx = 2a²; from
    // half an element ahead (CONTACT's grid) 2a² + a·Δx = 2a²(1 + 1/n). The element quadrature is
    // exact for a linear traction, so the forces differ by exactly 1 + 1/n.
    const FastSim fromEdge(steel()), contactsStart(steel(), FlexibilityModel::Kalker,
                                                   MarchStart::WholeFirstElement);
    ContactPatch p = hertzPatch(5e-3, 3e-3);
    fromEdge.solve(p, {1e-7, 0.0, 0.0}, 0.3, 10.0);
    const double edge = p.forceX;
    contactsStart.solve(p, {1e-7, 0.0, 0.0}, 0.3, 10.0);
    EXPECT_EQ(p.slipElements, 0);
    EXPECT_NEAR(p.forceX / edge, 1.0 + 1.0 / p.elementsPerStrip, 1e-9);
}

TEST(FastSim, KalkerLinearTheoryAtSmallCreepage) {
    const ElasticMaterial m = steel();
    const FastSim fastsim(m);
    const double g = m.shearModulus();
    for (double ratio : {0.3, 1.0, 3.0}) {
        const double a = 4e-3 * std::sqrt(ratio), b = 4e-3 / std::sqrt(ratio);
        ContactPatch p = hertzPatch(a, b);
        const CreepCoefficients c = kalkerCoefficients(ratio, m.poissonRatio);
        fastsim.solve(p, {1e-5, 0.0, 0.0}, 0.3, 10.0);
        EXPECT_NEAR(p.forceX, -g * a * b * c.c11 * 1e-5, 0.01 * g * a * b * c.c11 * 1e-5) << ratio;
        fastsim.solve(p, {0.0, 1e-5, 0.0}, 0.3, 10.0);
        EXPECT_NEAR(p.forceEta, -g * a * b * c.c22 * 1e-5, 0.01 * g * a * b * c.c22 * 1e-5) << ratio;
        const double phi = 1e-5 / std::sqrt(a * b);
        const double spin = -g * std::pow(a * b, 1.5) * c.c23 * phi;  // lateral force from spin
        fastsim.solve(p, {0.0, 0.0, phi}, 0.3, 10.0);
        EXPECT_NEAR(p.forceEta, spin, 0.01 * std::abs(spin)) << ratio;
        EXPECT_EQ(p.slipElements, 0) << "all adhesion at small creepage";
    }
}

TEST(FastSim, SaturatesAtCoulombFriction) {
    const FastSim fastsim(steel());
    ContactPatch p = hertzPatch(5e-3, 3e-3, 8e4);
    for (const Creepages c : {Creepages{0.1, 0.0, 0.0}, Creepages{0.0, -0.15, 0.0},
                              Creepages{0.08, 0.08, 0.0}}) {
        fastsim.solve(p, c, 0.35, 20.0);
        EXPECT_NEAR(std::hypot(p.forceX, p.forceEta), 0.35 * 8e4, 0.005 * 0.35 * 8e4);
        // The force opposes the slip of the wheel.
        EXPECT_LT(p.forceX * c.xi + p.forceEta * c.eta, 0.0);
    }
}

TEST(FastSim, LongStripFollowsCartersCurve) {
    // A slender patch (a/b = 0.1) rolls almost in 2D. Carter: F/μN = 1 − (1 − ξ/ξc)² below
    // saturation, ξc set by the initial slope (linear theory) as 2μN/(C11·G·a·b). FASTSIM
    // with the elliptic traction bound saturates more slowly than the exact theory: 7.3 % below
    // Carter at ξ = ξc, closer elsewhere; the tolerance is 8 %.
    const ElasticMaterial m = steel();
    const FastSim fastsim(m);
    const double a = 1e-3, b = 10e-3, n = 2e4, mu = 0.3;
    ContactPatch p = hertzPatch(a, b, n, 40, 40);
    const double c11 = kalkerCoefficients(a / b, m.poissonRatio).c11;
    const double xic = 2.0 * mu * n / (c11 * m.shearModulus() * a * b);
    for (double f : {0.1, 0.25, 0.5, 0.75, 1.0, 1.5}) {
        fastsim.solve(p, {f * xic, 0.0, 0.0}, mu, 10.0);
        const double carter = f >= 1.0 ? 1.0 : 1.0 - (1.0 - f) * (1.0 - f);
        EXPECT_NEAR(-p.forceX / (mu * n), carter, f <= 0.5 ? 0.03 : 0.08) << "ξ/ξc = " << f;
    }
}

TEST(FastSim, FrictionalPowerEqualsCreepPower) {
    // Σ τ·s dA = V·(Fx ξ + Fy η + Mz φ), steady rolling (forces on the wheel, which oppose).
    // Exact for one flexibility; with Kalker's three it holds for each creepage alone. The
    // discretisation error of the slip estimate is 1.1 % at 20 × 20 elements with spin, 0.4 %
    // at 32 × 32; the element densities are then scaled to the balance itself.
    const FastSim kalker(steel()), single(steel(), FlexibilityModel::Single);
    ContactPatch p = hertzPatch(6e-3, 4e-3, 6e4, 32, 32);
    const double v = 25.0;
    struct Case {
        Creepages c;
        const FastSim* model;
    };
    for (const Case k : {Case{{2e-4, 0.0, 0.0}, &kalker}, Case{{1e-3, 0.0, 0.0}, &kalker},
                         Case{{0.0, 6e-4, 0.0}, &kalker}, Case{{5e-4, -8e-4, 0.0}, &kalker},
                         Case{{0.0, 0.0, 0.3}, &kalker}, Case{{0.01, 0.0, 0.0}, &kalker},
                         Case{{4e-4, 6e-4, -0.5}, &single}, Case{{2e-3, -1e-3, 1.5}, &single}}) {
        const Creepages& c = k.c;
        k.model->solve(p, c, 0.3, v);
        const double creepPower = -v * (p.forceX * c.xi + p.forceEta * c.eta + p.spinMoment * c.phi);
        EXPECT_NEAR(p.slipPower, creepPower, 0.01 * creepPower)
            << "ξ=" << c.xi << " η=" << c.eta << " φ=" << c.phi;
        EXPECT_NEAR(p.frictionalPower, creepPower, 1e-9 * creepPower);
        double sum = 0.0;  // the element power densities are what the patch totals
        for (int j = 0; j < p.strips; ++j)
            for (int k = 0; k < p.elementsPerStrip; ++k)
                sum += p.powerDensity[p.index(j, k)] * p.elementArea(j);
        EXPECT_NEAR(sum, p.frictionalPower, 1e-9 * p.frictionalPower);
    }
}

TEST(FastSim, ForcesOnlyGivesTheFullSolutionsForcesToTheBit) {
    // A force evaluation of the dynamics skips the element distributions (PatchDetail::Forces);
    // its forces, moment and frictional power must be those of the full solution, in adhesion,
    // partial slip with spin and full slip.
    const FastSim fastsim(steel());
    for (const Creepages c : {Creepages{1e-4, -5e-5, 0.0}, Creepages{4e-4, 6e-4, -0.5}, Creepages{0.02, -0.01, 1.5}}) {
        ContactPatch full = hertzPatch(6e-3, 4e-3, 6e4), forces = full;
        std::fill(forces.tractionX.begin(), forces.tractionX.end(), -1.0);
        fastsim.solve(full, c, 0.3, 25.0);
        fastsim.solve(forces, c, 0.3, 25.0, PatchDetail::Forces);
        EXPECT_EQ(forces.forceX, full.forceX);
        EXPECT_EQ(forces.forceEta, full.forceEta);
        EXPECT_EQ(forces.spinMoment, full.spinMoment);
        EXPECT_EQ(forces.frictionalPower, full.frictionalPower);
        EXPECT_GT(full.frictionalPower, 0.0);
        EXPECT_EQ(forces.slipElements, 0);
        EXPECT_EQ(forces.tractionX[0], -1.0);  // the distributions are left alone
    }
}

TEST(KikPiotrowski, ApproachesHertzForAnEllipticGeometry) {
    // A cylindrical wheel (r = 0.46 m) on a rail crown of R = 0.3 m: Hertzian geometry with
    // A = 1/(2·0.46), B = 1/(2·0.3) per metre. KP's patch area and normal force stay within
    // 10 % of Hertz at the same approach.
    std::vector<Eigen::Vector2d> flat, crown;
    for (double y = -0.070; y <= 0.0600001; y += 0.5e-3) flat.emplace_back(y, 0.0);
    for (int i = 0; i <= 1200; ++i) {
        const double t = -0.12 + 0.24 * i / 1200;
        crown.emplace_back(0.3 * std::sin(t), -0.3 + 0.3 * std::cos(t));
    }
    Profile wheel(ProfileKind::Wheel, flat, "cylinder");
    wheel.setFlangeBack(-0.070);
    const Profile rail(ProfileKind::Rail, crown, "crown");
    const WheelsetContactGeometry g(wheel, wheel, rail, rail, {1.360, 0.070, 0.46}, {1.5, 0.0, 0.0});
    ContactWorkspace ws;
    WheelsetContact c;
    const ElasticMaterial m = steel();
    const KikPiotrowski kp(m, {});
    KikPiotrowskiParameters calibrated;
    calibrated.scaling = KikPiotrowskiParameters::Scaling::HertzCalibrated;
    const KikPiotrowski kpHertz(m, calibrated);
    for (double approach : {20e-6, 60e-6, 120e-6}) {
        WheelsetPose pose = g.solveRigid(0.0, 0.0, 0.0, ws);
        pose.z -= approach;
        g.evaluate(pose, c, ws);
        const ContactPoint& point = c.sides[0].points[0];
        ContactPatch patch;
        ASSERT_TRUE(kp.solve(point, {-point.geometry.gap, 0.0}, 0.0, patch));
        const HertzSolution h = hertzFromApproach(1.0 / 0.92, 1.0 / 0.6, approach, m);
        std::printf("approach %3.0f um: KP (constant eps) N/N_Hertz %.4f, area/area_Hertz %.4f\n", 1e6 * approach,
                    patch.normalForce / h.normalForce, patch.area / (pi * h.a * h.b));
        EXPECT_NEAR(patch.approach, approach, 1e-3 * approach);
        EXPECT_NEAR(patch.normalForce, h.normalForce, 0.10 * h.normalForce) << approach;
        // With ε = 0.55 the KP patch of a circular Hertzian contact has 2ε = 1.10 times Hertz's
        // area by construction; for this ellipse it is 1.106.
        EXPECT_NEAR(patch.area, 1.10 * pi * h.a * h.b, 0.02 * pi * h.a * h.b) << approach;
        EXPECT_NEAR(patch.length / patch.width, h.a / h.b, 0.15 * h.a / h.b) << approach;
        // The discrete pressures carry exactly the normal force.
        double sum = 0.0;
        for (int j = 0; j < patch.strips; ++j) {
            const double a = patch.stripHalfLength[j];
            for (int k = 0; k < patch.elementsPerStrip; ++k) {
                const double x = patch.elementX(j, k);
                sum += patch.pressureScale * std::sqrt(std::max(0.0, a * a - x * x)) * patch.elementArea(j);
            }
        }
        EXPECT_NEAR(sum, patch.normalForce, 1e-9 * patch.normalForce);
        // Hertz-calibrated interpenetration reproduces Hertz's patch and force.
        ContactPatch exact;
        ASSERT_TRUE(kpHertz.solve(point, {-point.geometry.gap, 0.0}, 0.0, exact));
        EXPECT_NEAR(exact.normalForce, h.normalForce, 0.02 * h.normalForce) << approach;
        EXPECT_NEAR(exact.area, pi * h.a * h.b, 0.02 * pi * h.a * h.b) << approach;
        EXPECT_NEAR(exact.maxPressure, h.maxPressure, 0.02 * h.maxPressure) << approach;
    }
}

namespace {

// A contact point on a rail face at `angle`, `radius` below the axle, whose separation function
// h(η) over |η| ≤ half is sampled every 2 µm as a contact search would.
template <class Separation>
ContactPoint sampledPoint(double radius, double angle, double half, std::vector<SeparationNode>& nodes, Separation h) {
    const double step = 2e-6;
    const int n = static_cast<int>(2.0 * half / step) + 1;
    nodes.resize(n);
    for (int k = 0; k < n; ++k) {
        const double eta = -half + k * step, hk = h(eta);
        nodes[k] = {hk, radius - (eta * std::sin(angle) + hk * std::cos(angle)), eta, eta};
    }
    ContactPoint p;
    p.geometry.contactAngle = angle;
    p.geometry.rollingRadius = radius;
    p.separation.setStep(step);
    p.separation.add({nodes.data(), n, -half, 0.0, 1.0});
    return p;
}

// A wheel whose flank is a torus, its cross-section a circle of radius rho, pressed by
// `approach` against a rail face whose normal stands at `angle` from the vertical, flat or
// convex on a circle of radius railRho; the contact point lies `radius` below the axle.
struct TorusOnFace {
    double radius, rho, angle, approach, railRho = 0.0;

    double railDrop(double eta) const { return railRho > 0.0 ? railRho - std::sqrt(railRho * railRho - eta * eta) : 0.0; }

    ContactPoint point(std::vector<SeparationNode>& nodes) const {
        ContactPoint p = sampledPoint(radius, angle, 0.9 * std::min(rho, railRho > 0.0 ? railRho : rho), nodes, [&](double eta) {
            return rho - std::sqrt(rho * rho - eta * eta);
        });
        for (SeparationNode& n : nodes) n.h += railDrop(n.railArc);
        if (railRho > 0.0) p.geometry.railAngleRate = -1.0 / railRho;  // a convex rail turns away
        return p;
    }

    // The torus's own overlap with the face at (x, η): the section turned by x about the axle
    // is every point lifted by R − √(R² − x²) (R its distance from the axle), straight up.
    double overlap(double x, double eta) const {
        const double s = std::sin(angle), c = std::cos(angle);
        auto at = [&](double theta, double& zeta) {
            const double es = rho * std::sin(theta), zs = rho * (1.0 - std::cos(theta));
            const double r = radius - (es * s + zs * c), u = r - std::sqrt(r * r - x * x);
            zeta = zs + u * c;
            return es + u * s;
        };
        double lo = -1.5, hi = 1.5, zeta = 0.0;  // the section angle that lands at η
        for (int i = 0; i < 100; ++i) {
            const double mid = 0.5 * (lo + hi);
            (at(mid, zeta) < eta ? lo : hi) = mid;
        }
        at(0.5 * (lo + hi), zeta);
        return approach - zeta - railDrop(eta);
    }

    // Half-length of the strip at η where the torus's overlap falls to `level`.
    double halfLength(double eta, double level) const {
        double lo = 0.0, hi = 0.9 * radius;
        for (int i = 0; i < 100; ++i) {
            const double mid = 0.5 * (lo + hi);
            (overlap(mid, eta) > level ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }
};

}  // namespace

TEST(KikPiotrowski, AFlankPatchIsAsLongAsTheTorusOverlapsTheFaceUpToAVerticalFlank) {
    // The strips' half-lengths against the exact overlap of a torus (a wheel of r = 0.46 m with
    // an R20 flank) and a face, flat or on an R13 gauge corner, 20 µm deep. At 60° the rolling
    // circle's x²·cosδ/(2r) decides; towards 90° the section's slide along itself, x⁴/(8r²ρ) at
    // 90°, where cosδ vanishes (the quadratic alone made the strips metres long; beyond 90°,
    // empty). The two strips by the maximum (as their mean), and the patch's area, within 8 %
    // (the section's slope off the maximum, left out, lengthens the strips on one side of it
    // and shortens them on the other).
    const KikPiotrowski kp(steel(), {});
    for (double railRho : {0.0, 0.013})
    for (double degrees : {60.0, 80.0, 88.0, 90.0, 92.0}) {
        const TorusOnFace torus{0.46, 0.020, degrees * pi / 180.0, 20e-6, railRho};
        std::vector<SeparationNode> nodes;
        const ContactPoint point = torus.point(nodes);
        ContactPatch patch;
        ASSERT_TRUE(kp.solve(point, {torus.approach, 0.0}, 0.0, patch)) << degrees;
        const double level = patch.approach - patch.virtualPenetration;
        const int mid = patch.strips / 2;
        double area = 0.0;
        for (int j = 0; j < patch.strips; ++j) area += 2.0 * torus.halfLength(patch.stripEta[j], level) * patch.stripWidth;
        const double exact = 0.5 * (torus.halfLength(patch.stripEta[mid - 1], level) + torus.halfLength(patch.stripEta[mid], level));
        const double model = 0.5 * (patch.stripHalfLength[mid - 1] + patch.stripHalfLength[mid]);
        std::printf("rail R%2.0f, %4.0f deg: centre strips %.2f mm (torus %.2f), area %.1f mm2 (torus %.1f), N %.1f kN\n", 1e3 * railRho, degrees,
                    1e3 * model, 1e3 * exact, 1e6 * patch.area, 1e6 * area, 1e-3 * patch.normalForce);
        EXPECT_NEAR(model, exact, 0.01 * exact) << degrees;
        EXPECT_NEAR(patch.area, area, 0.08 * area) << degrees;
    }
}

TEST(KikPiotrowski, TheNormalForceIsSmoothThroughAVerticalFlank) {
    // From 89° to 91° in steps of 0.05° the torus's force grows as its patch lengthens, by
    // under 2 % a step and without a kink: each step's change within 10 % of the one before.
    const KikPiotrowski kp(steel(), {});
    std::vector<double> force;
    for (int i = 0; i <= 40; ++i) {
        const double degrees = 89.0 + 0.05 * i;
        const TorusOnFace torus{0.46, 0.020, degrees * pi / 180.0, 20e-6};
        std::vector<SeparationNode> nodes;
        ContactPatch patch;
        ASSERT_TRUE(kp.solve(torus.point(nodes), {torus.approach, 0.0}, 0.0, patch)) << degrees;
        force.push_back(patch.normalForce);
    }
    for (std::size_t i = 1; i < force.size(); ++i) {
        EXPECT_NEAR(force[i], force[i - 1], 0.02 * force[i - 1]) << i;
        if (i > 1) {
            EXPECT_NEAR(force[i] - force[i - 1], force[i - 1] - force[i - 2], 0.1 * (force[i - 1] - force[i - 2])) << i;
        }
    }
}

TEST(KikPiotrowski, FlatFacesAtAVerticalFlankMakeABoundedPatch) {
    // A flank worn flat against a flat gauge face (the separation zero over 10 mm, rising on R2
    // at both ends), 20 µm deep, from 89.5° to 90.5° in steps of 0.01°: neither surface's
    // curvature bounds the strips, the slide past the patch's edge does. Every patch finite and
    // shorter than the wheel's radius; no step changes the force by more than 3 % (a lift of a
    // few millimetres parts the faces by u·cosδ, so that the force does change: 84 kN at 89.9°,
    // 114 kN at 90.1°).
    const KikPiotrowski kp(steel(), {});
    auto flat = [](double eta) {
        const double beyond = std::max(0.0, std::abs(eta) - 0.005);
        return beyond * beyond / (2.0 * 0.002);
    };
    double last = 0.0;
    for (int i = 0; i <= 100; ++i) {
        const double degrees = 89.5 + 0.01 * i;
        std::vector<SeparationNode> nodes;
        ContactPatch patch;
        ASSERT_TRUE(kp.solve(sampledPoint(0.46, degrees * pi / 180.0, 0.006, nodes, flat), {20e-6, 0.0}, 0.0, patch));
        if (i % 20 == 0)
            std::printf("%5.1f deg: %.0f mm long, %.0f mm2, N %.0f kN\n", degrees, 1e3 * patch.length,
                        1e6 * patch.area, 1e-3 * patch.normalForce);
        ASSERT_TRUE(std::isfinite(patch.normalForce)) << degrees;
        EXPECT_LT(patch.length, 0.46) << degrees;
        if (i > 0) {
            EXPECT_NEAR(patch.normalForce, last, 0.03 * last) << degrees;
        }
        last = patch.normalForce;
    }
}

TEST(KikPiotrowski, APatchDownAGaugeCornerTakesTheFacesNormal) {
    // A rail whose R13 gauge corner runs into a vertical gauge face, a point on the corner at
    // 45°, and the surfaces interpenetrating most 15 mm of arc further down, on the face (a worn
    // flank conforming to it): the patch's normal is the face's, 90°; turned from the point by
    // the corner's curvature it would be 112°, a patch hanging under the face.
    std::vector<Eigen::Vector2d> shape;
    for (int i = 0; i <= 170; ++i) shape.emplace_back(0.0, -0.030 + 1e-4 * i);  // the face
    for (int i = 1; i <= 90; ++i) {
        const double t = pi / 2 * i / 90;
        shape.emplace_back(0.013 - 0.013 * std::cos(t), -0.013 + 0.013 * std::sin(t));
    }
    for (int i = 1; i <= 200; ++i) shape.emplace_back(0.013 + 2.5e-4 * i, 0.0);  // the top
    const RailSurface rail(Profile(ProfileKind::Rail, shape, "corner and face"), RailMounting{});
    const double s45 = 0.017 + 0.013 * pi / 4, sMax = 0.012;
    std::vector<SeparationNode> nodes;
    ContactPoint point = sampledPoint(0.47, pi / 4, 0.025, nodes, [&](double eta) {
        const double d = eta - (sMax - s45);
        return d * d / (2.0 * 0.02);
    });
    for (SeparationNode& n : nodes) n.railArc += s45;
    point.geometry.railArc = s45;
    point.geometry.railAngleRate = -rail.profile().curvature(s45);
    ASSERT_NEAR(std::atan2(rail.tangent(s45).y(), rail.tangent(s45).x()), pi / 4, 1e-3);
    const KikPiotrowski kp(steel(), {});
    ContactPatch patch;
    point.rail = &rail;
    ASSERT_TRUE(kp.solve(point, {20e-6, 0.0}, 0.0, patch));
    EXPECT_NEAR(patch.contactAngle, pi / 2, 1e-3);
    point.rail = nullptr;  // the first order alone
    ASSERT_TRUE(kp.solve(point, {20e-6, 0.0}, 0.0, patch));
    EXPECT_NEAR(patch.contactAngle, pi / 4 + (s45 - sMax) / 0.013, 0.01);
}
