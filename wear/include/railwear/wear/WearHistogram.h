#pragma once
/// @file
/// The histogram of worn volume along a profile's arc coordinate (reference manual Figure 16.3):
/// bins of the "width of wear accumulation interval" h over the profile's arc length, one
/// histogram per wheel and per rail. Contact elements are booked to the bin of their strip's
/// arc coordinate on that profile (ContactPatch::stripWheelArc / stripRailArc).

#include <vector>

#include "railwear/contact/ContactPatch.h"
#include "railwear/wear/WearModel.h"

namespace railwear {

enum class WornSurface { Wheel, Rail };

class WearHistogram {
public:
    /// Bins of width `width` [m] from arc 0 to `arcLength` [m] (the last one may be narrower
    /// in the profile, not in the histogram: its width is h like the others).
    WearHistogram(double arcLength, double width = 1e-3);

    /// Books `volume` [m³] at arc coordinate `arc` [m] (clamped to the profile).
    void add(double arc, double volume);
    /// Books the wear of every element of `patch` over `duration` [s] with `model` to the
    /// surface's arc coordinates (eq. 16.6/16.7 summed along each strip). Returns the volume.
    double add(const ContactPatch& patch, const WearModel& model, double duration, WornSurface surface);
    /// this += weight × other (same binning).
    void add(const WearHistogram& other, double weight);
    /// The same volumes on a profile of another arc length, such as the profile a histogram was
    /// booked on worn since by micrometres (contact tables that lag the profiles): each bin's
    /// volume goes to the bin that holds its centre stretched in proportion. Keeps the total
    /// exactly; the bin count follows the new length.
    WearHistogram stretchedTo(double arcLength) const;
    void scale(double factor);
    void clear();

    double width() const { return width_; }
    double arcLength() const { return arcLength_; }
    std::size_t bins() const { return volumes_.size(); }
    /// Arc coordinate of the centre of bin i [m].
    double centre(std::size_t i) const { return (static_cast<double>(i) + 0.5) * width_; }
    const std::vector<double>& volumes() const { return volumes_; }
    double total() const;
    /// The largest volume of any one bin [m³].
    double largest() const;

private:
    double arcLength_, width_;
    std::vector<double> volumes_;
};

}  // namespace railwear
