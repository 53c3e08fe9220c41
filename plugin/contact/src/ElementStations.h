#pragma once
// Where the elements of a strip sit (internal header): element k of n has its centre at
// x/a = 1 − (2k + 1)/n (leading edge first, ContactPatch.h), where the elliptic pressure profile
// is √(1 − (x/a)²). They depend on n alone, and Kik-Piotrowski and FASTSIM need them for every
// patch: tabulated once for every n up to kMaxElementsPerStrip.

#include <array>

#include "railwear/contact/ContactPatch.h"

namespace railwear::detail {

struct ElementStations {
    int count = 0;                                  ///< elements per strip
    std::array<double, kMaxElementsPerStrip> xf;    ///< x/a at element centres
    std::array<double, kMaxElementsPerStrip> root;  ///< √(1 − xf²)
    double rootSum = 0.0;                           ///< Σ root
};

/// The stations of a strip of `elements` elements, 1 ≤ elements ≤ kMaxElementsPerStrip (built on
/// first use, thread-safe static initialisation).
const ElementStations& elementStations(int elements);

}  // namespace railwear::detail
