#include "railwear/plugin/WearRecorder.h"

namespace railwear {
namespace {

WearHistogram wheelHistogram(const WheelRailForce& f, Side s, double width) {
    return WearHistogram(f.getContact().geometry().wheel(s).profile().length(), width);
}
WearHistogram railHistogram(const WheelRailForce& f, Side s, double width) {
    return WearHistogram(f.getContact().geometry().rail(s).profile().length(), width);
}

}  // namespace

WearRecorder::WearRecorder(const WheelRailForce& force, const WearModel* wheelModel,
                           const WearModel* railModel, double width, WearSection section)
    : wheelModel_(wheelModel),
      railModel_(railModel),
      width_(width),
      section_(section),
      wheels_{wheelHistogram(force, Side::Left, width), wheelHistogram(force, Side::Right, width)},
      rails_{railHistogram(force, Side::Left, width), railHistogram(force, Side::Right, width)} {}

void WearRecorder::reset(const WheelRailForce& force) {
    for (Side s : {Side::Left, Side::Right}) {
        wheels_[static_cast<int>(s)] = wheelHistogram(force, s, width_);
        rails_[static_cast<int>(s)] = railHistogram(force, s, width_);
    }
    distance_ = 0.0;
}

void WearRecorder::observe(const SimTK::State& state, const WheelRailForce& force,
                           const PatchSet& patches, double interval) {
    if (!books(state, force)) return;
    for (int i = 0; i < patches.count; ++i) {
        const ContactPatch& p = patches.patches[i];
        const int k = static_cast<int>(p.side);
        if (wheelModel_) wheels_[k].add(p, *wheelModel_, interval, WornSurface::Wheel);
        if (railModel_) rails_[k].add(p, *railModel_, interval, WornSurface::Rail);
    }
    distance_ += force.getWheelset().getBodyOriginVelocity(state).norm() * interval;
}

bool WearRecorder::books(const SimTK::State& state, const WheelRailForce& force) const {
    const double s = force.getGeometry(state).placement.s;
    return s >= section_.begin && s <= section_.end;
}

}  // namespace railwear
