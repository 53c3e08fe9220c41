// The loaded 18-100 wagon (8 wheels): one right-hand-side evaluation (realize Position →
// Acceleration), with all forces, without the four wheel-rail force elements and without any
// force (Simbody's own share: the floor no force model can lower), the wheel-rail patches
// alone, and one simulated second on tangent track with ERRI low irregularities at 80 km/h
// (after a first second that builds the contact tables' rows the run reads).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>

#include "railwear/vehicles/Vehicle.h"
#include "railwear/vehicles/VehicleFile.h"
#include "railwear/vehicles/VehicleRun.h"

using namespace railwear;

namespace {

// The wagon at rest on its wheels (the start of a run) on smooth or irregular track.
struct Wagon {
    VehicleDescription description = readVehicle(RAILWEAR_SOURCE_DIR "/examples/vehicles/freight-18-100.xml");
    RunSettings run;
    std::shared_ptr<Track> track;
    RailSystem system;
    std::unique_ptr<Vehicle> vehicle;
    explicit Wagon(const char* irregularities) {
        run.irregularities = irregularities;
        track = makeRunTrack(description, run);
        vehicle = std::make_unique<Vehicle>(system, description, track, run.contact, 12.0, run.speed);
        system.system.realizeTopology();
    }
};

Wagon& wagon(bool irregular = false) {
    static Wagon smooth("none"), rough("good");
    return irregular ? rough : smooth;
}

// The right-hand side at the start of a run; `disabled(wagon, index)` picks the forces switched off.
template <class Disabled>
void evaluate(benchmark::State& state, Disabled disabled) {
    Wagon& w = wagon();
    SimTK::State s = w.vehicle->initialState();
    SimTK::GeneralForceSubsystem& forces = w.system.forces;
    for (SimTK::ForceIndex i(0); i < forces.getNumForces(); ++i)
        forces.setForceIsDisabled(s, i, disabled(w, i));
    w.system.system.realize(s, SimTK::Stage::Instance);
    for (auto _ : state) {
        // As an integrator's stage: invalidateAllCacheAtOrAbove(Position) left Simbody's lazily
        // computed articulated-body inertias valid and timed the bare right-hand side at 9 µs.
        s.updQ();
        w.system.system.realize(s, SimTK::Stage::Acceleration);
    }
}

void RightHandSide(benchmark::State& state) {
    evaluate(state, [](const Wagon&, SimTK::ForceIndex) { return false; });
}

void RightHandSideWithoutWheelRail(benchmark::State& state) {
    evaluate(state, [](const Wagon& w, SimTK::ForceIndex i) {
        const auto& all = w.vehicle->wheelsets();
        return std::any_of(all.begin(), all.end(), [i](const VehicleWheelset& ws) { return ws.force.getForceIndex() == i; });
    });
}

void RightHandSideWithoutForces(benchmark::State& state) {
    evaluate(state, [](const Wagon&, SimTK::ForceIndex) { return true; });
}

void WheelRailForcesOnly(benchmark::State& state) {
    Wagon& w = wagon();
    SimTK::State s = w.vehicle->initialState();
    w.system.system.realize(s, SimTK::Stage::Velocity);
    PatchSet patches;
    int count = 0;
    for (auto _ : state)
        for (const VehicleWheelset& ws : w.vehicle->wheelsets()) {
            ws.force.calcPatches(s, patches);
            count = patches.count;
        }
    state.counters["patches per wheelset"] = count;
}

void OneSimulatedSecond(benchmark::State& state) {
    Wagon& w = wagon(true);
    const auto second = [&] {
        SimTK::RungeKuttaMersonIntegrator integrator(w.system.system);
        integrator.setAccuracy(w.run.accuracy);
        SimTK::TimeStepper stepper(w.system.system, integrator);
        stepper.initialize(w.vehicle->initialState());
        stepper.stepTo(1.0);
        state.counters["steps"] = integrator.getNumStepsTaken();
        state.counters["evaluations"] = integrator.getNumRealizations();
    };
    second();  // builds the table rows the run reads
    for (auto _ : state) second();
}

}  // namespace

BENCHMARK(RightHandSide)->Unit(benchmark::kMicrosecond);
BENCHMARK(RightHandSideWithoutWheelRail)->Unit(benchmark::kMicrosecond);
BENCHMARK(RightHandSideWithoutForces)->Unit(benchmark::kMicrosecond);
BENCHMARK(WheelRailForcesOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(OneSimulatedSecond)->Unit(benchmark::kMillisecond)->Iterations(2);
