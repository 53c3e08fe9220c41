#pragma once
// Rolling-contact-fatigue data sets (reference manual 16.1.1.5 and 16.2): every element's
// pressure and traction of the contact patches of one wheelset, as CSV rows that the evolutions
// write out with their saved results (internal header).
// - Wheel data sets: a record at every observation inside the wear section (the reporter's
//   interval gives N_r records per wheel revolution).
// - Rail data sets: a record as the wheelset passes each of N rail sections, the centres of N
//   equal parts of the wear section (the first observation at or past the section).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "railwear/plugin/ContactReporter.h"
#include "railwear/plugin/WearRecorder.h"

namespace railwear::detail {

/// The CSV headers of the rows. Per element of every patch: its position (x along the rolling
/// direction and η across, patch frame; the strip's arc coordinate on the wheel's or the rail's
/// profile) with pressure and traction on that body (on the rail: opposite to the wheel's).
extern const char* const kWheelRcfHeader;  // record, time, the wheelset's station, …
extern const char* const kRailRcfHeader;   // section, its station, the wheelset (1-based), time, …

class RcfRecorder : public ContactObserver {
public:
    /// Records of the wheels `sides` (left, right) inside `section` (stations of the wheelset).
    static std::unique_ptr<RcfRecorder> wheels(std::array<bool, 2> sides, WearSection section);
    /// Records of the rails `sides` under wheelset `wheelset` (0-based) at `count` sections.
    static std::unique_ptr<RcfRecorder> rails(std::array<bool, 2> sides, WearSection section, int count, int wheelset);

    void observe(const SimTK::State& state, const WheelRailForce& force, const PatchSet& patches,
                 double interval) override;

    /// Rows recorded since the last take(), for each side; then starts afresh (records and
    /// sections count from 1 again).
    std::array<std::string, 2> take();

private:
    RcfRecorder(bool rail, std::array<bool, 2> sides, WearSection section, int count, int wheelset);
    // Appends the rows of `patches` on the chosen sides, each after `prefix`.
    void record(const char* prefix, const PatchSet& patches);

    bool rail_;
    std::array<bool, 2> sides_;
    WearSection section_;
    int count_, wheelset_;
    int records_ = 0;  // wheel records so far; rail sections passed so far
    std::array<std::string, 2> rows_;
};

}  // namespace railwear::detail
