cmake_minimum_required(VERSION 3.20)
project(ballast VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BALLAST_NATIVE "Compile for the host CPU (-march=native)" ON)
option(BALLAST_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BALLAST_TSAN "Build with ThreadSanitizer (clang + libomp + Archer: tools/tsan.sh)" OFF)
option(BALLAST_TESTS "Build the test suite" ON)
option(BALLAST_BENCH "Build the benchmarks" ON)
# Off only in the sanitizer pass of tools/test.sh: the two float kernel instances are 40 % of that
# build, and their code is the double instances' templates with another storage type.
option(BALLAST_SINGLE_PRECISION "Compile the single-precision storage kernels (lattice.precision = \"single\")" ON)
# The MPI domain decomposition (lbm/parallel/, its tests and halo benchmark) is built where
# Debian's OpenMPI is installed; the ballast executable itself never links MPI.
set(BALLAST_MPI AUTO CACHE STRING "Build the MPI decomposition: AUTO (where found), ON or OFF")

add_compile_options(-Wall -Wextra -Wpedantic)
if(BALLAST_NATIVE AND NOT BALLAST_SANITIZE AND NOT BALLAST_TSAN)
  add_compile_options(-march=native)
endif()
if(BALLAST_SANITIZE)
  # -O1: the fully inlined kernels take minutes per file to instrument at -O2. -g1 (line tables and
  # functions, no local variables; after the Debug build type's -g, the last -g wins): the
  # sanitizers' stack traces keep file and line, and a
  # kernel instance compiles in 92 s instead of 146 s (FluidD3Q19_float.cpp, 2026-12-21).
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BALLAST_TSAN)
  # The OpenMP runtime must be LLVM's libomp with its Archer tool so that TSan sees the runtime's
  # barriers and locks; GCC's libgomp is not instrumented and reports false races.
  add_compile_options(-O1 -g -fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# --- dependencies: Debian 12 packages and their CMake config files (README explains each) ---
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
if(BALLAST_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(BALLAST_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
  set(BALLAST_MPI ${MPI_CXX_FOUND})
endif()
# Debian 12's libvtk9-dev conflicts with python3-paraview (pvpython); paraview-dev ships the
# VTK 9 that ParaView itself reads with, with its CMake config, so we build against that one.
find_package(VTK 9 CONFIG REQUIRED COMPONENTS IOXML CommonDataModel CommonCore
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk
        /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)

# The stream-collide kernels never read errno nor floating-point exception flags: without them
# sqrt and pow in the local relaxation are vectorised, and the branches of its Newton step become
# selects (an operation that "could trap" may not be executed where the source did not execute
# it). Used by lbm/ for the kernel instances and by tests/ for the kernel's own test.
set(BALLAST_KERNEL_FLAGS -fno-math-errno -fno-trapping-math)
add_subdirectory(lbm)
add_subdirectory(dem)
add_subdirectory(coupling)
add_subdirectory(app)

if(BALLAST_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(BALLAST_BENCH)
  add_subdirectory(bench)
endif()
