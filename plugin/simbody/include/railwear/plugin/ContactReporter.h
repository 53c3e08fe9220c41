#pragma once
/// @file
/// Sampling of the contact patches during a simulation, for whoever needs the element data
/// (wear accumulation, rolling contact fatigue, plots) without the force element knowing who.

#include <Simbody.h>

#include "railwear/plugin/WheelRailForce.h"

namespace railwear {

/// Receives the patches of one wheelset at regular intervals.
class ContactObserver {
public:
    virtual ~ContactObserver() = default;
    /// `patches` hold every element's pressure, traction, slip, power density and profile arc
    /// coordinates at `state`; the sample stands for `interval` seconds of the run.
    virtual void observe(const SimTK::State& state, const WheelRailForce& force,
                         const PatchSet& patches, double interval) = 0;
};

/// A Simbody event reporter calling an observer every `interval` seconds of simulated time.
/// Unless the integrator's interpolation is off, the state is one Simbody interpolates, copies
/// and realizes for the report (its cost can exceed a step's: where a sample per step will do,
/// observe the integrator's own steps instead, as the wear evolutions do). Add it to the System
/// before realizeTopology().
class ContactReporter : public SimTK::PeriodicEventReporter {
public:
    /// The force and the observer must outlive the System.
    ContactReporter(const WheelRailForce& force, ContactObserver& observer, double interval);
    void handleEvent(const SimTK::State& state) const override;

private:
    const WheelRailForce& force_;
    ContactObserver& observer_;
    mutable PatchSet patches_;  // reused between samples (one System per thread)
};

}  // namespace railwear
