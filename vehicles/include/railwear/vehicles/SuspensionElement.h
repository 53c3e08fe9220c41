#pragma once
/// @file
/// A suspension element between two bodies: three independent spring-dampers along the axes of
/// body A, acting between a station on A and a station on B that coincide in the nominal
/// (static) configuration. Each axis has its own characteristic: a preload (the static force,
/// so that the nominal configuration is the equilibrium), a linear or bilinear stiffness, an
/// optional clearance within which the spring carries nothing (a bump stop), and viscous
/// damping. The force on B is F = −(preload + spring(d) + c·ḋ) per axis, d the displacement of
/// B's station from A's in A's axes; A gets the opposite at the same point. Primary and
/// secondary springs, bearing adapters, spring sets, centre bowls, bump stops and side bearers
/// are all made of it.

#include <Simbody.h>

#include <array>

namespace railwear {

/// Force of one axis as a function of its deflection d [m] and rate ḋ [m/s], SI units.
struct AxisCharacteristic {
    double preload = 0.0;     ///< force at d = 0 [N], positive pushing B towards −axis
    double stiffness = 0.0;   ///< [N/m] within the first range
    double damping = 0.0;     ///< [N·s/m]
    double clearance = 0.0;   ///< |d| below this carries no spring force [m] (bump stops)
    double breakpoint = 0.0;  ///< beyond |d| − clearance > breakpoint the stiffness is stiffness2 (0: linear)
    double stiffness2 = 0.0;  ///< [N/m]
    /// A one-sided stop: +1 carries force only for d > clearance, −1 only for d < −clearance
    /// (a side bearer closing as B rises towards A is +1 on z); 0 for both directions.
    int oneSided = 0;

    /// Spring force (without the preload and damping) at deflection d.
    double spring(double d) const;
    /// Total force F(d, ḋ) on B along the axis, opposing the deflection.
    double force(double d, double rate) const;
};

class SuspensionElement : public SimTK::Force::Custom {
public:
    /// @param stationA, stationB the element's point on each body [m], body frames; they
    ///        coincide in the nominal configuration
    /// @param rotationalStiffness about A's x, y, z [N·m/rad]
    SuspensionElement(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& a,
                      const SimTK::MobilizedBody& b, const SimTK::Vec3& stationA,
                      const SimTK::Vec3& stationB, const std::array<AxisCharacteristic, 3>& axes,
                      const std::array<double, 3>& rotationalStiffness = {});
    SuspensionElement() = default;

    /// Deflection of B's station from A's in A's axes [m].
    SimTK::Vec3 getDeflection(const SimTK::State& state) const;
    /// Force on B in A's axes [N].
    SimTK::Vec3 getForce(const SimTK::State& state) const;

private:
    // A friction damper whose normal element acts at its own stations reads the normal force
    // from the stations it has already read (FrictionDamper.cpp).
    friend class FrictionDamper;
    class Implementation;
    const Implementation& impl() const;
};

}  // namespace railwear
