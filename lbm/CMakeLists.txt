# ballast_lbm: lattice Boltzmann fluid on one block. Public API: lbm/Fluid.h (model, stepping,
# sampling, checkpoint state), lbm/units/UnitConverter.h, lbm/inlet/InletLaw.h, lbm/io/FluidVtk.h.
add_library(ballast_lbm STATIC
  Fluid.cpp
  turbulence/KEpsilonTransport.cpp
  turbulence/WaleClosure.cpp
  geometry/Voxelize.cpp
  inlet/InletLaw.cpp
  io/FluidVtk.cpp)
# The kernel instances (lbm/instances/): one per lattice and storage precision.
set(BALLAST_INSTANCES instances/FluidD3Q19_double.cpp instances/FluidD3Q27_double.cpp)
if(BALLAST_SINGLE_PRECISION)
  list(APPEND BALLAST_INSTANCES instances/FluidD3Q19_float.cpp instances/FluidD3Q27_float.cpp)
endif()
target_sources(ballast_lbm PRIVATE ${BALLAST_INSTANCES})
# Fluid.cpp: makeFluid refuses single precision in a build without it (singlePrecisionBuilt()).
set_source_files_properties(Fluid.cpp PROPERTIES COMPILE_DEFINITIONS "BALLAST_SINGLE_PRECISION=$<BOOL:${BALLAST_SINGLE_PRECISION}>")
target_include_directories(ballast_lbm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballast_lbm PUBLIC OpenMP::OpenMP_CXX VTK::CommonDataModel VTK::CommonCore)
# glibc's vector maths (the vectorised pow of lbm/rheology/PowerLawViscosity.h); in glibc's
# libc6-dev, so no extra package.
find_library(BALLAST_LIBMVEC mvec)
if(BALLAST_LIBMVEC)
  target_link_libraries(ballast_lbm PUBLIC ${BALLAST_LIBMVEC})
endif()
# BALLAST_KERNEL_FLAGS (top-level CMakeLists.txt): no errno, no trapping maths for the kernels.
set_source_files_properties(${BALLAST_INSTANCES} PROPERTIES COMPILE_OPTIONS "${BALLAST_KERNEL_FLAGS}")

# ballast_lbm_mpi: the MPI halo of a Cartesian decomposition (lbm/parallel/MpiPlaneExchange.h).
# Built only where MPI is found; ballast_lbm itself never needs MPI.
if(BALLAST_MPI)
  add_library(ballast_lbm_mpi STATIC parallel/MpiPlaneExchange.cpp)
  target_link_libraries(ballast_lbm_mpi PUBLIC ballast_lbm MPI::MPI_CXX)
endif()
