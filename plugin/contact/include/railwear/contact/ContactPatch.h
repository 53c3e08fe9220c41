#pragma once
/// @file
/// One wheel-rail contact patch, discretised as the Kik-Piotrowski/FASTSIM strips and elements
/// of the reference manual's Figure 16.2, with everything the wear models consume (eq. 16.6,
/// 16.7).
///
/// Patch frame (side frame of WheelsetGeometry.h, right-handed): x along the track (rolling
/// direction), η along the rail surface in the cross-section towards the field side, n the
/// rail's outward normal (into the wheel), tilted from the vertical by the contact angle.
/// Strips run along x at lateral positions η_j; element k of a strip spans
/// x ∈ a_j·[1 − 2(k+1)/n, 1 − 2k/n] (leading edge first). Tractions and forces act ON THE
/// WHEEL; creepages are of the wheel relative to the rail, so that in the linear theory
/// F_x = −C11·G·a·b·ξ. Slip velocities are of the wheel relative to the rail [m/s]; power
/// densities are the frictional dissipation −τ·s ≥ 0 [W/m²].
///
/// Element (k, j) is stored at k·stride + j (stride: strips rounded up to a multiple of 4, so
/// that FASTSIM can process strips side by side); the arrays are allocated once and reused.

#include <vector>

#include "railwear/contact/WheelsetGeometry.h"

namespace railwear {

/// What a patch solution fills: the forces, spin moment and frictional power that the dynamics
/// needs, or also the element distributions that wear models and RCF records consume.
enum class PatchDetail { Forces, Elements };

constexpr int kMaxStrips = 64;
constexpr int kMaxElementsPerStrip = 64;

struct ContactPatch {
    ContactPatch();

    // Where: side, contact point (index into its SideContact), frame and reference point.
    Side side = Side::Left;
    int point = 0;
    double contactAngle = 0.0;   ///< δ of the patch frame, the rail's at maximumEta [rad]
    double referenceEta = 0.0;   ///< η of the reference point, the centre of pressure [m]
    double maximumEta = 0.0;     ///< η of the point of maximum interpenetration [m]
    double lateral = 0.0, vertical = 0.0, longitudinal = 0.0;  ///< that point, side frame [m]
    double railArc = 0.0, wheelArc = 0.0, rollingRadius = 0.0;  ///< at that point [m]

    // Normal problem.
    double approach = 0.0;            ///< δ, rigid interpenetration [m]
    double virtualPenetration = 0.0;  ///< δ0 = ε·δ [m]
    double normalForce = 0.0;         ///< N [N]
    /// Power taken by the normal damping term, (N − N_elastic)·δ̇ [W] (zero without damping).
    double dampingPower = 0.0;
    double maxPressure = 0.0;         ///< [Pa]
    double area = 0.0;                ///< [m²]
    double length = 0.0;              ///< longest strip [m]
    double width = 0.0;               ///< extent in η [m]
    double equivalentA = 0.0, equivalentB = 0.0;  ///< equivalent ellipse (same area, a/b = L/W)

    // Discretisation.
    int strips = 0, elementsPerStrip = 0, stride = 0;
    double stripWidth = 0.0;             ///< Δη [m]
    std::vector<double> stripEta;        ///< η_j [m]
    std::vector<double> stripHalfLength; ///< a_j [m]
    std::vector<double> stripWheelArc, stripRailArc;  ///< profile arc coordinates of strip j [m]
    std::vector<double> stripRadius;     ///< wheel rolling radius at strip j [m]
    /// Longitudinal creepage of strip j beyond the patch's rigid-plane field ξ − φ·(η − η_ref):
    /// where the wheel's rolling radius departs from that of the tangent plane (conformal
    /// patches), set by the contact model; zero for Hertzian patches.
    std::vector<double> stripCreepOffset;
    /// p(x, η_j) = pressureScale·√(a_j² − x²), scaled so that the element pressures sum to N.
    double pressureScale = 0.0;

    // Tangential problem (FASTSIM).
    double xi = 0.0, eta = 0.0, phi = 0.0;  ///< creepages at the reference point [-, -, 1/m]
    double friction = 0.0;                   ///< μ
    double speed = 0.0;                      ///< rolling speed V [m/s]
    double forceX = 0.0, forceEta = 0.0;     ///< creep forces on the wheel [N]
    double spinMoment = 0.0;                 ///< about the normal through the reference point [N·m]
    /// Dissipated power −V·(ξ·Fx + η·Fη + φ·Mz) ≥ 0 (each strip with its own ξ), the sum of the
    /// element densities where they are filled [W]
    double frictionalPower = 0.0;
    /// FASTSIM's own estimate ∬ −τ·s dA from the elements' slip before the densities are
    /// scaled to frictionalPower: a check of the discretisation (FastSim.h) [W]
    double slipPower = 0.0;
    int slipElements = 0;

    // Element distributions (and slipPower, slipElements): filled by PatchDetail::Elements only.
    std::vector<double> pressure;          ///< p at element centres [Pa]
    std::vector<double> tractionX, tractionEta;  ///< τ [Pa]
    std::vector<double> slipX, slipEta;    ///< s [m/s]
    std::vector<double> powerDensity;      ///< −τ·s [W/m²]

    int elementCount() const { return strips * elementsPerStrip; }
    int index(int strip, int element) const { return element * stride + strip; }
    double elementLength(int strip) const { return 2.0 * stripHalfLength[strip] / elementsPerStrip; }
    double elementArea(int strip) const { return elementLength(strip) * stripWidth; }
    /// x of the centre of element k of strip j.
    double elementX(int strip, int element) const {
        return stripHalfLength[strip] * (1.0 - (2.0 * element + 1.0) / elementsPerStrip);
    }
    bool slipping(int strip, int element) const {
        const int i = index(strip, element);
        return slipX[i] != 0.0 || slipEta[i] != 0.0;
    }
};

}  // namespace railwear
