#!/usr/bin/env bash
# Set-up command 2: install what is missing, build, and run every test:
#   1. Release build, all tests (labels unit, validation, and the pvpython checks);
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build, the unit tests again.
# BALLAST_SKIP_SANITIZERS=1 skips step 2 (for quick local runs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
jobs="$(nproc)"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-2}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure --timeout 1500

if [ "${BALLAST_SKIP_SANITIZERS:-0}" != 1 ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DBALLAST_SANITIZE=ON -DBALLAST_BENCH=OFF -DBALLAST_MPI=OFF
  cmake --build build-asan -j"$jobs" --target unit_tests  # the validation executables are not run here
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan -L unit -LE paraview --output-on-failure --timeout 1500
fi
