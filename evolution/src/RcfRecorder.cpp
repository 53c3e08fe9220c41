#include "RcfRecorder.h"

#include <cstdio>

namespace railwear::detail {

const char* const kWheelRcfHeader =
    "record,time_s,station_m,patch,normal_force_N,wheel_arc_mm,x_mm,eta_mm,pressure_MPa,traction_x_MPa,traction_eta_MPa\n";
const char* const kRailRcfHeader =
    "section,section_station_m,wheelset,time_s,patch,normal_force_N,rail_arc_mm,x_mm,eta_mm,pressure_MPa,"
    "traction_x_MPa,traction_eta_MPa\n";

std::unique_ptr<RcfRecorder> RcfRecorder::wheels(std::array<bool, 2> sides, WearSection section) {
    return std::unique_ptr<RcfRecorder>(new RcfRecorder(false, sides, section, 0, 0));
}

std::unique_ptr<RcfRecorder> RcfRecorder::rails(std::array<bool, 2> sides, WearSection section, int count,
                                                int wheelset) {
    return std::unique_ptr<RcfRecorder>(new RcfRecorder(true, sides, section, count, wheelset));
}

RcfRecorder::RcfRecorder(bool rail, std::array<bool, 2> sides, WearSection section, int count, int wheelset)
    : rail_(rail), sides_(sides), section_(section), count_(count), wheelset_(wheelset) {}

void RcfRecorder::observe(const SimTK::State& state, const WheelRailForce& force, const PatchSet& patches,
                          double) {
    const double s = force.getGeometry(state).placement.s;
    char prefix[96];
    if (!rail_) {
        if (s < section_.begin || s > section_.end) return;
        std::snprintf(prefix, sizeof prefix, "%d,%.6f,%.4f,", ++records_, state.getTime(), s);
        record(prefix, patches);
        return;
    }
    const double spacing = (section_.end - section_.begin) / count_;
    // Sections passed since the last observation (one, where the sampling is fine enough).
    for (; records_ < count_ && s >= section_.begin + (records_ + 0.5) * spacing; ++records_) {
        std::snprintf(prefix, sizeof prefix, "%d,%.4f,%d,%.6f,", records_ + 1,
                      section_.begin + (records_ + 0.5) * spacing, wheelset_ + 1, state.getTime());
        record(prefix, patches);
    }
}

void RcfRecorder::record(const char* prefix, const PatchSet& patches) {
    const double sign = rail_ ? -1.0 : 1.0;  // tractions on the rail are the wheel's, reversed
    char b[224];
    for (int i = 0; i < patches.count; ++i) {
        const ContactPatch& p = patches.patches[i];
        const int side = static_cast<int>(p.side);
        if (!sides_[side]) continue;
        for (int j = 0; j < p.strips; ++j)
            for (int k = 0; k < p.elementsPerStrip; ++k) {
                const int e = p.index(j, k);
                std::snprintf(b, sizeof b, "%s%d,%.1f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f\n", prefix, i, p.normalForce,
                              1e3 * (rail_ ? p.stripRailArc[j] : p.stripWheelArc[j]), 1e3 * p.elementX(j, k),
                              1e3 * p.stripEta[j], 1e-6 * p.pressure[e], sign * 1e-6 * p.tractionX[e],
                              sign * 1e-6 * p.tractionEta[e]);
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
