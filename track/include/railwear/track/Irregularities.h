#pragma once
/// @file
/// Track irregularities along a track section: the deviations of the two rails from their design
/// position, sampled at a uniform step and interpolated (cubic, C¹).
///
/// Channels [m], in the track frame (y to the left, z up):
/// - alignment: mean lateral displacement of the rails, positive to the left;
/// - level: mean vertical displacement, positive up;
/// - cross-level: height of the left rail minus height of the right rail;
/// - gauge: deviation of the gauge, positive when wider.
/// Per rail: lateral = alignment ± gauge/2 and vertical = level ± cross-level/2 (+ for the left
/// rail). Both descriptions are accepted from files.
///
/// CSV file (comma-separated, '#' comment lines, one header line naming the columns):
///   s_m,alignment_mm,level_mm,crosslevel_mm,gauge_mm
/// or
///   s_m,left_lateral_mm,left_vertical_mm,right_lateral_mm,right_vertical_mm
/// with s strictly increasing. Non-uniform samples are resampled linearly to the smallest step.
///
/// The irregularities fade in over a given length from their start (the reference manual's
/// "smoothing irregularities") and fade out over the same length at their end, so that a vehicle
/// never meets a step; beyond the data the track is smooth.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "railwear/contact/WheelsetGeometry.h"
#include "railwear/track/IrregularitySpectrum.h"

namespace railwear {

/// Displacement of one rail from its design position, track frame [m].
struct RailDeviation {
    double lateral = 0.0;   ///< positive to the left
    double vertical = 0.0;  ///< positive up
};

/// How a synthetic realisation is generated.
struct IrregularityGeneration {
    double start = 0.0;      ///< s of the first sample [m]
    double length = 1000.0;  ///< covered length [m]
    double step = 0.05;      ///< sample spacing [m]; at most a quarter of the shortest wavelength
    double fadeIn = 20.0;    ///< [m]
    std::uint64_t seed = 1;
    /// Wavelength band [m]; zero takes the spectrum's own band.
    double shortestWavelength = 0.0, longestWavelength = 0.0;
};

class Irregularities {
public:
    /// Perfectly smooth track.
    Irregularities() = default;

    /// A realisation of `spectrum` as a sum of harmonics with uniformly spaced frequencies over
    /// the wavelength band and phases from a seeded Mersenne twister (the same on every machine):
    /// x(s) = Σ √(2·S(Ω_k)·ΔΩ)·cos(Ω_k·s + φ_k), channels independent. The sum is evaluated by
    /// an inverse FFT on the sample grid, ΔΩ = 2π/period with the period at least the length.
    /// @throws Error if the step does not resolve the shortest wavelength
    static Irregularities generate(const IrregularitySpectrum& spectrum,
                                   const IrregularityGeneration& options);

    /// By spectrum name (IrregularitySpectrum::byName), none for "none": what runs and projects
    /// name, over `length` [m] with `seed`.
    static Irregularities named(const std::string& spectrum, double length, std::uint64_t seed);

    /// Reads the CSV format above; `fadeIn` [m] as for generated irregularities.
    /// @throws Error naming the file and line of bad data
    static Irregularities read(const std::string& path, double fadeIn = 0.0);

    /// Writes the channels in the CSV format above (mm), atomically.
    void write(const std::string& path) const;

    bool empty() const { return samples_ == 0; }
    double start() const { return start_; }
    double end() const { return start_ + step_ * static_cast<double>(samples_ > 0 ? samples_ - 1 : 0); }
    double step() const { return step_; }

    /// One channel at s [m].
    double at(IrregularityChannel channel, double s) const;
    /// Deviation of one rail at s [m].
    RailDeviation rail(Side side, double s) const;

    /// Multiplies the lateral (alignment, gauge) and vertical (level, cross-level) channels, as
    /// the reference manual's "Factor Y" and "Factor Z".
    void scale(double lateral, double vertical);

private:
    Irregularities(double start, double step, std::array<std::vector<double>, 4> channels,
                   double fadeIn);

    double start_ = 0.0, step_ = 1.0;
    std::size_t samples_ = 0;
    std::array<std::vector<double>, 4> channels_;  // indexed by IrregularityChannel
};

}  // namespace railwear
