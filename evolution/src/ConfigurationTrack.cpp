#include "ConfigurationTrack.h"

#include <cmath>
#include <filesystem>

#include "railwear/contact/StandardProfiles.h"
#include "railwear/wear/ProfileWear.h"

namespace railwear::detail {

Profile syntheticWornR65() {
    const Profile rail = makeR65();
    // Worn volume per unit arc length along the profile for a unit section length: a Gaussian on
    // the gauge corner (where the normal points 45° into the gauge side) and a broad one on the
    // crown, sized for 3 mm and 0.5 mm depth.
    double corner = 0.0, bestAngle = 1e9;
    const double top = *rail.arcAtLateral(0.0);
    for (double s = 0.0; s < top; s += 1e-4) {
        const Eigen::Vector2d n = rail.normal(s);
        const double angle = std::abs(std::atan2(n.y(), -n.x()) - M_PI / 4);
        if (n.x() < 0.0 && angle < bestAngle) bestAngle = angle, corner = s;
    }
    ProfileWearOptions o;
    o.degeneration = DegenerationPolicy::RollBack;
    Profile worn = wearRailByGaussians(rail, {{corner, 3e-3, 5e-3}, {top, 0.5e-3, 15e-3}}, 1e-3, o).profile;
    worn.setName("R65-worn (synthetic)");
    return worn;
}

namespace {

Profile railProfile(const std::string& name, const std::string& projectFile) {
    return name == "R65-worn" ? syntheticWornR65() : loadProfileNamedIn(projectFile, name, ProfileKind::Rail);
}

}  // namespace

std::shared_ptr<Track> makeTrack(const TrackDescription& d, double length, const std::string& projectFile) {
    TrackLayout layout = TrackLayout::curves(d.curves, length, cantBase(d.gauge));
    auto track = std::make_shared<Track>(Track{std::move(layout),
                                               Rails{railProfile(d.railLeft, projectFile),
                                                     railProfile(d.railRight, projectFile), d.gauge, d.friction},
                                               {}, d.trackModel, {}});
    track->irregularities = d.irregularities == "file" ? Irregularities::read(d.irregularityFile, 20.0)
                                                       : Irregularities::named(d.irregularities, length, d.seed);
    return track;
}

}  // namespace railwear::detail
