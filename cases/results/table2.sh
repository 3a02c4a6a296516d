#!/bin/sh
# The paper's water experiment (Table 2) by the paper's own protocol: per stone size a few runs,
# each holding one water velocity for 10 s (cases/unresolved/water_group_table2.toml: 10 kg group,
# 200 mm pipe, h = 2 m, standard k-epsilon, Eqs. 6-8), velocities around the experiment's value.
# The pick-up velocity of a size is the lowest velocity that carried 80 % of the mass out
# (`ballast report`, section "Table 2 analogue"). 5-10 min per run on 2 cores (the 10 mm group,
# 8925 stones, is left out: hours).
#   sh cases/results/table2.sh [OUT] [SIZES]    (default out/table2, "20 50 30 40")
# One sweep folder per size and velocity list: the report gathers a size's runs from all of them.
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/table2}
sizes=${2:-20 50 30 40}
for d in $sizes; do
  case $d in
    10) us=0.45,0.5,0.55 ;;   # experiment 0.52 m/s
    20) us=0.7,0.75,0.8 ;;    # 0.65 (0.6 and 0.65 did not carry the group out either)
    30) us=0.75,0.8,0.85 ;;   # 0.77
    40) us=0.8,0.85,0.9 ;;    # 0.85
    50) us=1.05,1.15,1.25 ;;  # 0.91 (0.85, 0.9 and 0.95 did not carry the group out)
    *) echo "table2.sh: no velocities for $d mm" >&2; exit 2 ;;
  esac
  ./build/ballast sweep cases/unresolved/water_group_table2.toml --set stones.diameter_m=$(echo "$d" | awk "{print \$1 / 1000}") \
    --vary inlet.ramp_max_m_s=$us --out "$out/d${d}mm_u$(echo "$us" | tr , _)"
done
./build/ballast report "$out"
echo "report: $out/report.md"
