#include "railwear/vehicles/FrictionDamper.h"

#include <algorithm>
#include <cmath>

#include "SuspensionElementImplementation.h"

namespace railwear {
namespace {

// Below this the bristle's reach stays finite when the normal force vanishes (an open side
// bearer): the state then relaxes at |v|/reach instead of stiffening without bound [m or rad].
constexpr double kMinimumReach = 1e-4;
// The bristle state is kept in units of 10 µm (or µrad): the integrator controls errors of z
// variables in units of 1, which for a reach of about a millimetre would leave the state
// uncontrolled and the steps unstable.
constexpr double kBristleUnit = 1e-5;

}  // namespace

class FrictionDamper::Implementation : public SimTK::Force::Custom::Implementation {
public:
    // `sharedNormal`: the normal element's implementation where it acts at this damper's own
    // bodies and stations, else null.
    Implementation(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& a,
                   const SimTK::MobilizedBody& b, const SimTK::Vec3& sa, const SimTK::Vec3& sb,
                   const SuspensionElement& normal, const SuspensionElement::Implementation* sharedNormal, int axis,
                   const FrictionParameters& p)
        : forces_(forces), a_(a), b_(b), stationA_(sa), stationB_(sb), normal_(normal), sharedNormal_(sharedNormal),
          axis_(axis), p_(p) {}

    void realizeTopology(SimTK::State& s) const override {
        zIndex_ = forces_.allocateZ(s, SimTK::Vector(3, 0.0));
    }

    // Largest friction force (moment) φN (φNr) now, p the damper's stations in s: the wedges,
    // the centre bowl and the side bearers share theirs with their springs, whose bodies are
    // then not read a second time (every Simbody accessor costs a dynamic_cast here).
    double limit(const SimTK::State& s, const detail::StationPair& p) const {
        const SimTK::Vec3 n = sharedNormal_ ? sharedNormal_->force(p) : normal_.getForce(s);
        return p_.coefficient * std::abs(n[axis_]) * (p_.yaw ? p_.radius : 1.0);
    }

    detail::StationPair stations(const SimTK::State& s) const { return {a_, b_, stationA_, stationB_, s}; }

    // Sliding velocity (yaw: rate) of B relative to A in A's axes, inactive axes zero.
    SimTK::Vec3 sliding(const detail::StationPair& p) const {
        if (p_.yaw) return {0.0, 0.0, p.relativeAngularVelocity()[2]};
        SimTK::Vec3 v = p.deflectionRate();
        for (int i = 0; i < 3; ++i)
            if (!p_.axes[i]) v[i] = 0.0;
        return v;
    }

    SimTK::Vec3 bristle(const SimTK::State& s) const {
        const SimTK::Vector& z = forces_.getZ(s);
        return kBristleUnit * SimTK::Vec3(z[zIndex_], z[zIndex_ + 1], z[zIndex_ + 2]);
    }

    // The friction force (moment) in A's axes, cut to `bound`.
    SimTK::Vec3 force(const SimTK::State& s, double bound) const {
        const SimTK::Vec3 f = -p_.stickStiffness * bristle(s);
        const double magnitude = f.norm();
        return magnitude > bound ? f * (bound / magnitude) : f;
    }
    SimTK::Vec3 force(const SimTK::State& s) const { return force(s, limit(s, stations(s))); }

    // The force, and the bristle's rate with it: ż may be written while Dynamics is realized,
    // and here the stations and the normal force are at hand (read again in
    // realizeAcceleration, they cost as much as the force itself).
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        const detail::StationPair p = stations(s);
        const double bound = limit(s, p);
        const SimTK::Vec3 f = p.rotationA() * force(s, bound);
        if (p_.yaw) p.applyTorque(f, bodyForces);
        else p.applyForce(f, bodyForces);
        // Dahl: ż = v − |v|·z/z_max.
        const SimTK::Vec3 v = sliding(p), z = bristle(s);
        const double reach = std::max(bound / p_.stickStiffness, p_.yaw ? kMinimumReach / std::max(p_.radius, 1e-3) : kMinimumReach);
        const SimTK::Vec3 zdot = v - (v.norm() / reach) * z;
        SimTK::Vector& out = forces_.updZDot(s);
        for (int i = 0; i < 3; ++i) out[zIndex_ + i] = zdot[i] / kBristleUnit;
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        return 0.5 * p_.stickStiffness * bristle(s).normSqr();
    }

private:
    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody a_, b_;
    SimTK::Vec3 stationA_, stationB_;
    SuspensionElement normal_;
    const SuspensionElement::Implementation* sharedNormal_;
    int axis_;
    FrictionParameters p_;
    mutable SimTK::ZIndex zIndex_;
};

FrictionDamper::FrictionDamper(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& a,
                               const SimTK::MobilizedBody& b, const SimTK::Vec3& stationA,
                               const SimTK::Vec3& stationB, const SuspensionElement& normal,
                               int normalAxis, const FrictionParameters& parameters)
    : SimTK::Force::Custom(forces, new Implementation(forces, a, b, stationA, stationB, normal,
                                                      normal.impl().actsBetween(a, b, stationA, stationB) ? &normal.impl() : nullptr,
                                                      normalAxis, parameters)) {}

const FrictionDamper::Implementation& FrictionDamper::impl() const {
    return dynamic_cast<const Implementation&>(getImplementation());
}

SimTK::Vec3 FrictionDamper::getForce(const SimTK::State& s) const { return impl().force(s); }

}  // namespace railwear
