# railwear_evolution: wheel and rail profile wear evolution projects run as a TBB task
# graph over vehicle simulations. The top of the library stack: contact → track → wear → plugin
# → vehicles → evolution.
railwear_add_library(railwear_evolution evolution
  src/ConfigurationTrack.cpp
  src/ExactNumbers.cpp
  src/ProjectXml.cpp
  src/RailWearEvolution.cpp
  src/RailWearProject.cpp
  src/RailWearReport.cpp
  src/ResultsFiles.cpp
  src/RcfRecorder.cpp
  src/ReportPage.cpp
  src/SvgPlot.cpp
  src/WearTask.cpp
  src/WheelWearEvolution.cpp
  src/WheelWearProject.cpp
  src/WheelWearReport.cpp
)
target_link_libraries(railwear_evolution PUBLIC RailWear::vehicles TBB::tbb)
railwear_simbody_target(railwear_evolution)
