#pragma once
/// @file
/// A wear histogram smoothed by a cubic B-spline (reference manual Figure 16.3): the worn volume
/// per unit arc length w(s)/h [m³/m] as a least-squares fit of the bins' densities on uniform
/// knots. Where the fit undershoots below zero it is cut to zero (wear never adds material), and
/// it is zero beyond two knot intervals from any bin that booked wear (the fit's faint ringing
/// would otherwise move surfaces nothing touched); the result is scaled so that its integral is
/// the histogram's total volume exactly.

#include <vector>

#include "railwear/wear/WearHistogram.h"

namespace railwear {

class WearDistribution {
public:
    /// @param knotSpacing distance between the B-spline knots [m]; at least one bin width.
    ///        Larger values smooth more. Default: four bin widths.
    explicit WearDistribution(const WearHistogram& histogram, double knotSpacing = 0.0);

    /// Worn volume per unit arc length at arc s [m³/m], zero outside the profile.
    double density(double s) const;
    /// ∫ density ds [m³]: the histogram's total.
    double total() const { return total_; }
    double arcLength() const { return arcLength_; }

private:
    double spline(double s) const;
    double cut(double s) const;  // the spline, zero below zero and beyond the booked bins' reach

    double arcLength_ = 0.0, knot_ = 0.0, scale_ = 0.0, total_ = 0.0;
    std::vector<double> coefficients_;
    std::vector<bool> reached_;  // per knot interval: within two intervals of booked wear
};

}  // namespace railwear
