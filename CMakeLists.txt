cmake_minimum_required(VERSION 3.20)
project(RailWear VERSION 0.1.0
        DESCRIPTION "Wheel-rail contact and profile wear prediction for Simbody"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2 as the project's optimisation level (the brief measures against it); -DNDEBUG is removed
# again for the targets that include Simbody headers (see cmake/RailWearTargets.cmake).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(RAILWEAR_BUILD_TESTS "Build the unit tests" ON)
option(RAILWEAR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(RAILWEAR_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Shared reference data (contact profiles and CONTACT results) used by tests and examples")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RailWearTargets)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(Simbody 3.7 REQUIRED CONFIG)

add_subdirectory(plugin)
add_subdirectory(track)
add_subdirectory(wear)
add_subdirectory(vehicles)
add_subdirectory(evolution)
add_subdirectory(examples)

if(RAILWEAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RAILWEAR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(RailWearInstall)
