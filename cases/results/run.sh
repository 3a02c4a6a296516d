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
sed -e 's|(report/|(results/|g' -e "s|\`$out\`|\`out/results\` (\`sh cases/results/run.sh\`)|" "$out/report.md" > docs/results.md
echo "docs/results.md and docs/results/*.png written"
