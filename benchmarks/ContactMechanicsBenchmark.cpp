// Contact mechanics speed: one tread patch of 20 strips × 20 elements (Kik-Piotrowski normal
// problem + FASTSIM), and the whole wheelset (contact-table lookup, both wheels, all patches);
// `elements` 0 solves for the forces only (a force evaluation), 1 also for the element
// distributions (wear, RCF records).

#include <benchmark/benchmark.h>

#include "railwear/contact/StandardProfiles.h"
#include "railwear/contact/WheelRailContact.h"

using namespace railwear;

namespace {

struct Setup {
    Profile wheel = makeS1002(), rail = make60E1();
    WheelsetContactGeometry geometry{wheel, wheel, rail, rail, {1.360, 0.070, 0.46},
                                     {1.435, 0.014, 1.0 / 40}};
    ContactTable table{geometry, {15e-3, 401, {0.0, 0.010, 0.020}, 3e-3}};
    ContactModel model;
    Setup() {
        model.material.poissonRatio = 0.28;
        model.material.youngsModulus = 2.0 * 82e9 * 1.28;
    }
};

Setup& setup() {
    static Setup s;
    return s;
}

PatchDetail detail(const benchmark::State& state) {
    return state.range(0) != 0 ? PatchDetail::Elements : PatchDetail::Forces;
}

// A loaded wheelset pose on its rigid-contact state: pressed 60 µm into the rails.
WheelsetPose loaded(const WheelsetContact& rigid) {
    WheelsetPose p = rigid.pose;
    p.z -= 60e-6;
    return p;
}

WheelsetMotion rolling(double speed, double radius) {
    WheelsetMotion m;
    m.velocity = {speed, 0.0, 0.0};
    m.angularVelocity = {0.0, speed / radius * (1.0 + 1e-3), 0.0};
    return m;
}

void KikPiotrowskiAndFastsimOnePatch(benchmark::State& state) {
    Setup& s = setup();
    WheelsetContact rigid;
    s.table.lookup(2e-3, 0.0, rigid);
    const WheelsetPose pose = loaded(rigid);
    const KikPiotrowski kp(s.model.material, s.model.kikPiotrowski);
    const FastSim fastsim(s.model.material);
    const ContactPoint& point = rigid.side(Side::Left).points[rigid.side(Side::Left).closest()];
    const Interpenetration overlap = penetration(rigid, Side::Left, rigid.side(Side::Left).closest(), pose);
    ContactPatch patch;
    for (auto _ : state) {
        kp.solve(point, overlap, 0.0, patch);
        fastsim.solve(patch, {-8e-4, 4.8e-3, -0.03}, 0.3, 20.0, detail(state));
        benchmark::DoNotOptimize(patch.forceX);
    }
    state.counters["strips"] = patch.strips;
    state.counters["elements"] = patch.strips * patch.elementsPerStrip;
}
BENCHMARK(KikPiotrowskiAndFastsimOnePatch)->Arg(0)->Arg(1)->ArgName("elements");

void FastsimOnly(benchmark::State& state) {
    Setup& s = setup();
    WheelsetContact rigid;
    s.table.lookup(2e-3, 0.0, rigid);
    const KikPiotrowski kp(s.model.material, s.model.kikPiotrowski);
    const FastSim fastsim(s.model.material);
    const int k = rigid.side(Side::Left).closest();
    ContactPatch patch;
    kp.solve(rigid.side(Side::Left).points[k], penetration(rigid, Side::Left, k, loaded(rigid)), 0.0, patch);
    for (auto _ : state) {
        fastsim.solve(patch, {-8e-4, 4.8e-3, -0.03}, 0.3, 20.0, detail(state));
        benchmark::DoNotOptimize(patch.forceX);
    }
}
BENCHMARK(FastsimOnly)->Arg(0)->Arg(1)->ArgName("elements");

void WheelsetLookupAndBothWheels(benchmark::State& state) {
    Setup& s = setup();
    const WheelRailContact contact(s.model);
    WheelsetContact rigid;
    PatchSet patches;
    patches.detail = state.range(1) != 0 ? PatchDetail::Elements : PatchDetail::Forces;
    const std::array<RailFriction, 2> friction{};
    const double y = state.range(0) * 1e-4;  // lateral displacement, 0.1 mm
    int count = 0;
    for (auto _ : state) {
        s.table.lookup(y, 0.004, rigid);
        contact.solve(rigid, loaded(rigid), rolling(20.0, 0.46), friction, patches);
        count = patches.count;
        benchmark::DoNotOptimize(patches.patches[0].forceX);
    }
    state.counters["patches"] = count;
}
BENCHMARK(WheelsetLookupAndBothWheels)->ArgsProduct({{20, 75}, {0, 1}})->ArgNames({"y_0.1mm", "elements"});

}  // namespace
