#pragma once
/// @file
/// Wear accumulation in a running simulation: a ContactObserver that books the wear of every
/// sampled contact element into one histogram per wheel and per rail (WearHistogram.h), with
/// the wear model chosen for wheels and for rails, while the wheelset's station lies within the
/// wear section [begin, end]. Each sample stands for the interval it is given.

#include <array>
#include <memory>

#include "railwear/plugin/ContactReporter.h"
#include "railwear/wear/WearHistogram.h"

namespace railwear {

/// Stations of a wear section [m].
struct WearSection {
    double begin = 0.0, end = 1e300;
};

class WearRecorder : public ContactObserver {
public:
    /// Histograms over the force's current wheel and rail profiles, bins `width` [m] wide. A
    /// null model leaves that surface unbooked (a wheel-wear run needs no rail wear). The models
    /// must outlive the recorder.
    WearRecorder(const WheelRailForce& force, const WearModel* wheelModel, const WearModel* railModel,
                 double width = 1e-3, WearSection section = {});

    void observe(const SimTK::State& state, const WheelRailForce& force, const PatchSet& patches,
                 double interval) override;
    /// Whether a sample at `state` is booked (the wheelset inside the wear section): where not,
    /// a caller need not solve the patches. Stage::Position needed.
    bool books(const SimTK::State& state, const WheelRailForce& force) const;

    const WearHistogram& wheel(Side side) const { return wheels_[static_cast<int>(side)]; }
    const WearHistogram& rail(Side side) const { return rails_[static_cast<int>(side)]; }
    /// Distance run inside the wear section so far [m].
    double distance() const { return distance_; }
    /// Starts again (after the profiles have been updated): new binning, zero wear.
    void reset(const WheelRailForce& force);

private:
    const WearModel* wheelModel_;
    const WearModel* railModel_;
    double width_;
    WearSection section_;
    std::array<WearHistogram, 2> wheels_, rails_;
    double distance_ = 0.0;
};

}  // namespace railwear
