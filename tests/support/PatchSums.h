#pragma once
// A quantity summed over the patches of one wheel: what the contact tests compare between two
// solutions of the same pose.

#include "railwear/contact/WheelRailContact.h"

namespace railwear::test {

inline double sideSum(const PatchSet& set, Side side, double ContactPatch::*field) {
    double total = 0.0;
    for (int k = 0; k < set.count; ++k)
        if (set.patches[k].side == side) total += set.patches[k].*field;
    return total;
}

}  // namespace railwear::test
