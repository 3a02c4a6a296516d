#!/bin/sh
# The paper's water experiment (Table 2) by the paper's own protocol: per stone size a few runs,
# each holding one water velocity for 10 s (cases/unresolved/water_group_table2.toml: 10 kg group,
# 200 mm pipe, h = 2 m, standard k-epsilon, Eqs. 6-8), velocities around the experiment's value.
# The pick-up velocity of a size is the lowest velocity that carried 80 % of the mass out
# (`ballast report`, section "Table 2 analogue"). 5-10 min per run on 2 cores (the 10 mm group,
# 8925 stones, is left out: hours).
#   sh cases/results/table2.sh [OUT] [SIZES]    (default out/table2, "20 50 30 40"; writes docs/table2.md)
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/table2}
sizes=${2:-20 50 30 40}
for d in $sizes; do
  case $d in
    10) us="0.45 0.5 0.55" ;;                   # experiment 0.52 m/s
    20) us="0.6 0.65 0.7 0.75 0.8 0.9 1.0" ;;   # 0.65
    30) us="0.75 0.8 0.85 0.95 1.05" ;;         # 0.77
    40) us="0.8 0.85 0.9 1.0 1.1" ;;            # 0.85
    50) us="0.85 0.9 0.95 1.05 1.15 1.25" ;;    # 0.91
    *) echo "table2.sh: no velocities for $d mm" >&2; exit 2 ;;
  esac
  for u in $us; do  # one sweep folder per run: a longer list only adds runs
    ./build/ballast sweep cases/unresolved/water_group_table2.toml --set stones.diameter_m=$(echo "$d" | awk "{print \$1 / 1000}") \
      --vary inlet.ramp_max_m_s=$u --out "$out/d${d}mm_u$u"
  done
done
./build/ballast report "$out"
rm -rf docs/table2 && mkdir -p docs/table2
cp "$out"/report/*.png docs/table2/
{
  echo "# Table 2 analogue: the water experiment by the paper's protocol (reproduce: \`sh cases/results/table2.sh\`)"
  echo
  echo "Sizes run: $sizes mm. Discussion: docs/unresolved.md, \"The water experiment by the paper's protocol\"."
  tail -n +2 "$out/report.md" | sed -e 's|(report/|(table2/|g'
} > docs/table2.md
echo "report: $out/report.md, docs/table2.md"
