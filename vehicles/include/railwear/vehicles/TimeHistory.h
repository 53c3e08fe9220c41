#pragma once
/// @file
/// The time histories of a vehicle run (the reference manual's "list of variables"): per sample
/// the time and the car body's station, then per wheelset its lateral displacement and yaw in
/// the track frame and, for the left and the right wheel, the vertical and lateral wheel-rail
/// forces Q and Y, the derailment quotient Y/Q and the longitudinal and lateral creep forces.
/// SI inside; the CSV has mm, mrad and kN (its header names each column with its unit).
/// Y is the lateral force the wheel puts on its rail, positive towards the field side (as in a
/// flange contact); see WheelForces.

#include <Simbody.h>

#include <string>

#include "railwear/vehicles/Vehicle.h"

namespace railwear {

class TimeHistory {
public:
    /// The vehicle must outlive the history.
    explicit TimeHistory(const Vehicle& vehicle);

    /// Appends the row of `state`, realized to Stage::Dynamics.
    void sample(const SimTK::State& state);

    /// The header line, then one row per sample.
    const std::string& csv() const { return csv_; }
    /// The rows so far (with the header); starts afresh with the header only.
    std::string take();

    /// Over all wheels and every sample since construction (take() does not reset them).
    double maxYQ() const { return maxYQ_; }
    double maxLateral() const { return maxLateral_; }  ///< largest |y| of any wheelset [m]

private:
    const Vehicle& vehicle_;
    std::string header_, csv_;
    double maxYQ_ = 0.0, maxLateral_ = 0.0;
};

/// Samples a TimeHistory every `interval` seconds of simulated time (a Simbody event reporter;
/// add it to `system` before realizeTopology()). Reporters see the state realized to Velocity
/// only: the sample is taken from a copy realized to Dynamics, so the run itself is untouched.
/// The history must outlive the System.
class TimeHistoryReporter : public SimTK::PeriodicEventReporter {
public:
    TimeHistoryReporter(const SimTK::System& system, TimeHistory& history, double interval);
    void handleEvent(const SimTK::State& state) const override;

private:
    const SimTK::System& system_;
    TimeHistory& history_;
};

}  // namespace railwear
