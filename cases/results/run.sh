#!/bin/sh
# Reproduces docs/results.md: the paper's single-stone size family (15-75 mm, slurry, Eq. 13 ramp,
# unresolved route on the default scene's 15 mm cells) as one sweep, then the report, copied into
# docs/. About 5 minutes on 2 cores. The other families (30 kg groups, Cv 2.7-24 %, the water
# experiment 10-50 mm) are sweeps of the same kind over cases/unresolved/*.toml and take hours.
#   sh cases/results/run.sh [OUT]      (default OUT: out/results)
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/results}
./build/ballast sweep cases/default.toml --set run.end_time_s=10.0 --set output.vtk_every_s=0 \
  --vary stones.diameter_m=0.015,0.03,0.05,0.075 --out "$out"
./build/ballast report "$out"
rm -rf docs/results && mkdir -p docs/results
cp "$out"/report/*.png docs/results/
{
  echo "# Results: the paper's single-stone size family (reproduce: \`sh cases/results/run.sh\`)"
  tail -n +2 "$out/report.md" | sed -e 's|(report/|(results/|g'
  cat <<'NOTE'

## What this report does not hold yet

- Only the unresolved route's single-stone family (15, 30, 50, 75 mm; the default scene: slurry,
  15 mm cells, a 0.6 m section, Eq. 13 ramp to 2 m/s at 10 s). The 30 kg group family, the
  concentration family Cv 2.7-24 % for 30 mm and the water experiment 10-50 mm (Table 2) are
  sweeps of the same command over `cases/unresolved/water_group_20mm.toml`-like scenes; one group
  run takes ~15 min here (docs/unresolved.md), so they are not in this report yet. The resolved
  route at 16+ cells per diameter costs hours per size on 2 cores (docs/crosscheck.md for one
  20 mm pair at 8 cells per diameter).
- "group" for a single stone is the time the stone left the 0.6 m section (80 % of the mass out).
NOTE
} > docs/results.md
echo "docs/results.md and docs/results/*.png written"
