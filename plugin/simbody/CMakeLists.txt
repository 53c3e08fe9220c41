# railwear_plugin: the Simbody adapters (wheel-rail force element, track follower, inertial
# rails, wear recording, linearised modes, spin inertia scaling). Includes Simbody headers, so it is compiled with -UNDEBUG
# (cmake/RailWearTargets.cmake).
railwear_add_library(railwear_plugin plugin
  src/ContactReporter.cpp
  src/InertialRails.cpp
  src/LinearisedModes.cpp
  src/SpinInertiaScaling.cpp
  src/TrackFollower.cpp
  src/WearRecorder.cpp
  src/WheelRailForce.cpp
)
target_link_libraries(railwear_plugin PUBLIC RailWear::track RailWear::wear SimTKsimbody SimTKmath SimTKcommon)
railwear_simbody_target(railwear_plugin)
