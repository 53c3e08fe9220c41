#include "RcfRecorder.h"

#include <cstdio>

namespace railwear::detail {

const char* const kRcfHeader =
    "record,time_s,station_m,patch,normal_force_N,wheel_arc_mm,x_mm,eta_mm,pressure_MPa,traction_x_MPa,traction_eta_MPa\n";

RcfRecorder::RcfRecorder(std::array<bool, 2> wheels, WearSection section) : wheels_(wheels), section_(section) {}

void RcfRecorder::observe(const SimTK::State& state, const WheelRailForce& force, const PatchSet& patches,
                          double) {
    const double s = force.getGeometry(state).placement.s;
    if (s < section_.begin || s > section_.end) return;
    ++records_;
    char b[256];
    for (int i = 0; i < patches.count; ++i) {
        const ContactPatch& p = patches.patches[i];
        const int side = static_cast<int>(p.side);
        if (!wheels_[side]) continue;
        for (int j = 0; j < p.strips; ++j)
            for (int k = 0; k < p.elementsPerStrip; ++k) {
                const int e = p.index(j, k);
                std::snprintf(b, sizeof b, "%d,%.6f,%.4f,%d,%.1f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f\n", records_,
                              state.getTime(), s, i, p.normalForce, 1e3 * p.stripWheelArc[j], 1e3 * p.elementX(j, k),
                              1e3 * p.stripEta[j], 1e-6 * p.pressure[e], 1e-6 * p.tractionX[e],
                              1e-6 * p.tractionEta[e]);
                rows_[side] += b;
            }
    }
}

std::array<std::string, 2> RcfRecorder::take() {
    std::array<std::string, 2> out;
    out.swap(rows_);
    records_ = 0;
    return out;
}

}  // namespace railwear::detail
