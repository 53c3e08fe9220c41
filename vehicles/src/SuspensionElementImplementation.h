#pragma once
// The implementation of a SuspensionElement (internal header): shared with FrictionDamper,
// which reads its normal force from the stations it shares with its spring.

#include "StationPair.h"
#include "railwear/vehicles/SuspensionElement.h"

namespace railwear {

class SuspensionElement::Implementation : public SimTK::Force::Custom::Implementation {
public:
    Implementation(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b, const SimTK::Vec3& sa,
                   const SimTK::Vec3& sb, const std::array<AxisCharacteristic, 3>& axes,
                   const std::array<double, 3>& rotational)
        : a_(a), b_(b), stationA_(sa), stationB_(sb), axes_(axes), rotational_(rotational) {}

    // Small relative rotation of B in A's axes (from the skew part of R_AB).
    static SimTK::Vec3 tilt(const detail::StationPair& p) {
        const SimTK::Rotation R = p.relativeRotation();
        return 0.5 * SimTK::Vec3(R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]);
    }
    bool rotates() const { return rotational_[0] != 0.0 || rotational_[1] != 0.0 || rotational_[2] != 0.0; }

    detail::StationPair stations(const SimTK::State& s) const { return {a_, b_, stationA_, stationB_, s}; }
    /// Whether the element acts between these bodies at these stations (so that a StationPair of
    /// them is its own).
    bool actsBetween(const SimTK::MobilizedBody& a, const SimTK::MobilizedBody& b, const SimTK::Vec3& sa,
                     const SimTK::Vec3& sb) const {
        return a.getMobilizedBodyIndex() == a_.getMobilizedBodyIndex() &&
               b.getMobilizedBodyIndex() == b_.getMobilizedBodyIndex() && sa == stationA_ && sb == stationB_;
    }

    // In A's axes.
    SimTK::Vec3 force(const detail::StationPair& p) const {
        const SimTK::Vec3 d = p.deflection(), rate = p.deflectionRate();
        return {axes_[0].force(d[0], rate[0]), axes_[1].force(d[1], rate[1]), axes_[2].force(d[2], rate[2])};
    }
    SimTK::Vec3 force(const SimTK::State& s) const { return force(stations(s)); }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        const detail::StationPair p = stations(s);
        // Both act at B's station (the springs' common point).
        p.applyForce(p.rotationA() * force(p), bodyForces);
        if (rotates()) {
            const SimTK::Vec3 t = tilt(p);
            p.applyTorque(p.rotationA() * SimTK::Vec3(-rotational_[0] * t[0], -rotational_[1] * t[1], -rotational_[2] * t[2]),
                          bodyForces);
        }
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        const detail::StationPair p = stations(s);
        const SimTK::Vec3 d = p.deflection();
        SimTK::Real e = 0.0;
        if (rotates()) {
            const SimTK::Vec3 t = tilt(p);
            for (int i = 0; i < 3; ++i) e += 0.5 * rotational_[i] * t[i] * t[i];
        }
        for (int i = 0; i < 3; ++i) {
            // ∫ (preload + spring) dd, by the trapezoid rule on a fine grid of the characteristic.
            const int n = 64;
            for (int k = 0; k < n; ++k) {
                const double x0 = d[i] * k / n, x1 = d[i] * (k + 1) / n;
                e += 0.5 * (axes_[i].spring(x0) + axes_[i].spring(x1) + 2 * axes_[i].preload) * (x1 - x0);
            }
        }
        return e;
    }

    SimTK::Vec3 deflection(const SimTK::State& s) const { return stations(s).deflection(); }

private:
    SimTK::MobilizedBody a_, b_;
    SimTK::Vec3 stationA_, stationB_;
    std::array<AxisCharacteristic, 3> axes_;
    std::array<double, 3> rotational_;
};

}  // namespace railwear
