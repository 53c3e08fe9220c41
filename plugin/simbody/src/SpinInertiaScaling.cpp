#include "railwear/plugin/SpinInertiaScaling.h"

namespace railwear {

class SpinInertiaScaling::Implementation : public SimTK::Force::Custom::Implementation {
public:
    Implementation(const SimTK::MobilizedBody& wheelset, double extra) : wheelset_(wheelset), extra_(extra) {}

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector&) const override {
        const SimTK::Vec3& w = wheelset_.getBodyAngularVelocity(s);
        const SimTK::Vec3 axle = wheelset_.getBodyRotation(s).y();
        wheelset_.applyBodyTorque(s, extra_ * SimTK::dot(w, axle) * SimTK::cross(w, axle), bodyForces);
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

private:
    SimTK::MobilizedBody wheelset_;
    double extra_;
};

SpinInertiaScaling::SpinInertiaScaling(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheelset,
                                       double extraInertia)
    : SimTK::Force::Custom(forces, new Implementation(wheelset, extraInertia)) {}

}  // namespace railwear
