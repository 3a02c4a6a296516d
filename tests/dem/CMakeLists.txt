# DEM tests, mirroring dem/. Fast ones under `unit`, bed settling and stiffness sensitivity under
# `validation` (each well below 60 s in Release on 2 cores).
ballast_test(dem_unit_tests
  SOURCES
    contact/test_normal_impact.cpp
    contact/test_damping_from_restitution.cpp
    contact/test_rolling.cpp
    integrate/test_energy.cpp
    integrate/test_external_impulse.cpp
    integrate/test_time_step.cpp
    material/test_validation.cpp
    bookkeeping/test_insertion.cpp
    bookkeeping/test_removal_and_collisions.cpp
    io/test_checkpoint.cpp
    io/test_particle_vtk.cpp
    test_determinism.cpp
    parallel/test_distributed_world.cpp
  LIBS ballast_dem LABEL unit)

ballast_test(dem_validation_tests
  SOURCES
    bookkeeping/test_bed_settling.cpp
    material/test_stiffness_sensitivity.cpp
  LIBS ballast_dem LABEL validation)

# ParaView reads what we write: a writer fixture, then pvpython checks names and a value.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  add_executable(dem_write_sample_vtp io/write_sample_vtp.cpp)
  target_link_libraries(dem_write_sample_vtp PRIVATE ballast_dem)
  add_test(NAME dem_vtp_write
           COMMAND dem_write_sample_vtp ${CMAKE_CURRENT_BINARY_DIR}/sample_particles.vtp)
  add_test(NAME dem_vtp_pvpython
           COMMAND ${PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_vtp.py
                   ${CMAKE_CURRENT_BINARY_DIR}/sample_particles.vtp)
  set_tests_properties(dem_vtp_write PROPERTIES FIXTURES_SETUP dem_vtp LABELS "unit;paraview")
  set_tests_properties(dem_vtp_pvpython PROPERTIES FIXTURES_REQUIRED dem_vtp LABELS "unit;paraview")
endif()
