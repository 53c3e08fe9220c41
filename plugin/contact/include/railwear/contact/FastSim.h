#pragma once
/// @file
/// Kalker's FASTSIM (VSD 11 (1982) 1-13) on the strips of a contact patch (ContactPatch.h),
/// modified for non-elliptic patches as Kik and Piotrowski propose: the flexibilities come
/// from the patch's equivalent ellipse, and the traction bound is μ·p(x, η) from the patch's
/// own pressure.
///
/// Flexibilities L1 = 8a/(3·C11·G), L2 = 8a/(3·C22·G), L3 = π·a·√(a/b)/(4·C23·G) with Kalker's
/// C_ij at a/b of the equivalent ellipse. Each strip is marched from its leading edge
/// (x = +a_j) through its elements: the traction trial τ* = τ − g·Δx with
/// g = (ξ/L1 − φ·η'/L3, η/L2 + φ·x/L3) (η' = η − η0), cut back to μ·p where it exceeds it; the
/// cut is slip. Slip velocity s = −V·(|w|/|g|)·(|τ*| − |τ|)/Δx along the traction, w the rigid
/// slip (ξ − φη', η + φx): with one flexibility L = |w|/|g| this is s = V·w − V·L·∂τ/∂x,
/// Kalker's slip. The dissipation of a step is the work of the traction on the rigid slip less
/// the elastic energy the material carries on, V·(L/2)·|τ|²: exactly zero in adhesion; the
/// traction left at the trailing edge (where the pressure vanishes) is released there, booked to
/// the last element. This slip estimate of the dissipation (ContactPatch::slipPower) agrees with
/// Kalker's power balance −V·(ξ·Fx + η·Fη + φ·Mz) up to the discretisation (about 1 % at 20 × 20
/// elements) for one flexibility and for each creepage alone with three; Kalker's three
/// flexibilities are not one elastic law, and with spin combined with ξ or η it departs by up
/// to about 10 %. The element power densities keep the estimate's distribution and are scaled
/// to the balance's total (ContactPatch::frictionalPower), which is what the creep forces
/// take from the bodies: energy is conserved exactly in a dynamic simulation.

#include "railwear/contact/ContactPatch.h"
#include "railwear/contact/ContactParameters.h"

namespace railwear {

struct Creepages {
    double xi = 0.0;   ///< longitudinal ξ [-]
    double eta = 0.0;  ///< lateral η [-]
    double phi = 0.0;  ///< spin φ [1/m]
};

class FastSim {
public:
    explicit FastSim(const ElasticMaterial& material,
                     FlexibilityModel model = FlexibilityModel::Kalker,
                     MarchStart start = MarchStart::LeadingEdge);

    /// Tangential solution on a patch whose normal part is filled (strips, pressure). Writes
    /// creepages, forces, moment and frictional power; with PatchDetail::Elements also every
    /// element's pressure, traction, slip and power density, slipPower and slipElements (zero
    /// otherwise). The forces are the same to the bit either way. No allocation.
    void solve(ContactPatch& patch, const Creepages& creepages, double friction, double speed,
               PatchDetail detail = PatchDetail::Elements) const;

    /// The three flexibilities [m³/N] this model uses for a patch and creepages.
    struct Flexibilities {
        double l1, l2, l3;
    };
    Flexibilities flexibilities(const ContactPatch& patch, const Creepages& creepages,
                                double friction) const;

private:
    static void normalisePower(ContactPatch& patch);

    ElasticMaterial material_;
    FlexibilityModel model_;
    MarchStart start_;
};

}  // namespace railwear
