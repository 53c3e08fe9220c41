// Wear accumulation and profile update: booking one 20 × 20 patch into a histogram, smoothing
// a wheel's histogram and moving the profile, the wear a contact table carries instead of a
// rebuild, and rebuilding the wheelset's contact table with the new profiles (the work between
// two wear steps), also the sample project's own tables.

#include <benchmark/benchmark.h>

#include <cmath>

#include "railwear/contact/ContactTable.h"
#include "railwear/contact/FastSim.h"
#include "railwear/contact/KikPiotrowski.h"
#include "railwear/contact/StandardProfiles.h"
#include "railwear/track/WheelsetTrackContact.h"
#include "railwear/wear/ProfileWear.h"

using namespace railwear;

namespace {

void BookOnePatch(benchmark::State& state) {
    ContactPatch p;
    makeHertzPatch(6e-3, 4e-3, 5e4, 3.0 * 5e4 / (2.0 * M_PI * 6e-3 * 4e-3), 20, 20, p);
    for (int j = 0; j < p.strips; ++j) p.stripWheelArc[j] = 0.06 + p.stripEta[j];
    FastSim(ElasticMaterial{}).solve(p, {2e-3, -1e-3, 0.2}, 0.3, 20.0);
    const auto model = makeWearModel("archard-map");
    WearHistogram h(0.15);
    for (auto _ : state) benchmark::DoNotOptimize(h.add(p, *model, 1e-3, WornSurface::Wheel));
}

WearHistogram treadAndFlange(const Profile& wheel) {
    WearHistogram h(wheel.length());
    for (std::size_t i = 0; i < h.bins(); ++i) {
        const double s = h.centre(i);
        h.add(s, 1e-9 * (std::exp(-0.5 * std::pow((s - 0.1) / 0.01, 2)) + 0.3 * std::exp(-0.5 * std::pow((s - 0.045) / 0.003, 2))));
    }
    return h;
}

// The wheel after one wear step of treadAndFlange's wear.
Profile wornOnce(const Profile& wheel) {
    return wearWheelProfile(wheel, WearDistribution(treadAndFlange(wheel)), 0.46).profile;
}

void SmoothAndMoveWheelProfile(benchmark::State& state) {
    const Profile wheel = makeS1002();
    const WearHistogram h = treadAndFlange(wheel);
    for (auto _ : state) {
        const WornProfile worn = wearWheelProfile(wheel, WearDistribution(h), 0.46);
        benchmark::DoNotOptimize(worn.maxDepth);
    }
}

// The wear a contact table carries instead of a rebuild: the depth between the tabled and
// the worn profile every 0.5 mm of its arc.
void UntabledWearOfAWheel(benchmark::State& state) {
    const Profile wheel = makeS1002();
    const Profile worn = wornOnce(wheel);
    for (auto _ : state) benchmark::DoNotOptimize(UntabledWear(wheel, worn));
}

// A rebuild after the runs needed the first two yaw rows within ±8 mm (a wheelset on tangent
// track), or every row whole.
void RebuildContactTable(benchmark::State& state) {
    const Profile wheel = makeS1002(), rail = make60E1();
    WheelsetContactGeometry g(wheel, wheel, rail, rail, {1.360, 0.070, 0.46}, {1.435, 0.014, 1.0 / 40});
    ContactTable table(g, {15e-3, 301, {0.0, 0.005, 0.010, 0.020, 0.040}, 3e-3});
    const Profile worn = wornOnce(wheel);
    const bool all = state.range(0) != 0;
    const std::vector<double> yaws = all ? std::vector<double>{0.003, 0.015, 0.030} : std::vector<double>{0.003};
    const double reach = all ? 15e-3 : 8e-3;
    for (auto _ : state) {
        for (double yaw : yaws)
            for (double y : {-reach, reach}) table.prepare(g, {y, 0.0, 0.0, yaw}, 0.46);
        g.setWheelProfile(Side::Left, worn);
        g.setWheelProfile(Side::Right, worn);
        table.rebuild(g);
    }
}

// The sample project's contact tables (GOST 10791-2011 wheels on R65 at 1:20, 1520 mm, the
// dynamics' table options) rebuilt after a wear step as its runs need them (the full sample's
// rebuilds, counted): a tangent table, yaw rows 0-1 from -6 to +6 mm, and a curve table, yaw
// rows 0-2 from -4 to +20 mm (flanging in R350), three quarters of the update's node builds.
void RebuildSampleTable(benchmark::State& state) {
    const Profile wheel = makeGostWagonWheel(), rail = makeR65();
    WheelsetContactGeometry g(wheel, wheel, rail, rail, {1.440, 0.070, 0.475}, {1.520, 0.013, 1.0 / 20});
    ContactTable table(g, WheelsetTrackContact::defaultTableOptions());
    const bool curve = state.range(0) != 0;
    const std::vector<double> yaws = curve ? std::vector<double>{0.003, 0.008} : std::vector<double>{0.003};
    const double low = curve ? -4e-3 : -6e-3, high = curve ? 19e-3 : 6e-3;
    for (auto _ : state) {
        for (double yaw : yaws)
            for (double y : {low, high}) table.prepare(g, {y, 0.0, 0.0, yaw}, 0.475);
        table.rebuild(g);
    }
}

}  // namespace

BENCHMARK(BookOnePatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(SmoothAndMoveWheelProfile)->Unit(benchmark::kMillisecond);
BENCHMARK(UntabledWearOfAWheel)->Unit(benchmark::kMicrosecond);
BENCHMARK(RebuildContactTable)->Arg(0)->Arg(1)->ArgName("allYawRows")->Unit(benchmark::kMillisecond);
BENCHMARK(RebuildSampleTable)->Arg(0)->Arg(1)->ArgName("curve")->Unit(benchmark::kMillisecond)->UseRealTime();
