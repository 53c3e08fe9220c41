#pragma once
/// @file
/// A watch on the largest wear depth of successive wear steps. The mileage scaling of a wear
/// step (reference manual 16.11) assumes the small, steady wear of a run that rolls as it
/// should; a step that wears many times deeper than the steps before it is a burst, most often a
/// run that chattered or slid where its contact geometry jumps, and it scales into the profile
/// all the same. The watch says so, so that a run does not carry such a step silently.

#include <deque>
#include <optional>

namespace railwear {

/// Flags a wear step whose largest depth exceeds `ratio` times the median of the last
/// `history` steps' (once it has seen `least` of them) and `floor`. Depths in metres.
/// Deterministic: the same depths give the same flags.
class WearBurstWatch {
public:
    struct Options {
        double ratio = 20.0;
        int history = 20;
        int least = 5;
        double floor = 1e-6;  ///< shallower steps are never a burst [m]
    };
    WearBurstWatch() : WearBurstWatch(Options{}) {}
    explicit WearBurstWatch(Options options) : options_(options) {}

    struct Burst {
        double ratio = 0.0;   ///< the step's depth over the median
        double median = 0.0;  ///< of the steps before it
    };
    /// Notes the next step's largest depth; a burst if it is one. Bursts enter the history too:
    /// a lasting change of the wear rate is flagged only until it is half the history.
    std::optional<Burst> next(double depth);

private:
    Options options_;
    std::deque<double> recent_;
};

}  // namespace railwear
