#pragma once
/// @file
/// Moving a profile by its wear (reference manual eq. 16.8–16.10, 16.16–16.17, 16.21): the wear
/// depth along the outward normal, δ(s) = w(s)/(2π·R(s)·h) for a wheel (worn evenly around its
/// circumference; R(s) the radius of the profile point) and δ(s) = w(s)/(L·h) for a rail (worn
/// evenly along the wear section of length L), where w(s)/h is the smoothed worn volume per unit
/// arc length (WearDistribution). The old profile's points (with points added where they are
/// further apart than a given spacing) move to p(s) − δ(s)·n(s) and make a new C² profile with
/// the old one's metadata, re-parametrised by its own arc length.
///
/// Degeneration: if the new profile is no longer single-valued in the lateral coordinate (or
/// intersects itself) where the old one was, the update either stops with an Error naming the
/// section, or rolls the degenerated sections (and a margin around them) back to the old profile
/// and continues. Sections that were multi-valued before (a rail head's underside) do not count.

#include <vector>

#include "railwear/contact/Profile.h"
#include "railwear/wear/WearDistribution.h"

namespace railwear {

enum class DegenerationPolicy { Stop, RollBack };

struct ProfileWearOptions {
    double spacing = 0.1e-3;  ///< largest arc spacing of the new profile's points [m]
    DegenerationPolicy degeneration = DegenerationPolicy::Stop;
    double rollBackMargin = 2e-3;  ///< around a degenerated section [m]
};

struct WornProfile {
    Profile profile;
    double appliedVolume = 0.0;     ///< volume removed [m³]
    double rolledBackVolume = 0.0;  ///< wear not applied because its section degenerated [m³]
    double maxDepth = 0.0;          ///< [m]
    std::vector<ProfileIssue> rolledBack;  ///< the sections rolled back (arcs of the old profile)
};

/// @param radiusAtZero wheel radius of profile height z = 0 (WheelMounting), so R = r0 − z
/// @throws Error on degeneration with DegenerationPolicy::Stop
WornProfile wearWheelProfile(const Profile& wheel, const WearDistribution& wear, double radiusAtZero,
                             const ProfileWearOptions& options = {});
/// @param sectionLength length L of the track section the wear was accumulated over [m]
WornProfile wearRailProfile(const Profile& rail, const WearDistribution& wear, double sectionLength,
                            const ProfileWearOptions& options = {});

/// A bump of wear along a profile's arc: volume per unit arc length, over a unit section length,
/// depth·exp(−½·((s − centre)/σ)²) [m].
struct GaussianWear {
    double centre, depth, sigma;
};
/// A rail worn by a sum of such bumps (a synthetic worn rail): booked into a histogram of
/// `binWidth` along the rail's arc, in the bumps' order, and applied over a unit section length.
WornProfile wearRailByGaussians(const Profile& rail, const std::vector<GaussianWear>& bumps, double binWidth,
                                const ProfileWearOptions& options = {});

}  // namespace railwear
