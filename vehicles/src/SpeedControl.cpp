#include "railwear/vehicles/SpeedControl.h"

#include <cmath>
#include <limits>

namespace railwear {

class SpeedControl::Implementation : public SimTK::Force::Custom::Implementation {
public:
    Implementation(const SimTK::MobilizedBody& body, std::shared_ptr<const Track> track, double speed,
                   double mass, double tau)
        : body_(body), track_(std::move(track)), speed_(speed), gain_(mass / tau) {}

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        const SimTK::Vec3 p = body_.getBodyOriginLocation(s);
        // The last station is a good start for the projection (one System per thread); the
        // first one searches the whole track (a run may start far into it, restored).
        const Eigen::Vector2d point(p[0], p[1]);
        station_ = (std::isfinite(station_) ? track_->layout.project(point, station_) : track_->layout.project(point)).s;
        const double heading = track_->layout.at(station_).heading;
        const SimTK::Vec3 t(std::cos(heading), std::sin(heading), 0.0);
        const double v = ~body_.getBodyOriginVelocity(s) * t;
        body_.applyForceToBodyPoint(s, SimTK::Vec3(0), -gain_ * (v - speed_) * t, bodyForces);
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

private:
    SimTK::MobilizedBody body_;
    std::shared_ptr<const Track> track_;
    double speed_, gain_;
    mutable double station_ = std::numeric_limits<double>::quiet_NaN();
};

SpeedControl::SpeedControl(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body,
                           std::shared_ptr<const Track> track, double speed, double mass, double timeConstant)
    : SimTK::Force::Custom(forces, new Implementation(body, std::move(track), speed, mass, timeConstant)) {}

}  // namespace railwear
