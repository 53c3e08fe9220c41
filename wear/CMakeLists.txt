# railwear_wear: wear models, wear histograms and their smoothing, profile update and wear
# control parameters. Plain C++/Eigen on the contact library (element data); it knows nothing of
# vehicles or of Simbody.
railwear_add_library(railwear_wear wear
  src/ArchardMapWear.cpp
  src/ArchardWear.cpp
  src/ControlParameters.cpp
  src/ProfileWear.cpp
  src/RailAlignment.cpp
  src/SpechtWear.cpp
  src/UsfdWear.cpp
  src/WearBurstWatch.cpp
  src/WearDepth.cpp
  src/WearDistribution.cpp
  src/WearHistogram.cpp
  src/WearModel.cpp
)
target_link_libraries(railwear_wear PUBLIC RailWear::contact)
railwear_numeric_target(railwear_wear)
