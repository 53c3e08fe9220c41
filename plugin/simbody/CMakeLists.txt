# railwear_plugin: the Simbody adapters (wheel-rail force element, track follower, inertial
# rails, wear recording, linearised modes, spin inertia scaling, the 6 × 6 inverse for
# Simbody). Includes Simbody headers, so it is compiled with -UNDEBUG (cmake/RailWearTargets.cmake).
railwear_add_library(railwear_plugin plugin
  src/ContactReporter.cpp
  src/InertialRails.cpp
  src/LinearisedModes.cpp
  src/Mat66Inverse.cpp
  src/SpinInertiaScaling.cpp
  src/TrackFollower.cpp
  src/WearRecorder.cpp
  src/WheelRailForce.cpp
)
target_link_libraries(railwear_plugin PUBLIC RailWear::track RailWear::wear SimTKsimbody SimTKmath SimTKcommon)
railwear_simbody_target(railwear_plugin)
# Every executable on the plugin takes Mat66Inverse.cpp's definition, which nothing calls by
# name (Simbody reaches it through the dynamic linker; include/railwear/plugin/Mat66Inverse.h).
target_link_options(railwear_plugin INTERFACE
  "LINKER:--undefined=_ZN5SimTK13lapackInverseILi6EdLi6ELi1EEENS_3MatIXT_EXT_ET0_XT1_EXT2_EE7TInvertERKS3_")
