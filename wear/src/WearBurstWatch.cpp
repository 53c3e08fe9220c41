#include "railwear/wear/WearBurstWatch.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace railwear {

std::optional<WearBurstWatch::Burst> WearBurstWatch::next(double depth) {
    std::optional<Burst> burst;
    if (static_cast<int>(recent_.size()) >= options_.least && depth > options_.floor) {
        std::vector<double> sorted(recent_.begin(), recent_.end());
        const auto middle = sorted.begin() + sorted.size() / 2;
        std::nth_element(sorted.begin(), middle, sorted.end());
        const double median = *middle;
        if (depth > options_.ratio * median) burst = Burst{median > 0.0 ? depth / median : HUGE_VAL, median};
    }
    recent_.push_back(depth);
    if (static_cast<int>(recent_.size()) > options_.history) recent_.pop_front();
    return burst;
}

}  // namespace railwear
