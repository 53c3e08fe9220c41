#pragma once
// The track a project describes: layout, rails (standard names, files, or the synthetic worn
// high rail "R65-worn"), gauge, friction and irregularities (internal header).

#include <memory>

#include "railwear/evolution/TrackDescription.h"
#include "railwear/track/Track.h"

namespace railwear::detail {

/// The track, `length` [m] long; names and files relative to `projectFile`.
std::shared_ptr<Track> makeTrack(const TrackDescription& d, double length, const std::string& projectFile);

/// R65 with the wear of a high rail in a curve, made with the wear library because no measured
/// worn R65 is at hand: about 3 mm of gauge-corner wear (W3) and 0.5 mm on the top, smooth.
Profile syntheticWornR65();

}  // namespace railwear::detail
