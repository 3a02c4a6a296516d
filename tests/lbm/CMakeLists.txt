ballast_test(lbm_tests LABEL unit LIBS ballast_lbm SOURCES
  test_relaxation.cpp
  test_poiseuille.cpp
  test_taylor_green.cpp
  test_power_law_pipe.cpp
  test_mass_conservation.cpp
  test_inlet_flux.cpp
  boundary/test_pressure_outlet.cpp
  test_tgv1600.cpp
  kernel/test_stream_collide.cpp
  grid/test_in_place_streaming.cpp
  grid/test_row_padding.cpp
  turbulence/test_k_epsilon.cpp
  turbulence/test_k_epsilon_porous.cpp
  turbulence/test_wale.cpp)
# Compiled as the kernels are (lbm/CMakeLists.txt), so the test sees the vectorised loop.
set_source_files_properties(kernel/test_stream_collide.cpp PROPERTIES COMPILE_OPTIONS "${BALLAST_KERNEL_FLAGS}")

# Driver for the long validation runs in cases/validation/ (results in docs/validation.md).
add_executable(lbm_validation validation_main.cpp)
target_link_libraries(lbm_validation PRIVATE ballast_lbm)

# Slower validation tests (ctest -L validation).
ballast_test(lbm_validation_tests LABEL validation LIBS ballast_lbm SOURCES
  test_tgv1600_validation.cpp
  turbulence/test_turbulent_pipe.cpp)

# Domain decomposition against one block (lbm/parallel), on 2 and on 4 ranks (oversubscribed on
# a 2-core machine). Label mpi: the Release ctest runs it, the sanitizer pass (-L unit) does not.
if(BALLAST_MPI)
  add_executable(test_decomposed_fluid parallel/test_decomposed_fluid.cpp)
  target_link_libraries(test_decomposed_fluid PRIVATE ballast_lbm_mpi GTest::gtest)
  foreach(np 2 4)
    add_test(NAME decomposed_fluid_np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe $<TARGET_FILE:test_decomposed_fluid>)
    set_tests_properties(decomposed_fluid_np${np} PROPERTIES LABELS mpi TIMEOUT 300
      ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
endif()
