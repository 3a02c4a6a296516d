#!/bin/sh
# Run the RRZE-HPC lbm-benchmark-kernels "aa-vec-soa" kernel (D3Q19, TRT, AA pattern,
# in place, SoA, AVX intrinsics, double) built by bench/peer/build_rrze.sh, and print
# one line per thread count:
#   peer aa-vec-soa D3Q19 TRT double 128^3 threads=N MLUPS=X
# Lines starting with '#' are context (commit, upstream's own "P:" result line).
#
# Usage: bench/peer/run_rrze.sh [BUILD_DIR]      (default <ballast>/build/peer/lbm-benchmark-kernels)
# Environment (defaults in brackets):
#   SIZE [128]          cubic box SIZE^3
#   THREADS ["1 2"]     thread counts, one run (or REPS runs) each
#   ITERATIONS [100]    time steps per run; rounded up to even (the AA kernel does
#                       even+odd pairs; upstream does not check this in release builds)
#   REPS [1]            runs per thread count; the best MLUPS is printed
#   GEOMETRY [fluid]    upstream -geometry: "fluid" = every cell fluid (fluid cells =
#                       SIZE^3); "box" = wall cells on all six faces; "channel"
#                       (upstream default) = wall cells on the y and z faces.
#                       MLUPS counts fluid cells only (wall cells are still swept).
#   PERIODIC [xyz]      axes passed as -periodic-x/-y/-z.  Upstream's geometries are
#                       NOT periodic by themselves ("fluid" alone has no boundary
#                       treatment at all: ghost cells are never refilled); with xyz the
#                       kernel builds its periodic-copy index list and applies it after
#                       every step, inside the timed loop, like the periodic halo of our
#                       bench/lbm periodic box.  PERIODIC= (empty) for none.
#   PIN [off]           off: no -pin (upstream then does not pin; OMP_PROC_BIND is left
#                       as the caller set it); "on": -pin 0,1,..,N-1; else a cpu list
#                       passed to -pin as is
#   KERNEL [aa-vec-soa] upstream kernel name (-list shows all)
#   KERNEL_ARGS []      kernel parameters after "--", e.g. "-blk-y 8"
#   BIN                 binary (default BUILD_DIR/bin/lbmbenchk)
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
dir=${1:-$root/build/peer/lbm-benchmark-kernels}
bin=${BIN:-$dir/bin/lbmbenchk}
size=${SIZE:-128}
threads=${THREADS:-1 2}
iters=${ITERATIONS:-100}
reps=${REPS:-1}
geometry=${GEOMETRY:-fluid}
pin=${PIN:-off}
kernel=${KERNEL:-aa-vec-soa}
kargs=${KERNEL_ARGS:-}
periodic=${PERIODIC-xyz}

perargs=
case $periodic in *x*) perargs="$perargs -periodic-x" ;; esac
case $periodic in *y*) perargs="$perargs -periodic-y" ;; esac
case $periodic in *z*) perargs="$perargs -periodic-z" ;; esac

[ -x "$bin" ] || { echo "error: $bin not found; run bench/peer/build_rrze.sh first" >&2; exit 1; }
iters=$(( (iters + 1) / 2 * 2 ))
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
# The binary writes density-ux.dat and ux-progress.dat into its working folder: keep them out of
# the caller's.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [ -f "$dir/ballast-build.txt" ]; then
    echo "# $(grep '^commit=' "$dir/ballast-build.txt") $(grep '^repo=' "$dir/ballast-build.txt")"
fi
echo "# $bin -kernel $kernel -dims ${size}x${size}x${size} -geometry $geometry$perargs -iterations $iters pin=$pin reps=$reps"

for t in $threads; do
    pinargs=
    case $pin in
        off|no|0|"") ;;
        on|yes|1) pinargs="-pin $(seq -s , 0 $((t - 1)))" ;;
        *) pinargs="-pin $pin" ;;
    esac
    best=
    r=0
    while [ "$r" -lt "$reps" ]; do
        r=$((r + 1))
        # Upstream calls omp_set_num_threads(<-t value, default 1>), so -t is what
        # counts; OMP_NUM_THREADS is set to the same value for consistency.
        # shellcheck disable=SC2086
        out=$(cd "$work" && OMP_NUM_THREADS=$t "$bin" -kernel "$kernel" -dims "${size}x${size}x${size}" \
              -geometry "$geometry" $perargs -iterations "$iters" -t "$t" $pinargs ${kargs:+--} $kargs 2>&1) || {
            printf '%s\n' "$out" | tail -n 20 >&2
            echo "error: $bin failed for threads=$t" >&2
            exit 1
        }
        # Upstream result line:
        # P:   <MFLUP/s> MFLUP/s  t: <threads>  d: <s> s  iter: <n>  fnodes: <fluid cells/1e6> x1e6  geo: ...
        pline=$(printf '%s\n' "$out" | grep '^P:' | tail -n 1)
        [ -n "$pline" ] || { printf '%s\n' "$out" | tail -n 20 >&2; echo "error: no 'P:' line" >&2; exit 1; }
        if [ "$r" -eq 1 ]; then
            # upstream's view of the setup: periodicity, size of the periodic-copy list, threads, pinning
            printf '%s\n' "$out" | grep -E 'periodicity:|indices for bounce back|OpenMP threads:|pinned to' |
                sed 's/^#* */#   /' || true
        fi
        echo "# $pline"
        mlups=$(printf '%s\n' "$pline" | awk '{print $2}')
        best=$(awk -v a="$mlups" -v b="${best:-0}" 'BEGIN { print (a + 0 > b + 0) ? a : b }')
    done
    printf 'peer %s D3Q19 TRT double %s^3 threads=%s MLUPS=%.1f\n' "$kernel" "$size" "$t" "$best"
done
