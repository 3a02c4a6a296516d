add_executable(ballast main.cpp)
target_link_libraries(ballast PRIVATE ballast_coupling CLI11::CLI11)
set_target_properties(ballast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# ballast report runs tools/report/report.py from the source tree.
target_compile_definitions(ballast PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ballast-mpi: the same front end with MPI (BALLAST_WITH_MPI), for `mpirun -np N ballast-mpi run`;
# plain ballast never links MPI.
if(BALLAST_MPI)
  add_executable(ballast-mpi main.cpp)
  target_link_libraries(ballast-mpi PRIVATE ballast_coupling ballast_lbm_mpi CLI11::CLI11)
  set_target_properties(ballast-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_compile_definitions(ballast-mpi PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BALLAST_WITH_MPI=1)
endif()
