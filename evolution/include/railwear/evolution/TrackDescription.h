#pragma once
/// @file
/// The track of a wear project as its file describes it (the manual's Track and Rails profiles
/// tabs): curves, rail profiles, gauge and inclination, friction per rail, irregularities, rigid
/// or inertial rails. Shared by wheel-wear configurations and rail-wear projects.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "railwear/contact/WheelRailContact.h"
#include "railwear/contact/WheelsetGeometry.h"
#include "railwear/track/Track.h"
#include "railwear/track/TrackLayout.h"

namespace railwear {

struct TrackDescription {
    std::vector<CurveParameters> curves;              ///< none: tangent
    std::string railLeft = "R65", railRight = "R65";  ///< standard names, files, or R65-worn
    TrackGauge gauge{1.520, 0.013, 1.0 / 20};
    std::array<RailFriction, 2> friction;
    std::string irregularities = "none";  ///< a spectrum name or "file"
    std::string irregularityFile;
    std::uint64_t seed = 1;
    TrackModel trackModel = TrackModel::RigidRails;
};

}  // namespace railwear
