#!/bin/sh
# Build the RRZE-HPC "LBM benchmark kernels" (lbm-benchmark-kernels, GPLv3) as an
# external peer for bench/lbm.  Its code is NOT vendored into ballast (GPLv3 would
# then apply to the combined work); it is cloned into our ignored build/ folder and
# built there.  See bench/peer/README.md.
#
# Usage: bench/peer/build_rrze.sh [REPO_URL_OR_PATH] [BUILD_DIR]
#   REPO_URL_OR_PATH  default https://github.com/RRZE-HPC/lbm-benchmark-kernels.git
#                     (a local clone or bare git dir works too)
#   BUILD_DIR         default <ballast>/build/peer/lbm-benchmark-kernels
# Environment:
#   REF=<commit|branch|tag>  check this out (default: whatever the clone's HEAD is)
#   JOBS=<n>                 parallel make jobs (default: nproc)
# Compiler: gcc from PATH (upstream config.linux-gcc.mk hard-codes gcc); tested with
# Debian 12 gcc 12.2.
#
# Result: BUILD_DIR/bin/lbmbenchk-linux-gcc-release-dp (+ symlink BUILD_DIR/bin/lbmbenchk)
#         BUILD_DIR/ballast-build.txt  (commit, compiler, flags, local patch)
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

url=${1:-https://github.com/RRZE-HPC/lbm-benchmark-kernels.git}
dir=${2:-$root/build/peer/lbm-benchmark-kernels}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 1)}

# Upstream's CONFIG=linux-gcc hard-codes CC=gcc (and make's CC is not used).
command -v gcc >/dev/null || { echo "error: gcc not found" >&2; exit 1; }
command -v make >/dev/null || { echo "error: make not found" >&2; exit 1; }

# Clone, or reuse an existing clone (no network access needed then).
if [ -d "$dir/.git" ]; then
    echo "# reusing clone $dir"
else
    mkdir -p "$(dirname "$dir")"
    echo "# cloning $url -> $dir"
    git clone --quiet "$url" "$dir"
fi
dir=$(cd "$dir" && pwd)
if [ -n "${REF:-}" ]; then
    # Discard our local patch first so the checkout cannot conflict with it.
    git -C "$dir" checkout --quiet -- .
    git -C "$dir" checkout --quiet "$REF"
fi
commit=$(git -C "$dir" rev-parse HEAD)
echo "# commit $commit"

# Local patch, applied ONLY to this build copy, never upstream:
# the kernels use '#pragma omp parallel default(none) shared(...)' inside functions
# that declare const-qualified locals (omegaEven, omegaOdd, vomegaEven, ...) outside
# the region and do not list them.  Up to GCC 8, const variables were predetermined
# shared (OpenMP 3.1 rule); since GCC 9 (OpenMP 4.0+ rule) they are not, so gcc 12
# fails with "error: 'omegaEven' not specified in enclosing 'parallel'"
# (src/BenchKernelD3Q19ListPullSplitNt*.h; the aa-vec-soa files compile either way).
# default(shared) gives exactly the sharing upstream intended (everything named in
# shared() stays shared, the const locals become shared, loop indices declared inside
# the regions stay private), so the kernels are unchanged.  Idempotent: files without
# default(none) are not touched (mtimes kept, so an unchanged rebuild is a no-op).
patched=$(grep -l 'default(none)' "$dir"/src/*.c "$dir"/src/*.h 2>/dev/null || true)
for f in $patched; do
    sed -i 's/default(none)/default(shared)/g' "$f"
done
npatched=$(git -C "$dir" diff --name-only -- src | wc -l)
echo "# local patch default(none)->default(shared): $npatched files differ from $commit"

# Build options (see upstream src/Makefile, src/config.linux-gcc.mk, doc/main.rst):
#   CONFIG=linux-gcc   (upstream default is linux-intel)
#   BUILD=release      -O3 $(TARCH); BENCHMARK=on (default) disables verification,
#                      statistics and VTK output
#   PRECISION=dp       double precision PDFs and arithmetic
#   OPENMP=on          -fopenmp
#   ISA=avx            macros for the intrinsics kernels: AVX, 4 doubles per vector;
#                      aa-vec-soa asserts VSIZE <= 4, so not avx512
#   TARCH=-march=native  code generation target (replaces the default -mavx)
#   COLOR=off          plain build log
# The make log goes to BUILD_DIR/build.log (upstream echoes "-e ..." under dash: cosmetic).
log=$dir/build.log
echo "# make -j$jobs (log: $log)"
mkvars="CONFIG=linux-gcc BUILD=release BENCHMARK=on PRECISION=dp OPENMP=on ISA=avx TARCH=-march=native COLOR=off"
# shellcheck disable=SC2086
if ! (cd "$dir/src" && make -j"$jobs" $mkvars) > "$log" 2>&1; then
    tail -n 40 "$log" >&2
    echo "error: make failed, see $log" >&2
    exit 1
fi

bin=$dir/bin/lbmbenchk-linux-gcc-release-dp
[ -x "$bin" ] || { echo "error: $bin was not built" >&2; exit 1; }
ln -sf "$(basename "$bin")" "$dir/bin/lbmbenchk"

# The compile line of the aa-vec-soa kernel (make -n: printed, not run).
# shellcheck disable=SC2086
cc_line=$( (cd "$dir/src" && make -n -W BenchKernelD3Q19AaVec.c $mkvars \
            obj/linux-gcc-release-dp/BenchKernelD3Q19AaVec_AaSoA.o) 2>/dev/null | grep -m 1 '^gcc') ||
    cc_line=

{
    echo "repo=$url"
    echo "commit=$commit"
    echo "binary=$bin"
    echo "compiler=$(gcc --version | head -n 1)"
    echo "make=make $mkvars"
    echo "cc_line=$cc_line"
    echo "local_patch=sed s/default(none)/default(shared)/ in $npatched files (gcc>=9 OpenMP const-sharing rules)"
    echo "built=$(date -u +%Y-%m-%dT%H:%M:%SZ)"
} > "$dir/ballast-build.txt"

echo "# built $bin"
echo "# commit $commit (recorded in $dir/ballast-build.txt)"
