#include "railwear/vehicles/VehicleRun.h"

#include <chrono>
#include <cstdio>

#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/vehicles/TimeHistory.h"
#include "railwear/vehicles/Vehicle.h"

namespace railwear {
namespace {

constexpr double kLeadTangent = 50.0;  // before a curve [m]

}  // namespace

std::shared_ptr<Track> makeRunTrack(const VehicleDescription& vehicle, const RunSettings& run) {
    const VehicleTrack& t = vehicle.track;
    const Profile rail = standardProfile(t.rail);
    auto track = std::make_shared<Track>(Track{TrackLayout::tangent(run.length),
                                               Rails{rail, rail, {t.gauge, t.measuringDepth, t.inclination}, {}},
                                               {}, run.trackModel, {}});
    for (RailFriction& f : track->rails.friction) f.head = f.gaugeSide = t.friction;
    if (run.radius) {
        CurveParameters c;
        c.leadTangent = kLeadTangent;
        c.entryTransition = 50.0;
        c.radius = *run.radius;
        c.cant = run.cant;
        c.exitTransition = 50.0;
        c.arc = run.length - c.leadTangent - c.entryTransition - c.exitTransition - 20.0;
        c.smoothing = 8.0;
        if (c.arc <= 0.0) throw Error("the track is too short for a curve (needs more than 170 m)", "", 0, "length");
        track->layout = TrackLayout::curves({c}, run.length, cantBase(track->rails.gauge));
    }
    track->irregularities = Irregularities::named(run.irregularities, run.length, run.seed);
    return track;
}

ContactModel RunSettings::defaultContact() {
    ContactModel m;
    m.material = {2.1e11, 0.27};
    m.kikPiotrowski.dampingRatio = 1e-3;
    return m;
}

RunResult runVehicle(const VehicleDescription& description, const RunSettings& run) {
    if (!(run.speed > 0.0)) throw Error("the speed must be positive", "", 0, "speed");
    const std::shared_ptr<Track> track = makeRunTrack(description, run);
    RailSystem system;
    // Everything behind the leading wheelset stays on the track: start 5 m in.
    const double half = 0.5 * description.bogieCentres + 3.0;
    const Vehicle vehicle(system, description, track, run.contact, half + 5.0, run.speed);
    system.system.realizeTopology();
    const double duration = (run.length - 2.0 * half - 10.0) / run.speed;
    if (duration <= 0.0) throw Error("the track is shorter than the vehicle", "", 0, "length");

    SimTK::RungeKuttaMersonIntegrator integrator(system.system);
    integrator.setAccuracy(run.accuracy);
    SimTK::TimeStepper stepper(system.system, integrator);
    stepper.initialize(vehicle.initialState());
    RunResult result;
    TimeHistory history(vehicle);
    const auto wall = std::chrono::steady_clock::now();
    try {
        for (double t = run.sampleInterval; t <= duration + 1e-9; t += run.sampleInterval) {
            stepper.stepTo(t);
            const SimTK::State& s = integrator.getState();
            system.system.realize(s, SimTK::Stage::Dynamics);
            history.sample(s);
        }
    } catch (const std::exception& e) {
        const double t = integrator.getState().getTime();
        char where[96];
        std::snprintf(where, sizeof where, "the run stopped at t = %.4f s (car body at %.2f m): ", t, vehicle.start() + run.speed * t);
        const auto derailed = vehicle.derailment(integrator.getState());
        result.failure = where + (derailed ? *derailed : std::string(e.what()));
    }
    result.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    result.csv = history.take();
    result.maxYQ = history.maxYQ();
    result.maxLateral = history.maxLateral();
    result.simulated = integrator.getState().getTime();  // less than asked where the run failed
    result.steps = integrator.getNumStepsTaken();
    result.evaluations = integrator.getNumRealizations();
    return result;
}

}  // namespace railwear
