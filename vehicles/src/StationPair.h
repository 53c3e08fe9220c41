#pragma once
// Two stations, one on body A and one on body B, as a suspension element sees them in one
// state (internal header). Both bodies' poses and velocities are read once: every Simbody
// accessor (getBodyTransform, findStationVelocityInGround, applyForceToBodyPoint, ...) looks its
// cache entry up through a dynamic_cast, and a spring read through them took about fifteen.

#include <Simbody.h>

namespace railwear::detail {

class StationPair {
public:
    StationPair(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b, const SimTK::Vec3& stationA,
                const SimTK::Vec3& stationB, const SimTK::State& s)
        : a_(a.getMobilizedBodyIndex()), b_(b.getMobilizedBodyIndex()),
          X_GA_(a.getBodyTransform(s)), X_GB_(b.getBodyTransform(s)),
          V_GA_(a.getBodyVelocity(s)), V_GB_(b.getBodyVelocity(s)),
          armA_(X_GA_.R() * stationA), armB_(X_GB_.R() * stationB),
          pa_(X_GA_.p() + armA_), pb_(X_GB_.p() + armB_) {}

    /// A's axes in Ground.
    const SimTK::Rotation& rotationA() const { return X_GA_.R(); }
    /// B's station from A's, in A's axes [m].
    SimTK::Vec3 deflection() const { return ~X_GA_.R() * (pb_ - pa_); }
    /// The deflection's rate as seen in A (the rotation of A's axes does not deflect) [m/s].
    SimTK::Vec3 deflectionRate() const {
        const SimTK::Vec3 va = V_GA_[1] + V_GA_[0] % armA_, vb = V_GB_[1] + V_GB_[0] % armB_;
        return ~X_GA_.R() * (vb - va - V_GA_[0] % (pb_ - pa_));
    }
    /// B's angular velocity relative to A, in A's axes [rad/s].
    SimTK::Vec3 relativeAngularVelocity() const { return ~X_GA_.R() * (V_GB_[0] - V_GA_[0]); }
    /// B's orientation in A's axes.
    SimTK::Rotation relativeRotation() const { return ~X_GA_.R() * X_GB_.R(); }

    /// The force f (Ground axes) on B at its station and −f on A at the same point.
    void applyForce(const SimTK::Vec3& f, SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
        bodyForces[b_] += SimTK::SpatialVec(armB_ % f, f);
        bodyForces[a_] -= SimTK::SpatialVec((pb_ - X_GA_.p()) % f, f);
    }
    /// The moment m (Ground axes) on B and −m on A.
    void applyTorque(const SimTK::Vec3& m, SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
        bodyForces[b_][0] += m;
        bodyForces[a_][0] -= m;
    }

private:
    SimTK::MobilizedBodyIndex a_, b_;
    SimTK::Transform X_GA_, X_GB_;
    SimTK::SpatialVec V_GA_, V_GB_;
    SimTK::Vec3 armA_, armB_;  // the stations from their bodies' origins, Ground axes
    SimTK::Vec3 pa_, pb_;      // the stations in Ground
};

}  // namespace railwear::detail
