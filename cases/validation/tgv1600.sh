#!/usr/bin/env bash
# Taylor-Green vortex at Re = 1600 with Smagorinsky LES (issue 2, item 3).
# Runs 64^3 and 128^3 to t* = 20 and prints the dissipation-rate peak against the DNS value
# 0.0127 at t* ~ 9 (Brachet et al. 1983; van Rees et al. 2011). Results go to docs/validation.md.
#   usage: cases/validation/tgv1600.sh [build dir] [output dir]   (env: THREADS, CS, COLLISION, SIZES)
# Cost: 64^3 ~ 0.55e9 cell updates, 128^3 ~ 8.7e9 (about 30 min on one core at 4.5 MLUPS).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build-val}
out=${2:-$root/cases/validation/out}
mkdir -p "$out"
if [ ! -x "$build/tests/lbm/lbm_validation" ]; then
  cmake -S "$root" -B "$build" -DBALLAST_BENCH=OFF
  cmake --build "$build" -j2 --target lbm_validation
fi
export OMP_NUM_THREADS=${THREADS:-1}
for n in ${SIZES:-64 128}; do
  sample=0.1; [ "$n" -ge 128 ] && sample=0.2
  "$build/tests/lbm/lbm_validation" tgv1600 --n "$n" --u 0.1 --re 1600 --cs "${CS:-0.1}" \
    --collision "${COLLISION:-regularized}" --tend 20 --sample "$sample" --csv "$out/tgv1600_n$n.csv" \
    | tee "$out/tgv1600_n$n.log" | grep -E "RESULT|UNSTABLE|^# TGV"
done
