#!/usr/bin/env bash
# ThreadSanitizer on the OpenMP kernels (issue 9): clang 14 + LLVM libomp with its Archer tool
# (Debian packages clang, libomp-dev), the lbm and DEM unit tests on 2 threads. Not part of
# tools/test.sh: building this third configuration does not fit CI's 30 minutes on 2 cores
# (docs/stability.md has the last result).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
cmake -S . -B build-tsan -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DBALLAST_TSAN=ON -DBALLAST_BENCH=OFF >/dev/null
cmake --build build-tsan -j"$jobs" --target lbm_tests dem_unit_tests
archer="$(ls /usr/lib/llvm-*/lib/libarcher.so | tail -1)"
export OMP_NUM_THREADS=2 OMP_TOOL_LIBRARIES="$archer" \
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tools/tsan.supp"
build-tsan/tests/lbm/lbm_tests
build-tsan/tests/dem/dem_unit_tests
