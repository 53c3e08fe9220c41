// The 6 × 6 inverse of a Free mobilizer's articulated inertia: RailWear's fixed-size elimination
// (Mat66Inverse.h) against LAPACK's dgetrf + dgetri, which Simbody's own instantiation calls.

#include <benchmark/benchmark.h>

#include <Simbody.h>

#include "railwear/plugin/Mat66Inverse.h"

namespace {

using Mat66 = SimTK::Mat<6, 6, double, 6, 1>;

// A free body's spatial inertia at its origin: what Simbody inverts for it.
Mat66 articulatedInertia() {
    const SimTK::Vec3 c(0.3, -0.2, 0.5);
    const SimTK::SpatialInertia inertia(2300.0, c, SimTK::UnitInertia(0.4, 0.6, 0.5, 0.01, -0.02, 0.01));
    const SimTK::SpatialMat blocks = inertia.toSpatialMat();
    Mat66 m;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) m(i, j) = blocks(i / 3, j / 3)(i % 3, j % 3);
    return m;
}

void RailWearElimination(benchmark::State& state) {
    Mat66 m = articulatedInertia();
    for (auto _ : state) {
        benchmark::DoNotOptimize(m);
        benchmark::DoNotOptimize(SimTK::lapackInverse<6, double, 6, 1>(m));
    }
}
BENCHMARK(RailWearElimination);

void LapackGetrfGetri(benchmark::State& state) {
    const Mat66 m = articulatedInertia();
    for (auto _ : state) {
        Mat66 inverse = m;
        int pivots[6], info = 0;
        double work[6];
        SimTK::Lapack::getrf<double>(6, 6, &inverse(0, 0), 6, pivots, info);
        SimTK::Lapack::getri<double>(6, &inverse(0, 0), 6, pivots, work, 6, info);
        benchmark::DoNotOptimize(inverse);
    }
}
BENCHMARK(LapackGetrfGetri);

}  // namespace
