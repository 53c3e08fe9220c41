#pragma once
// What the wheel-wear and rail-wear project files share: paths relative to the project, the
// track description (<track>, <curve>, <irregularities>), the contact model and the wear model's
// parameters (internal header).

#include <array>
#include <string>

#include "railwear/contact/WheelRailContact.h"
#include "railwear/contact/XmlFile.h"
#include "railwear/evolution/TrackDescription.h"
#include "railwear/wear/WearModel.h"

namespace railwear::detail {

/// `path` as written in `project`: relative to the project file's directory.
std::string relativeTo(const std::string& project, const std::string& path);

/// The <track>, <curve> and <irregularities> children of `e`.
TrackDescription readTrackDescription(const io::XmlElement& e, const std::string& project);

/// <contact>; its defaults are the reference manual's sample values (16.1.2.2).
ContactModel readContact(const io::XmlElement& e);

/// A track model attribute: rigid (the fallback) or inertial.
TrackModel readTrackModel(const io::XmlElement& e, const char* attribute);

/// A `side` attribute: left, right or both (the fallback) as {left, right}.
std::array<bool, 2> readSides(const io::XmlElement& e, const char* attribute);

/// The <parameter name=".." value=".."/> children of a wear element.
WearParameters readWearParameters(const io::XmlElement& e);

}  // namespace railwear::detail
