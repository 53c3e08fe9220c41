#pragma once
/// @file
/// A wear histogram smoothed by a cubic B-spline (reference manual Figure 16.3): the worn volume
/// per unit arc length w(s)/h [m³/m] as Schoenberg's variation-diminishing B-spline
/// approximation of the bins' densities on uniform knots (each coefficient the densities
/// averaged with its basis function as the weight). It is never negative, exactly zero beyond
/// a cubic's reach (four knot intervals) from any bin that booked wear, so surfaces nothing
/// touched stay where they are, and it is scaled so that its integral is the histogram's total
/// volume exactly. Its smoothing is a kernel of standard deviation about 0.8 knot spacings.
#include <vector>

#include "railwear/wear/WearHistogram.h"

namespace railwear {

class WearDistribution {
public:
    /// @param knotSpacing distance between the B-spline knots [m]; at least one bin width.
    ///        Larger values smooth more. Default: two bin widths.
    explicit WearDistribution(const WearHistogram& histogram, double knotSpacing = 0.0);

    /// Worn volume per unit arc length at arc s [m³/m], zero outside the profile.
    double density(double s) const;
    /// ∫ density ds [m³]: the histogram's total.
    double total() const { return total_; }
    double arcLength() const { return arcLength_; }

private:
    double spline(double s) const;

    double arcLength_ = 0.0, knot_ = 0.0, scale_ = 0.0, total_ = 0.0;
    std::vector<double> coefficients_;
};

}  // namespace railwear
