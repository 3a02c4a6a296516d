# ballast_coupling: the only library that knows both the fluid (lbm/) and the particles (dem/).
# scene/: case files -> validated scene -> derived lattice parameters; output/: atomic files,
# VTK series, time series, HDF5 checkpoints; run/: the time loop.
add_library(ballast_coupling STATIC
  scene/CaseReader.cpp
  scene/Scene.cpp
  scene/Derived.cpp
  output/AtomicFile.cpp
  output/VtkSeries.cpp
  output/SeriesTable.cpp
  output/Checkpoint.cpp
  run/Simulation.cpp)
target_include_directories(ballast_coupling PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(ballast_coupling PUBLIC ballast_lbm tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  VTK::IOXML ${HDF5_LIBRARIES})
