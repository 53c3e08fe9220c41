#pragma once
// Rolling-contact-fatigue data set of chosen wheels of one wheelset (reference manual 16.1.1.5):
// N_r records per wheel revolution of every element's pressure and traction, as CSV rows that
// the evolution writes out with the saved steps (internal header).

#include <array>
#include <string>

#include "railwear/plugin/ContactReporter.h"
#include "railwear/plugin/WearRecorder.h"

namespace railwear::detail {

/// The CSV header of the rows: record, time, the wheelset's station, then per element of every
/// patch of the wheel its position (x along the rolling direction and η across, patch frame; the
/// strip's arc coordinate on the wheel profile) with pressure and traction on the wheel.
extern const char* const kRcfHeader;

class RcfRecorder : public ContactObserver {
public:
    /// `wheels` selects left/right; records only inside `section` (stations of the wheelset).
    RcfRecorder(std::array<bool, 2> wheels, WearSection section);

    void observe(const SimTK::State& state, const WheelRailForce& force, const PatchSet& patches,
                 double interval) override;

    /// Rows recorded since the last take(), for each side; then starts afresh (records count
    /// from 1 again).
    std::array<std::string, 2> take();

private:
    std::array<bool, 2> wheels_;
    WearSection section_;
    int records_ = 0;
    std::array<std::string, 2> rows_;
};

}  // namespace railwear::detail
