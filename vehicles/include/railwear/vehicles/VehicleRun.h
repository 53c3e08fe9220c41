#pragma once
/// @file
/// One run of a vehicle along a track section at constant speed: the track from the vehicle's
/// own track data (gauge, rails, friction) and the run's layout and irregularities, the vehicle
/// built on it, integrated to the end of the section, with time histories of every wheelset
/// (lateral displacement, yaw, Q, Y, Y/Q and creep forces of each wheel) written as CSV.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "railwear/contact/WheelRailContact.h"
#include "railwear/plugin/LinearisedModes.h"
#include "railwear/track/Track.h"
#include "railwear/vehicles/VehicleDescription.h"

namespace railwear {

struct RunSettings {
    double speed = 80.0 / 3.6;   ///< [m/s]
    double length = 500.0;       ///< of the track section [m]
    std::optional<double> radius;  ///< a curve (+ left) after 50 m of tangent; none: tangent
    double cant = 0.0;           ///< of the curve [m]
    std::string irregularities = "none";  ///< none, good, bad, erri-low, erri-high, fra1 … fra6
    std::uint64_t seed = 1;
    double sampleInterval = 5e-3;  ///< time-history sampling [s]
    double accuracy = 1e-4;        ///< integrator (Runge-Kutta-Merson) relative accuracy
    TrackModel trackModel = TrackModel::RigidRails;
    /// Kik-Piotrowski with the reference manual's sample values (E 2.1e11 Pa, ν 0.27, 5 mm
    /// strips, 20 × 20, ε 0.55, damping ratio 0.001 s).
    ContactModel contact = defaultContact();
    static ContactModel defaultContact();
};

/// The track section of a run for the vehicle's track data.
std::shared_ptr<Track> makeRunTrack(const VehicleDescription& vehicle, const RunSettings& run);

struct RunResult {
    double simulated = 0.0;  ///< [s]
    double wall = 0.0;       ///< [s]
    double realTimeFactor() const { return simulated / wall; }
    double maxYQ = 0.0;          ///< over all wheels and samples
    double maxLateral = 0.0;     ///< largest |y| of any wheelset [m]
    long steps = 0, evaluations = 0;  ///< integrator steps and right-hand-side evaluations
    std::string csv;             ///< the time histories (header line first)
    /// Why the run stopped early (a wheel off the contact table, an integrator failure), with
    /// the time and station; empty if it reached the end. The histories run up to there.
    std::string failure;
};

/// Runs the vehicle from the start of the track until its leading wheelset is 5 m before the
/// end. @throws Error on bad settings
RunResult runVehicle(const VehicleDescription& vehicle, const RunSettings& run);

/// A mode of the running vehicle (LinearisedModes.h) and the bodies that carry it.
struct VehicleMode {
    LinearisedMode mode;
    /// e.g. "wheelset 1 spin 61 %, wheelset 2 spin 36 %": body, mobility (roll, pitch or, for a
    /// wheelset, spin, yaw about Ground x, y, z; longitudinal, lateral, vertical along them —
    /// track axes on the tangent) and share.
    std::string carriedBy;
};

/// The vehicle's linearised modes `settle` seconds into the run (from the start's static
/// equilibrium, the steady running there), by decreasing |λ|, without the zero modes of
/// coordinates the forces ignore (|λ| < 1e-3/s: the station, the wheels' spin angle).
/// @throws Error on bad settings, or if the run fails before `settle`
std::vector<VehicleMode> vehicleModes(const VehicleDescription& vehicle, const RunSettings& run, double settle);

}  // namespace railwear
