#pragma once
// The track of a wear configuration: layout, rails (standard names, files, or the synthetic
// worn high rail "R65-worn"), gauge, friction and irregularities (internal header).

#include <memory>

#include "railwear/evolution/WheelWearProject.h"
#include "railwear/track/Track.h"

namespace railwear::detail {

/// @param extra track beyond the configuration's length for the front of the vehicle [m]
std::shared_ptr<Track> configurationTrack(const WearConfiguration& c, const std::string& projectFile, double extra);

/// R65 with the wear of a high rail in a curve, made with the wear library because no measured
/// worn R65 is at hand: about 3 mm of gauge-corner wear (W3) and 0.5 mm on the top, smooth.
Profile syntheticWornR65();

}  // namespace railwear::detail
