#include "railwear/vehicles/SuspensionElement.h"

#include <cmath>

#include "SuspensionElementImplementation.h"

namespace railwear {

double AxisCharacteristic::spring(double d) const {
    if (oneSided * d < 0.0) return 0.0;
    const double magnitude = std::abs(d) - clearance;
    if (magnitude <= 0.0) return 0.0;
    const double f = breakpoint > 0.0 && magnitude > breakpoint
                         ? stiffness * breakpoint + stiffness2 * (magnitude - breakpoint)
                         : stiffness * magnitude;
    return std::copysign(f, d);
}

double AxisCharacteristic::force(double d, double rate) const {
    // A stop damps only while it is in contact.
    const bool engaged = (oneSided != 0 || clearance > 0.0) ? spring(d) != 0.0 : true;
    return -(preload + spring(d) + (engaged ? damping * rate : 0.0));
}

SuspensionElement::SuspensionElement(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& a,
                                     const SimTK::MobilizedBody& b, const SimTK::Vec3& stationA,
                                     const SimTK::Vec3& stationB,
                                     const std::array<AxisCharacteristic, 3>& axes,
                                     const std::array<double, 3>& rotationalStiffness)
    : SimTK::Force::Custom(forces, new Implementation(a, b, stationA, stationB, axes, rotationalStiffness)) {}

const SuspensionElement::Implementation& SuspensionElement::impl() const {
    return dynamic_cast<const Implementation&>(getImplementation());
}

SimTK::Vec3 SuspensionElement::getDeflection(const SimTK::State& s) const { return impl().deflection(s); }
SimTK::Vec3 SuspensionElement::getForce(const SimTK::State& s) const { return impl().force(s); }

}  // namespace railwear
