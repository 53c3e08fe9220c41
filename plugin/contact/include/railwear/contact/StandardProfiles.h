#pragma once
/// @file
/// Standard wheel and rail profiles generated from their defining geometry (not from point
/// files). Wheels come with the tread datum at y = 0 and the flange back at y = -70 mm; rails
/// upright (inclination is applied when the rail is mounted), the crown top at the origin.
/// Dimensions in this header are millimetres, as the standards give them; the profiles
/// themselves are in metres (Profile.h).
///
/// - S1002 (EN 13715 / UIC 510-2): the piecewise polynomial and arc definition, sections A-H.
/// - 60E1 (EN 13674-1): crown R300 to ±10.228, R80 to ±26.0265, R13, 1:20 side, R3 corner,
///   1:2.75 underside.
/// - UIC60 as the common point files draw it (the Manchester benchmark's "UIC60 v3", the
///   Kik-Piotrowski reference code's uic60i00): the same chain with R300 to ±10.5 and R80 to
///   ±25.988, up to 40 µm above 60E1 on the shoulders (a different drawing, not a tolerance).
/// - R65 (GOST R 51685-2013 amended / 2022, App. Г): crown R500, R80, R15, 1:20 side, R5 corner,
///   1:4 underside (construction constants A = 20.0328, B = 49.0859 mm).
/// - GOST 10791-2011 freight-wagon wheel: see GostWagonWheelParameters; several of its
///   dimensions are NOT known from the standard and are documented assumptions.

#include <string>
#include <vector>

#include "railwear/contact/Profile.h"
#include "railwear/contact/ProfileIO.h"

namespace railwear {

Profile makeS1002();
Profile make60E1();
Profile makeUic60();
Profile makeR65();

/// Height F [mm] of the S1002 tread below the tape-circle level at lateral S [mm] (S < 0
/// towards the flange). `section` 0..7 evaluates section A..H's own formula (for continuity
/// checks); -1 picks the section that holds S.
double s1002Height(double lateralMm, int section = -1);
/// Section boundaries of S1002 [mm], from the field side (60) to the flange back (-70).
const std::vector<double>& s1002Boundaries();

/// GOST 10791-2011 / GOST 9036-88 solid-rolled freight-wagon wheel, built as a tangent chain:
/// vertical flange back → back fillet → flange-tip arc → straight flank → root fillet → 1:10
/// tread → transition arc → 1:3.5 outer tread, ending at the rim's outer face. The headline
/// dimensions below come from the standard's published figures (not verified against its text);
/// the construction details marked ASSUMED are not known to us from the standard and are
/// plausible engineering choices: replace them when the drawing is at hand.
struct GostWagonWheelParameters {
    double flangeHeight = 28.0;           ///< tip below the tread datum level [mm]
    double flangeThickness = 33.0;        ///< from the flange back, measured ...
    double thicknessDepthBelowTip = 18.0; ///< ... this far above the flange tip [mm]
    double datumFromBack = 70.0;          ///< tread datum (rolling circle) from the flange back
    double rimWidth = 130.0;
    double innerTreadSlope = 1.0 / 10.0;
    double outerTreadSlope = 1.0 / 3.5;
    double flankAngleDeg = 60.0;          ///< ASSUMED flank inclination to the horizontal
    double tipRadius = 13.0;              ///< ASSUMED
    double backFilletRadius = 20.0;       ///< ASSUMED
    double rootFilletRadius = 12.0;       ///< ASSUMED
    double slopeChange = 35.0;            ///< ASSUMED: 1:10 ends this far field-side of the datum
    double slopeTransitionRadius = 100.0; ///< ASSUMED: arc joining the two tread slopes
};
Profile makeGostWagonWheel(const GostWagonWheelParameters& parameters = {});

/// Names accepted by standardProfile(): S1002, 60E1, UIC60, R65, GOST10791.
std::vector<std::string> standardProfileNames();
/// @throws Error for an unknown name.
Profile standardProfile(const std::string& name);
/// A standard name, or else a file path read with readProfile().
Profile loadProfile(const std::string& nameOrPath, ProfileKind kind,
                    const ProfileReadOptions& options = {});
/// A profile named in a data file (vehicle, project): a standard name, or a path relative to
/// the directory of `dataFile`.
Profile loadProfileNamedIn(const std::string& dataFile, const std::string& nameOrPath, ProfileKind kind);

}  // namespace railwear
