#!/bin/sh
# Table 2 (the paper's water experiment) as an ensemble: each held velocity is run with several
# insertion seeds (`stones.seed`, the jitter of the insertion lattice), since a group near its
# threshold is chaotic and one run is one sample of it (docs/unresolved.md: three of the best
# pass's four rows sat within 0.01 of the 0.2 criterion). Model: the best pass, Ganser's drag
# with the shape factor 0.91 of Table 1, without Eq. 11 (coupling.magnus = false). Per size three
# velocities 0.05 m/s apart around that pass's pick-up. Each run is one 10 s hold of
# cases/unresolved/water_group_table2.toml on 1 thread, two at a time (2-11 min per run on this
# 2-core machine, 173 min of run time for the default 36 runs on 2026-12-25). Resumes: a run with a
# summary.json is kept (an unstable one too: the report then stops naming it), a run with a
# checkpoint continues from it (ballast sweep). Then tools/report/table2_ensemble.py writes DOC.md and DOC.png.
#   sh cases/results/table2_ensemble.sh [OUT] [DOC]     (defaults out/table2_ensemble, docs/table2_ensemble)
# Environment: BALLAST (default ./build/ballast), SEEDS (default "1 2 3"), SIZES (default "20 30 40 50"),
# SETS (more key=value overrides for every run, e.g. "stones.wall_sliding_friction=0.25"),
# VELOCITIES (held velocities in m/s instead of the three per size below, e.g. "0.60 0.65 0.70").
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/table2_ensemble}
doc=${2:-docs/table2_ensemble}
exe=${BALLAST:-./build/ballast}
velocities() {
  if [ -n "${VELOCITIES:-}" ]; then echo "$VELOCITIES"; return; fi  # the same held velocities for every size
  case $1 in
    20) echo "0.70 0.75 0.80" ;;    # experiment 0.65 m/s; the best pass 0.75
    30) echo "0.775 0.825 0.875" ;; # 0.77; 0.825
    40) echo "0.825 0.875 0.925" ;; # 0.85; 0.875
    50) echo "0.75 0.80 0.85" ;;    # 0.91; 0.80
  esac
}
mkdir -p "$out"
jobs="$out/jobs.txt"
: > "$jobs"
for d in ${SIZES:-20 30 40 50}; do  # the 20 mm runs first: the longest
  for s in ${SEEDS:-1 2 3}; do
    for u in $(velocities "$d"); do echo "$d $s $u" >> "$jobs"; done
  done
done
# One sweep folder per run, so that the runs are independent jobs for two workers.
sets=""
for kv in ${SETS:-}; do sets="$sets --set $kv"; done
export exe out sets
xargs -P 2 -L 1 sh -c '
  r="$out/d$0mm/seed$1_u$2"; mkdir -p "$out/d$0mm"
  [ -f "$r/runs/inlet.ramp_max_m_s=$2/summary.json" ] && exit 0
  OMP_NUM_THREADS=1 "$exe" sweep cases/unresolved/water_group_table2.toml -q \
    --set stones.diameter_m=$(echo "$0" | awk "{print \$1 / 1000}") --set stones.seed=$1 \
    --set coupling.drag=ganser --set stones.shape_factor=0.91 --set coupling.magnus=false $sets \
    --vary inlet.ramp_max_m_s=$2 --out "$r" > "$r.log" 2>&1 || { echo "table2_ensemble.sh: $r failed, see $r.log" >&2; exit 255; }
  echo "table2_ensemble.sh: $0 mm, seed $1, $2 m/s done" >&2
' < "$jobs"
/usr/bin/python3 tools/report/table2_ensemble.py "$out" --doc "$doc"
