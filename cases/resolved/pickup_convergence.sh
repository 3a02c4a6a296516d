#!/bin/sh
# The single-stone pick-up in the slurry (the paper's working condition, Sec. 4: Eq. 12 slurry,
# Eq. 13 ramp) on the resolved route at several cells per diameter, beside the unresolved twin on
# the same 0.3 m section: the convergence and speed-against-error study of docs/crosscheck.md
# ("In the slurry") and docs/speed-vs-error.md. Resumes: a run folder with a summary.json is kept
# (an unstable run keeps its summary.json and pick-up too). Each run ends 0.2 s after its pick-up
# (analysis.stop_at_pickup: the same run step for step up to there, so the same pick-up). Writes docs/resolved/pickup_convergence.csv
# and .png from the run folders.
# Cost on this 2-core machine: the unresolved twins 5-100 s each; resolved 1-15 min at 8 cells,
# 15 min (50 mm) to 1 h (30 mm) at 12, 45 min (50 mm) at 16, about 1 h (75 mm) at 24. Hours in all.
#   sh cases/resolved/pickup_convergence.sh [OUT]        (default OUT: out/pickup_convergence)
#   ONLY="d75_n8 d75_n12" sh cases/resolved/pickup_convergence.sh    (a subset; names below)
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/pickup_convergence}
exe=${BALLAST:-./build/ballast}
mkdir -p "$out"
# name, diameter (m), cells per diameter (0: the unresolved twin), end time (s), other keys: the
# ramp is 0.2 m/s^2 from 0.5 s, so the end time sets the highest inlet velocity (and, by the target
# Mach, dt). d30_n16 runs on a 0.2 m section (half the cost of 0.3 m above the stone's 0.05 m
# screen): d30_n8 gives the same onset and pick-up on both sections (0.661 and 0.749 m/s).
runs="d30_unresolved 0.03 0 6.5
d30_n8 0.03 8 6.5
d30_n10 0.03 10 6.5
d30_n12 0.03 12 6.5
d30_n16 0.03 16 5.75 domain.height_m=0.2
d50_unresolved 0.05 0 10.5
d50_n8 0.05 8 10.5
d50_n12 0.05 12 10.5
d50_n16 0.05 16 7.5
d75_unresolved 0.075 0 10.5
d75_n8 0.075 8 8.5
d75_n12 0.075 12 8.5
d75_n16 0.075 16 8.5
d75_n24 0.075 24 9.5"
echo "$runs" | while read -r name d n end extra; do
  if [ -n "${ONLY:-}" ] && ! echo " $ONLY " | grep -q " $name "; then continue; fi
  r="$out/$name"
  [ -f "$r/summary.json" ] && continue
  sets=""
  for kv in ${extra:-}; do sets="$sets --set $kv"; done
  if [ "$n" = 0 ]; then  # the unresolved twin: the default scene's 15 mm cells on the same section
    scene=cases/default.toml sets="$sets --set domain.height_m=0.3"
  else
    scene=cases/resolved/single_30mm_slurry_resolved.toml
    sets="$sets --set lattice.dx_m=$(/usr/bin/python3 -c "print($d / $n)")"
  fi
  # Exit 3: unstable; its summary.json is kept (a row needs its pick-up).
  "$exe" run "$scene" -q --set stones.diameter_m="$d" --set run.end_time_s="$end" --set output.vtk_every_s=0 \
    --set analysis.stop_at_pickup=true $sets --out "$r" || [ $? -eq 3 ]
done
/usr/bin/python3 cases/resolved/plot_pickup_convergence.py --runs "$out" \
  --csv docs/resolved/pickup_convergence.csv --png docs/resolved/pickup_convergence.png
# The pick-up report of the same folders (tools/report/report.py: the run table, the Fig. 10
# analogue with each resolved point's cells per diameter, resolved against unresolved), copied to
# docs/resolved/pickup_report.md.
"$exe" report "$out"
rm -rf docs/resolved/pickup_report && mkdir -p docs/resolved/pickup_report
cp "$out"/report/*.png docs/resolved/pickup_report/
{
  echo "# Pick-up report: the resolved slurry stones at 8-24 cells per diameter and their unresolved twins (reproduce: \`sh cases/resolved/pickup_convergence.sh\`)"
  tail -n +2 "$out/report.md" | sed -e 's|(report/|(pickup_report/|g' -e 's|`report/|`pickup_report/|g' -e "s|$(pwd)/||g"
  cat <<'NOTE'

## Notes

- This report holds the run folders present under the study's folder. docs/resolved/pickup_convergence.csv
  also keeps the rows of runs whose folders are gone (its column `source`), and
  docs/speed-vs-error.md reads the series against resolution and cost.
- d30_n16 has no unresolved pair here: it runs on a 0.2 m section, its twin on 0.3 m (d30_n8 gives
  the same onset and pick-up on both, 0.661 and 0.749 m/s).
- The 24-cell 75 mm run went unstable after its pick-up; its summary.json holds the pick-up
  (docs/crosscheck.md, "In the slurry": lifted at t = 8.20 s, unstable at 8.75 s).
NOTE
} > docs/resolved/pickup_report.md.tmp && mv docs/resolved/pickup_report.md.tmp docs/resolved/pickup_report.md
