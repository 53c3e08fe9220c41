#pragma once
/// @file
/// Material and model parameters of the wheel-rail contact, with the names of the reference
/// manual's Kik-Piotrowski contact model (SI units).

namespace railwear {

/// Wheel and rail of the same elastic steel.
struct ElasticMaterial {
    double youngsModulus = 2.1e11;  ///< E [Pa]
    double poissonRatio = 0.27;     ///< ν [-]
    double shearModulus() const { return youngsModulus / (2.0 * (1.0 + poissonRatio)); }
    /// E* = E / (2(1 − ν²)) = G / (1 − ν), the combined modulus of two equal half-spaces.
    double contactModulus() const { return youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio)); }
};

/// Kik-Piotrowski normal contact (Piotrowski & Kik, VSD 46, 2008) and its discretisation.
struct KikPiotrowskiParameters {
    enum class Scaling {
        Constant,        ///< δ0 = ε·δ everywhere (Kik & Piotrowski 2008)
        /// ε across the patch and along it from Hertz's solution for the patch's effective
        /// curvatures, so that an elliptic geometry gives exactly Hertz's patch and force;
        /// slender patches (flange contact) then keep Hertz's ellipticity. A RailWear variant
        /// in the spirit of CONTACT's KPEC, not part of the reference manual.
        HertzCalibrated,
    };
    Scaling scaling = Scaling::Constant;
    double stripWidth = 5e-3;             ///< largest strip width [m] ("width of strip")
    int minStrips = 20;                   ///< a patch has at least this many strips
    int elementsPerStrip = 20;            ///< FASTSIM elements along each strip
    double interpenetrationFactor = 0.55; ///< ε: virtual penetration δ0 = ε·δ
    /// Damping ratio d [s]: a viscous normal force d·k·δ̇ on top of the elastic one, with the
    /// Hertzian secant stiffness k = (3/2)·N/δ, so that d = 0.001 s adds 0.15 % of N for every
    /// µm of approach per ms. Not part of KP 2008 (the reference manual names it without
    /// defining it); zero in quasi-static solutions.
    double dampingRatio = 0.0;
};

/// How FASTSIM's flexibilities are chosen.
enum class FlexibilityModel {
    Kalker,        ///< L1, L2, L3 from Kalker's C11, C22, C23 (original FASTSIM, VSD 11, 1982)
    Single,        ///< Kalker's single flexibility L = (L1|ξ| + L2|η| + L3·c|φ|)/√(ξ² + η² + c²φ²)
    ContactBlend,  ///< CONTACT's variant: blended towards one combined flexibility as creepage grows
};

/// Where FASTSIM's march along a strip starts.
enum class MarchStart {
    /// At the strip's leading edge x = +a: the first element, centred half an element inside,
    /// takes half an element of displacement. Consistent with the continuum: FASTSIM then meets
    /// Kalker's linear theory.
    LeadingEdge,
    /// As CONTACT's grid (m_solvpt.f90, modif_fastsim): the first element of a row takes a whole
    /// element of displacement, as if the leading edge lay half an element ahead. Adds about
    /// 1/n of the force in adhesion (n elements per strip); for comparing with CONTACT's FASTSIM.
    WholeFirstElement,
};

}  // namespace railwear
