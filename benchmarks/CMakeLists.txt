# Google Benchmark programs; run them from the build tree, e.g. build/bin/bench_contact_geometry.
find_package(benchmark REQUIRED CONFIG)

# railwear_add_benchmark(<name> [SIMBODY] <sources>): SIMBODY for programs on the plugin.
function(railwear_add_benchmark name)
  cmake_parse_arguments(ARG "SIMBODY" "" "" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE benchmark::benchmark_main)
  if(ARG_SIMBODY)
    target_link_libraries(${name} PRIVATE RailWear::vehicles)
    target_compile_definitions(${name} PRIVATE RAILWEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    railwear_simbody_target(${name})
  else()
    target_link_libraries(${name} PRIVATE RailWear::wear)
    railwear_numeric_target(${name})
  endif()
endfunction()

railwear_add_benchmark(bench_contact_geometry ContactGeometryBenchmark.cpp)
railwear_add_benchmark(bench_contact_mechanics ContactMechanicsBenchmark.cpp)
railwear_add_benchmark(bench_wheel_rail_force SIMBODY WheelRailForceBenchmark.cpp)
railwear_add_benchmark(bench_wear WearBenchmark.cpp)
railwear_add_benchmark(bench_vehicle SIMBODY VehicleBenchmark.cpp)
railwear_add_benchmark(bench_mat66_inverse SIMBODY Mat66InverseBenchmark.cpp)
