#include "ElementStations.h"

#include <cmath>
#include <string>

#include "railwear/contact/Error.h"

namespace railwear::detail {
namespace {

std::array<ElementStations, kMaxElementsPerStrip> tabulate() {
    std::array<ElementStations, kMaxElementsPerStrip> table{};
    for (int n = 1; n <= kMaxElementsPerStrip; ++n) {
        ElementStations& s = table[n - 1];
        s.count = n;
        for (int k = 0; k < n; ++k) {
            s.xf[k] = 1.0 - (2.0 * k + 1.0) / n;
            s.root[k] = std::sqrt(1.0 - s.xf[k] * s.xf[k]);
            s.rootSum += s.root[k];
        }
    }
    return table;
}

}  // namespace

const ElementStations& elementStations(int elements) {
    if (elements < 1 || elements > kMaxElementsPerStrip)
        throw Error("a contact patch needs 1 to " + std::to_string(kMaxElementsPerStrip) + " elements per strip, not " +
                    std::to_string(elements));
    static const std::array<ElementStations, kMaxElementsPerStrip> table = tabulate();
    return table[elements - 1];
}

}  // namespace railwear::detail
