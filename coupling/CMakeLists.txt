# ballast_coupling: the only library that knows both the fluid (lbm/) and the particles (dem/).
# scene/: case files -> validated scene -> derived lattice parameters; output/: atomic files,
# VTK series, time series, HDF5 checkpoints; run/: the time loop; resolved/: spheres resolved by
# the lattice (mapping, momentum exchange, refill); unresolved/: stones larger than cells in the
# volume-averaged fluid (void fraction, paper force models).
add_library(ballast_coupling STATIC
  scene/CaseReader.cpp
  scene/Scene.cpp
  scene/Derived.cpp
  scene/StabilityMap.cpp
  output/AtomicFile.cpp
  output/VtkSeries.cpp
  output/PieceSummary.cpp
  output/SeriesTable.cpp
  output/Checkpoint.cpp
  output/StoneForceArrays.cpp
  run/Simulation.cpp
  run/StoneGroup.cpp
  run/Sweep.cpp
  unresolved/forces/DragTable.cpp
  analysis/PickUp.cpp
  analysis/PickUpEstimate.cpp
  analysis/Stages.cpp
  resolved/mapping/SphereMapping.cpp
  resolved/momentum_exchange/MomentumExchange.cpp
  resolved/reconstruction/Refill.cpp
  resolved/lubrication/Lubrication.cpp
  resolved/lubrication/GapViscosity.cpp
  resolved/drag/FixedSphereDrag.cpp
  resolved/ResolvedCoupling.cpp
  unresolved/mapping/SphereCellOverlap.cpp
  unresolved/mapping/VoidFraction.cpp
  unresolved/UnresolvedCoupling.cpp
  parallel/DemSlabs.cpp)
# Which build produced a result (coupling/run/BuildInfo.h): generated at every build, rewritten only
# when the commit changes.
set(build_info ${CMAKE_CURRENT_BINARY_DIR}/BuildInfo.cpp)
add_custom_target(ballast_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_info} -DBUILD_TYPE=$<CONFIG>
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -P ${PROJECT_SOURCE_DIR}/tools/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info} VERBATIM)
target_sources(ballast_coupling PRIVATE ${build_info})
add_dependencies(ballast_coupling ballast_build_info)
target_include_directories(ballast_coupling PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(ballast_coupling PUBLIC ballast_lbm ballast_dem tomlplusplus::tomlplusplus Eigen3::Eigen nlohmann_json::nlohmann_json
  VTK::IOXML ${HDF5_LIBRARIES})
