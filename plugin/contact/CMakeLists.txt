# railwear_contact: profiles, wheel-rail contact geometry, contact tables, the normal and
# tangential contact models and the input-file helpers. Plain C++/Eigen, no Simbody headers
# (TBB builds a contact table's yaw rows in parallel).
railwear_add_library(railwear_contact contact
  src/AtomicFile.cpp
  src/Conicity.cpp
  src/ContactPatch.cpp
  src/ContactTable.cpp
  src/ElementStations.cpp
  src/EllipticIntegrals.cpp
  src/FastSim.cpp
  src/HertzContact.cpp
  src/HertzFactors.cpp
  src/KalkerCoefficients.cpp
  src/KikPiotrowski.cpp
  src/StripKernel.cpp
  src/UntabledWear.cpp
  src/CubicSpline.cpp
  src/Error.cpp
  src/GostWagonWheel.cpp
  src/Profile.cpp
  src/Quantity.cpp
  src/ProfilePath.cpp
  src/QuasiStaticContact.cpp
  src/RailSurface.cpp
  src/S1002.cpp
  src/SideSearch.cpp
  src/StandardProfiles.cpp
  src/StandardRails.cpp
  src/WheelSurface.cpp
  src/WheelRailContact.cpp
  src/WheelsetContactGeometry.cpp
  src/WheelsetGeometry.cpp
  src/io/MiniProfFormat.cpp
  src/io/PlainProfileFormat.cpp
  src/io/ProfileIO.cpp
  src/io/SimpackProfileFormat.cpp
  src/io/TextFile.cpp
  src/io/XmlFile.cpp
)
target_link_libraries(railwear_contact PUBLIC Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 TBB::tbb)
railwear_numeric_target(railwear_contact)
# FASTSIM's element step is cloned for AVX-512 (which has FMA) and AVX2 (which has not): without
# contraction every clone rounds alike, so results do not depend on which one the CPU picks.
set_source_files_properties(src/FastSim.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The contact locus computes every wheel sample's point branch-free, dividing and taking roots
# where the result is then discarded (a sample whose normal cannot turn into the cross-section):
# without trapping math GCC may if-convert that and vectorise the loop. Nothing here reads the
# floating-point exception flags.
set_source_files_properties(src/SideSearch.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
