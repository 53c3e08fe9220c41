#pragma once
/// @file
/// Kik-Piotrowski normal contact (Piotrowski & Kik, VSD 46 (2008) 27-48) on the separation
/// function of a contact point (WheelsetGeometry.h).
///
/// With the rigid interpenetration o(η) = overlap.atPoint + overlap.slope·η − h(η) and its
/// maximum δ at η0, the patch is the run around η0 where the virtual interpenetration
/// g(η) = o(η) − (1 − ε)δ is positive (δ0 = ε·δ). It is cut into strips along the rolling
/// direction; strip j has half-length a_j = √(2 r_j u_j), where the wheel's cross-section,
/// lifted by u = x²/(2r) in the side frame as the wheel turns, parts from the rail by g_j:
/// u_j = g_j / cos δ_c at the tread (R_j = r_j / cos δ_c, the wheel's radius of curvature in the
/// rolling direction seen along the patch normal, as Kik and Piotrowski); near a vertical flank,
/// where cos δ_c vanishes, the lift's slide along the section bounds it (StripLift in the
/// source). The pressure is
/// semi-elliptic along each strip, p = p0·√(a_j² − x²)/a(η0), and
///     N = π E δ / (2(1 − ν²)) · D1/D3,  D1 = ∬ √(a² − x²),  D3 = ∬ √(a² − x²)/√(x² + (η − η0)²),
/// which makes the elastic displacement at (0, η0) equal to δ. D3's inner integral is
/// 2√(a² + Y²)(K(k) − E(k)), k² = a²/(a² + Y²); its integral across a strip is tabulated once.
/// Each contact point gives at most one patch: points are separate basins of the separation.
/// The patch frame's contact angle δ_c is the rail's at η0 (from ContactPoint::rail; without it
/// the point's δ turned by the rail's curvature over the rail arc from the point to η0), which
/// is where a rolled pose or a wheel worn since its table (UntabledWear.h) moves the contact
/// along the rail.

#include "railwear/contact/ContactPatch.h"
#include "railwear/contact/ContactParameters.h"
#include "railwear/contact/ContactTable.h"

namespace railwear {

class KikPiotrowski {
public:
    KikPiotrowski(const ElasticMaterial& material, const KikPiotrowskiParameters& parameters);

    /// Solves the normal problem of one contact point and fills the normal part of `patch`
    /// (reference point, strips, normal force, pressure). `approachRate` [m/s] feeds the
    /// damping term. Returns false if the surfaces do not overlap.
    bool solve(const ContactPoint& point, const Interpenetration& overlap, double approachRate,
               ContactPatch& patch) const;

    const ElasticMaterial& material() const { return material_; }
    const KikPiotrowskiParameters& parameters() const { return parameters_; }

private:
    ElasticMaterial material_;
    KikPiotrowskiParameters parameters_;
};

/// Fills the normal part of `patch` with Hertz's elliptic solution (semi-axes a, b, pressure
/// maximum p0), discretised into the same strips and elements.
void makeHertzPatch(double a, double b, double normalForce, double maxPressure, int strips,
                    int elementsPerStrip, ContactPatch& patch);

}  // namespace railwear
