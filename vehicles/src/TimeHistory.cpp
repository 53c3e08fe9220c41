#include "railwear/vehicles/TimeHistory.h"

#include <cmath>
#include <cstdio>

namespace railwear {
namespace {

std::string header(const Vehicle& v) {
    std::string h = "time_s,s_m";
    for (const VehicleWheelset& w : v.wheelsets()) {
        const std::string p = ",ws" + w.name + "_";
        h += p + "y_mm" + p + "yaw_mrad";
        for (const char* q : {"Q", "Y", "YQ", "Fx", "Fy"})
            for (const char* side : {"left", "right"})
                h += p + q + "_" + side + (std::string(q) == "YQ" ? "" : "_kN");
    }
    return h + "\n";
}

}  // namespace

TimeHistory::TimeHistory(const Vehicle& vehicle) : vehicle_(vehicle), header_(header(vehicle)), csv_(header_) {}

void TimeHistory::sample(const SimTK::State& s) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f,%.3f", s.getTime(), vehicle_.start() + vehicle_.speed() * s.getTime());
    csv_ += buf;
    for (const VehicleWheelset& w : vehicle_.wheelsets()) {
        const WheelsetTrackGeometry& g = w.force.getGeometry(s);
        const WheelsetLoads& l = w.force.getLoads(s);
        std::snprintf(buf, sizeof buf, ",%.4f,%.4f", 1e3 * g.placement.pose.y, 1e3 * g.placement.pose.yaw);
        csv_ += buf;
        maxLateral_ = std::max(maxLateral_, std::abs(g.placement.pose.y));
        double values[5][2];
        for (int k = 0; k < 2; ++k) {
            const WheelForces& f = l.forces[k];
            const double yq = f.Q > 0.0 ? f.Y / f.Q : 0.0;
            maxYQ_ = std::max(maxYQ_, yq);
            values[0][k] = 1e-3 * f.Q;
            values[1][k] = 1e-3 * f.Y;
            values[2][k] = yq;
            values[3][k] = 1e-3 * f.creepLongitudinal;
            values[4][k] = 1e-3 * f.creepLateral;
        }
        for (auto& q : values) {
            std::snprintf(buf, sizeof buf, ",%.4f,%.4f", q[0], q[1]);
            csv_ += buf;
        }
    }
    csv_ += "\n";
}

std::string TimeHistory::take() {
    std::string out = header_;
    out.swap(csv_);
    return out;
}

TimeHistoryReporter::TimeHistoryReporter(const SimTK::System& system, TimeHistory& history, double interval)
    : SimTK::PeriodicEventReporter(interval), system_(system), history_(history) {}

void TimeHistoryReporter::handleEvent(const SimTK::State& state) const {
    SimTK::State copy = state;
    system_.realize(copy, SimTK::Stage::Dynamics);
    history_.sample(copy);
}

}  // namespace railwear
