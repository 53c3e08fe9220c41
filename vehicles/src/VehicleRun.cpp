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
constexpr double kZeroMode = 1e-3;     // |λ| below which a mode is a coordinate the forces ignore [1/s]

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

namespace {

// The run's track and the vehicle built on it at its start, in static equilibrium.
struct RunModel {
    std::shared_ptr<Track> track;
    RailSystem system;
    std::unique_ptr<Vehicle> vehicle;
    double duration = 0.0;  // until the leading wheelset is 5 m before the end [s]

    RunModel(const VehicleDescription& description, const RunSettings& run) : track(makeRunTrack(description, run)) {
        if (!(run.speed > 0.0)) throw Error("the speed must be positive", "", 0, "speed");
        // Everything behind the leading wheelset stays on the track: start 5 m in.
        const double half = 0.5 * description.bogieCentres + 3.0;
        vehicle = std::make_unique<Vehicle>(system, description, track, run.contact, half + 5.0, run.speed);
        system.system.realizeTopology();
        duration = (run.length - 2.0 * half - 10.0) / run.speed;
        if (duration <= 0.0) throw Error("the track is shorter than the vehicle", "", 0, "length");
    }

    // Why the integration stopped at `state`, with the time and station.
    std::string failure(const SimTK::State& state, const std::exception& e) const {
        char where[96];
        std::snprintf(where, sizeof where, "the run stopped at t = %.4f s (car body at %.2f m): ", state.getTime(),
                      vehicle->start() + vehicle->speed() * state.getTime());
        const auto derailed = vehicle->derailment(state);
        return where + (derailed ? *derailed : std::string(e.what()));
    }
};

std::string mobilityName(bool wheelset, int k) {
    static const char* const names[6] = {"roll", "pitch", "yaw", "longitudinal", "lateral", "vertical"};
    return wheelset && k == 1 ? "spin" : names[k];
}

}  // namespace

RunResult runVehicle(const VehicleDescription& description, const RunSettings& run) {
    RunModel model(description, run);
    SimTK::RungeKuttaMersonIntegrator integrator(model.system.system);
    integrator.setAccuracy(run.accuracy);
    SimTK::TimeStepper stepper(model.system.system, integrator);
    stepper.initialize(model.vehicle->initialState());
    RunResult result;
    TimeHistory history(*model.vehicle);
    const auto wall = std::chrono::steady_clock::now();
    try {
        for (double t = run.sampleInterval; t <= model.duration + 1e-9; t += run.sampleInterval) {
            stepper.stepTo(t);
            const SimTK::State& s = integrator.getState();
            model.system.system.realize(s, SimTK::Stage::Dynamics);
            history.sample(s);
        }
    } catch (const std::exception& e) {
        result.failure = model.failure(integrator.getState(), e);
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

std::vector<VehicleMode> vehicleModes(const VehicleDescription& description, const RunSettings& run, double settle) {
    RunModel model(description, run);
    if (!(settle >= 0.0) || settle > model.duration) throw Error("the settling time must lie within the run", "", 0, "settle");
    SimTK::RungeKuttaMersonIntegrator integrator(model.system.system);
    integrator.setAccuracy(run.accuracy);
    SimTK::TimeStepper stepper(model.system.system, integrator);
    stepper.initialize(model.vehicle->initialState());
    try {
        stepper.stepTo(settle);
    } catch (const std::exception& e) {
        throw Error(model.failure(integrator.getState(), e));
    }
    std::vector<VehicleMode> out;
    for (const LinearisedMode& m : linearisedModes(model.system.system, integrator.getState())) {
        if (std::abs(m.eigenvalue) < kZeroMode) continue;
        std::string carriedBy;
        for (const ModeShare& s : m.shape) {
            const std::string body = model.vehicle->bodyName(SimTK::MobilizedBodyIndex(s.body));
            const bool wheelset = body.rfind("wheelset", 0) == 0;
            char share[160];
            std::snprintf(share, sizeof share, "%s%s %s %.0f %%", carriedBy.empty() ? "" : ", ",
                          body.empty() ? "rail" : body.c_str(), mobilityName(wheelset, s.mobility).c_str(), 100.0 * s.share);
            carriedBy += share;
        }
        out.push_back({m, carriedBy});
    }
    return out;
}

}  // namespace railwear
