# Argument parsing shared by the command-line programs (not installed).
add_library(railwear_cli STATIC CommandLine.cpp)
target_include_directories(railwear_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(railwear_cli PUBLIC RailWear::contact)
railwear_numeric_target(railwear_cli)

# The railwear command-line program.
add_executable(railwear
  main.cpp
  ContactCaseFile.cpp
  ContactCommand.cpp
  GeometryCommand.cpp
  ParamsCommand.cpp
  SimulateCommand.cpp
  WheelWearCommand.cpp
  ReportCommand.cpp
  RailWearCommand.cpp
  TrackOptions.cpp
)
target_link_libraries(railwear PRIVATE railwear_cli RailWear::evolution tinyxml2::tinyxml2)
railwear_numeric_target(railwear)
install(TARGETS railwear RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
