#include "railwear/vehicles/VehicleRun.h"

#include <algorithm>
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

namespace {

constexpr double kZeroMode = 1e-3;  // |λ| below which a mode is a coordinate the forces ignore [1/s]

// The run's track, the vehicle built on it in static equilibrium at its start, and the integrator
// started there.
struct RunModel {
    std::shared_ptr<Track> track;
    RailSystem system;
    std::unique_ptr<Vehicle> vehicle;
    double duration = 0.0;  // until the leading wheelset is 5 m before the end [s]
    std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> integrator;
    std::unique_ptr<SimTK::TimeStepper> stepper;

    RunModel(const VehicleDescription& description, const RunSettings& run) : track(makeRunTrack(description, run)) {
        if (!(run.speed > 0.0)) throw Error("the speed must be positive", "", 0, "speed");
        // Everything behind the leading wheelset stays on the track: start 5 m in.
        const double half = 0.5 * description.bogieCentres + 3.0;
        vehicle = std::make_unique<Vehicle>(system, description, track, run.contact, half + 5.0, run.speed);
        system.system.realizeTopology();
        duration = (run.length - 2.0 * half - 10.0) / run.speed;
        if (duration <= 0.0) throw Error("the track is shorter than the vehicle", "", 0, "length");
        integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system.system);
        integrator->setAccuracy(run.accuracy);
        stepper = std::make_unique<SimTK::TimeStepper>(system.system, *integrator);
        stepper->initialize(vehicle->initialState());
    }

    // Why the integration stopped, with the time and station.
    std::string failure(const std::exception& e) const {
        const SimTK::State& state = integrator->getState();
        char where[96];
        std::snprintf(where, sizeof where, "the run stopped at t = %.4f s (car body at %.2f m): ", state.getTime(),
                      vehicle->start() + vehicle->speed() * state.getTime());
        const auto derailed = vehicle->derailment(state);
        return where + (derailed ? *derailed : std::string(e.what()));
    }

    // "wheelset 2 spin 61 %, …": the bodies and mobilities that carry a mode.
    std::string carriers(const LinearisedMode& mode) const {
        static const char* const names[6] = {"roll", "pitch", "yaw", "longitudinal", "lateral", "vertical"};
        std::string out;
        for (const ModeShare& s : mode.shape) {
            const SimTK::MobilizedBodyIndex body(s.body);
            const auto& w = vehicle->wheelsets();
            const bool wheelset = std::any_of(w.begin(), w.end(), [&](const VehicleWheelset& v) { return v.body.getMobilizedBodyIndex() == body; });
            const std::string name = vehicle->bodyName(body);
            char share[160];
            std::snprintf(share, sizeof share, "%s%s %s %.0f %%", out.empty() ? "" : ", ", name.empty() ? "rail" : name.c_str(),
                          wheelset && s.mobility == 1 ? "spin" : names[s.mobility], 100.0 * s.share);
            out += share;
        }
        return out;
    }
};

}  // namespace

RunResult runVehicle(const VehicleDescription& description, const RunSettings& run) {
    RunModel model(description, run);
    const SimTK::Integrator& integrator = *model.integrator;
    RunResult result;
    TimeHistory history(*model.vehicle);
    const auto wall = std::chrono::steady_clock::now();
    try {
        for (double t = run.sampleInterval; t <= model.duration + 1e-9; t += run.sampleInterval) {
            model.stepper->stepTo(t);
            const SimTK::State& s = integrator.getState();
            model.system.system.realize(s, SimTK::Stage::Dynamics);
            history.sample(s);
        }
    } catch (const std::exception& e) {
        result.failure = model.failure(e);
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
    try {
        model.stepper->stepTo(settle);
    } catch (const std::exception& e) {
        throw Error(model.failure(e));
    }
    std::vector<VehicleMode> out;
    for (const LinearisedMode& m : linearisedModes(model.system.system, model.integrator->getState()))
        if (std::abs(m.eigenvalue) >= kZeroMode) out.push_back({m, model.carriers(m)});
    return out;
}

}  // namespace railwear
