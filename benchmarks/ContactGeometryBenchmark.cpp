// Contact geometry speed: contact-table lookup (per wheelset), table rebuild after a profile
// change (401 lateral positions), online contact search and rigid-contact solution.

#include <benchmark/benchmark.h>

#include "railwear/contact/ContactTable.h"
#include "railwear/contact/StandardProfiles.h"

using namespace railwear;

namespace {

const WheelsetContactGeometry& geometry() {
    static const Profile w = makeS1002(), r = make60E1();
    static const WheelsetContactGeometry g(w, w, r, r, {1.360, 0.070, 0.46}, {1.435, 0.014, 1.0 / 40});
    return g;
}

ContactTable::Options tableOptions(bool withYaw) {
    ContactTable::Options o;
    if (withYaw) o.yawNodes = {0.0, 0.010, 0.020};
    return o;
}

void TableLookup(benchmark::State& state) {
    const bool yawed = state.range(0) != 0;
    const ContactTable table(geometry(), tableOptions(yawed));
    WheelsetContact out;
    double y = -6e-3;
    for (auto _ : state) {
        table.lookup(y, yawed ? 0.007 : 0.0, out);
        benchmark::DoNotOptimize(out.sides[0].points[0].geometry.gap);
        y = y > 6e-3 ? -6e-3 : y + 0.0137e-3;
    }
}
BENCHMARK(TableLookup)->Arg(0)->Arg(1)->ArgName("yawed");

void TableRebuild(benchmark::State& state) {
    ContactTable table(geometry(), tableOptions(state.range(0) != 0));
    for (auto _ : state) {
        for (double y : {-15e-3, 15e-3})  // every row needed whole
            table.prepare(geometry(), {y, 0.0, 0.0, 0.015}, 0.46);
        table.rebuild(geometry());
    }
    state.counters["nodes"] = static_cast<double>(table.options().lateralNodes * table.options().yawNodes.size());
}
BENCHMARK(TableRebuild)->Arg(0)->Arg(1)->ArgName("yawNodes3")->Unit(benchmark::kMillisecond);

void OnlineSearchBothWheels(benchmark::State& state) {
    ContactWorkspace ws;
    WheelsetContact out;
    const WheelsetPose pose = geometry().solveRigid(2e-3, state.range(0) * 1e-3, std::nullopt, ws);
    for (auto _ : state) {
        geometry().evaluate(pose, out, ws);
        benchmark::DoNotOptimize(out.sides[1].count);
    }
}
BENCHMARK(OnlineSearchBothWheels)->Arg(0)->Arg(7)->ArgName("yaw_mrad");

void SolveRigid(benchmark::State& state) {
    ContactWorkspace ws;
    double y = -8e-3;
    for (auto _ : state) {
        benchmark::DoNotOptimize(geometry().solveRigid(y, 0.0, std::nullopt, ws));
        y = y > 8e-3 ? -8e-3 : y + 0.31e-3;
    }
}
BENCHMARK(SolveRigid);

}  // namespace
