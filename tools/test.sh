#!/usr/bin/env bash
# Set-up command 2: install what is missing, build, and run every test:
#   1. Release build; the unit, mpi and pvpython tests as many at a time as there are cores, one
#      OpenMP thread each (the tests of the threaded paths set their own thread count: 2); then
#      the validation tests one at a time on every core;
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build (double-precision kernels only), the unit
#      tests again the same way, less the long steady-state flows (listed below).
# After each phase it prints the wall time elapsed since the start. A failing phase ends the script
# (set -e): later phases do not run. BALLAST_SKIP_SANITIZERS=1 skips step 2 (for quick local runs).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
phase() { echo "== tools/test.sh: $1 done after ${SECONDS} s"; }
bash tools/install-deps.sh
phase "install-deps"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
phase "Release build"
OMP_NUM_THREADS=1 ctest --test-dir build -LE validation -j"$jobs" --output-on-failure --timeout 1500
phase "unit, mpi and pvpython tests"
OMP_NUM_THREADS="${OMP_NUM_THREADS:-$jobs}" ctest --test-dir build -L validation --output-on-failure --timeout 1500
phase "validation tests"

if [ "${BALLAST_SKIP_SANITIZERS:-0}" != 1 ]; then
  # Without the single-precision kernels (BALLAST_SINGLE_PRECISION=OFF: the same templates with
  # float storage, 40 % of this build); their three tests skip here and run in the Release pass.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DBALLAST_SANITIZE=ON -DBALLAST_BENCH=OFF -DBALLAST_MPI=OFF \
    -DBALLAST_SINGLE_PRECISION=OFF
  cmake --build build-asan -j"$jobs" --target unit_tests  # the validation executables are not run here
  phase "sanitizer build"
  # Left out here, run in the Release pass: flows run for thousands of steps to a steady state (on
  # 2026-12-25 six of them took 276 of this pass's 716 s; SeriesFlux came later). Shorter tests take the same code paths under
  # the sanitizers: k-epsilon wall functions (InPlaceStreaming.PipeWithKEpsilonWallFunctions,
  # StoneScene.RestartWithKEpsilonContinuesBitForBit), WALE and Smagorinsky (Restart.ContinuesBitForBitWithWale,
  # MassConservation.PeriodicBoxForcingPowerLawLES), the slurry's floor and cap (PowerLawPipe.HalfIndex*,
  # InPlaceStreaming.PipeWithInletOutletBouzidiPowerLawLes), D3Q27 Bouzidi walls
  # (InletFlux.DevelopedProfileStaircaseWallsAndD3Q27), the plug inlet and the series' fluxes (the
  # scenes of the run tests, StoneScene.*).
  long='^(InletFlux\.(KEpsilonWallFunctions|PlugDeliversMeanVelocityTimesPipeArea)|TaylorGreen1600\.|'
  long+='WaleClosure\.HagenPoiseuilleKeepsTheMolecularViscosity|PowerLawPipe\.SlurryWithFloorAndCap|SeriesFlux\.)'
  OMP_NUM_THREADS=1 ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan -L unit -LE paraview -E "$long" -j"$jobs" --output-on-failure --timeout 1500
  phase "sanitized unit tests"
fi
