#pragma once
/// @file
/// A rail vehicle built on a Simbody system from its description: every body a free body, the
/// suspension as force elements (SuspensionElement, FrictionDamper, AntiRollBar), one
/// WheelRailForce per wheelset on the track (on inertial rails if the track has them), and speed
/// control on the car body.
///
/// Vehicle coordinates: x forward (towards increasing station), y left, z up from the rail tops;
/// the car body's centre at x = 0, the leading bogie at +centre-distance/2. Wheelsets are
/// numbered from the front. Static equilibrium by construction: every spring carries its share
/// of the weight as a preload in the nominal configuration (bodies at their data heights), and
/// the wheelsets sit at the static contact approach of their wheel load, so a run starts without
/// a transient on tangent track.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "railwear/contact/WheelRailContact.h"
#include "railwear/plugin/RailSystem.h"
#include "railwear/plugin/TrackFollower.h"
#include "railwear/plugin/WheelRailForce.h"
#include "railwear/vehicles/AntiRollBar.h"
#include "railwear/vehicles/FrictionDamper.h"
#include "railwear/vehicles/SuspensionElement.h"
#include "railwear/vehicles/VehicleDescription.h"

namespace railwear {

struct VehicleWheelset {
    std::string name;        ///< "1" for the leading one, …
    double offset = 0.0;     ///< x in vehicle coordinates [m]
    double height = 0.0;     ///< static axle height [m]
    double staticLoad = 0.0; ///< static wheel load Q of each wheel [N]
    SimTK::MobilizedBody body;
    std::shared_ptr<WheelsetTrackContact> contact;
    WheelRailForce force;
};

struct VehicleSpring {
    std::string name;            ///< e.g. "bogie 1 secondary left"
    SuspensionElement element;
    double staticLoad = 0.0;     ///< vertical preload [N]
    double staticDeflection = 0.0;  ///< preload / vertical stiffness [m]
};

class Vehicle {
public:
    /// Builds on `system` (call system.realizeTopology() afterwards). The car body starts at
    /// station `start` moving at `speed`. `contacts` (optional, one per wheelset from the front)
    /// are shared contact models on the same track — several runs of one configuration can
    /// share their contact tables, which are read-only during integration.
    Vehicle(RailSystem& system, const VehicleDescription& description, std::shared_ptr<const Track> track,
            const ContactModel& contact, double start, double speed,
            std::vector<std::shared_ptr<WheelsetTrackContact>> contacts = {});

    /// Wheelsets from the front, as built: their contact models, to be shared (see above).
    std::vector<std::shared_ptr<WheelsetTrackContact>> contacts() const;
    /// Half the distance between the outermost wheelsets [m].
    double halfLength() const;

    /// The state at the start: static equilibrium, everything moving at the speed. Needs the
    /// system's topology realized.
    SimTK::State initialState() const;

    const VehicleDescription& description() const { return description_; }
    const std::vector<VehicleWheelset>& wheelsets() const { return wheelsets_; }
    /// A wheel climbing its rail at `state` (WheelsetTrackContact::climbing), naming the
    /// wheelset; what to report when the integrator cannot go on.
    std::optional<std::string> derailment(const SimTK::State& state) const;
    const std::vector<VehicleSpring>& springs() const { return springs_; }
    const SimTK::MobilizedBody& carBody() const { return bodies_.front().body; }
    /// "car body", "bogie 1 bolster", "bogie 2 side frame left", "wheelset 3", …; empty for a
    /// body that is not the vehicle's (an inertial rail, a track follower).
    std::string bodyName(SimTK::MobilizedBodyIndex body) const;
    double mass() const { return mass_; }
    double start() const { return start_; }
    double speed() const { return speed_; }

private:
    struct Body {
        std::string name;
        SimTK::MobilizedBody body;
        SimTK::Vec3 position;  // nominal, vehicle coordinates
        bool wheelset = false;
    };

    SimTK::MobilizedBody addBody(const std::string& name, const RigidBodyData& data, const SimTK::Vec3& position,
                                 bool wheelset = false);
    // A suspension element between bodies a (above) and b at a nominal point.
    SuspensionElement addSpring(const std::string& name, const Body& a, const Body& b, const SimTK::Vec3& point,
                                 const SpringDamperData& data, double preload);
    void addWheelset(const std::string& name, double x, double load);
    /// A contact of the wheelset's own, with the profiles the vehicle file names.
    std::shared_ptr<WheelsetTrackContact> ownContact() const;
    void buildTwoAxleBogie(int index, double x, const TwoAxleBogieData& b);
    void buildThreePieceBogie(int index, double x, const ThreePieceBogieData& b);
    const Body& bodyOf(const SimTK::MobilizedBody& m) const;

    RailSystem& system_;
    VehicleDescription description_;
    std::shared_ptr<const Track> track_;
    ContactModel contact_;
    double start_, speed_, mass_ = 0.0;
    std::vector<Body> bodies_;  // the car body first
    std::vector<VehicleWheelset> wheelsets_;
    std::vector<VehicleSpring> springs_;
    std::vector<TrackFollower> followers_;  // carriers of inertial rails
    std::vector<std::shared_ptr<WheelsetTrackContact>> given_;  // shared contact models, if any
};

}  // namespace railwear
