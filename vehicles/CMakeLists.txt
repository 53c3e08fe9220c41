# railwear_vehicles: rail vehicles assembled from subsystem templates filled from XML data files,
# with their suspension force elements, on the Simbody plugin. Includes Simbody headers.
railwear_add_library(railwear_vehicles vehicles
  src/AntiRollBar.cpp
  src/FrictionDamper.cpp
  src/SpeedControl.cpp
  src/SuspensionElement.cpp
  src/TimeHistory.cpp
  src/Vehicle.cpp
  src/VehicleDescription.cpp
  src/VehicleFile.cpp
  src/VehicleRun.cpp
)
target_link_libraries(railwear_vehicles PUBLIC RailWear::plugin)
railwear_simbody_target(railwear_vehicles)
