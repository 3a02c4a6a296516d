# Halo cost of the MPI decomposition (input of docs/scaling.md); built where MPI is.
if(BALLAST_MPI)
  add_executable(halo_cost halo_cost.cpp)
  target_link_libraries(halo_cost PRIVATE ballast_lbm_mpi nlohmann_json::nlohmann_json)
endif()
