#include "railwear/vehicles/VehicleDescription.h"

namespace railwear {

double vehicleMass(const VehicleDescription& v) {
    const double bogie = std::visit(
        [](const auto& b) {
            if constexpr (std::is_same_v<std::decay_t<decltype(b)>, TwoAxleBogieData>) return b.frame.mass;
            else return b.bolster.mass + 2.0 * b.sideFrame.mass;
        },
        v.bogie);
    return v.carBody.mass + 2.0 * bogie + 4.0 * v.wheelset.body.mass;
}

double halfWheelsetSpread(const VehicleDescription& v) {
    const double wheelbase = std::visit([](const auto& b) { return b.wheelbase; }, v.bogie);
    return 0.5 * (v.bogieCentres + wheelbase);
}

}  // namespace railwear
