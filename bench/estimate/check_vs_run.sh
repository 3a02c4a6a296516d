#!/usr/bin/env bash
# `ballast check`'s run-time estimate against the measured run (issue 7: within a factor 1.5).
# For each scene: the estimate printed by check, then the run, its wall time from summary.json
# (performance.wall_time_s), and the ratio. Run on an otherwise idle machine, from the repository
# root after the Release build. Writes docs/estimate/check_vs_run.csv and prints a Markdown table.
# Usage: bash bench/estimate/check_vs_run.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-out/estimate}"
mkdir -p "$out" docs/estimate
csv=docs/estimate/check_vs_run.csv
echo "scene,overrides,estimate_s,measured_s,ratio" > "$csv.tmp"
run_one() {  # name case [--set k=v ...]
  local name="$1" case="$2"; shift 2
  local est check
  check=$(build/ballast check "$case" "$@")
  # A run that stops at its pick-up (analysis.stop_at_pickup): the estimate of the stop line.
  est=$(echo "$check" | sed -n 's/^stop .*expected end near t = [0-9.e+]* s, ~\([0-9.e+]*\) s of run time.*/\1/p')
  [ -n "$est" ] || est=$(echo "$check" | sed -n 's/^run time *~\([0-9.e+]*\) s.*/\1/p')
  rm -rf "$out/$name"
  build/ballast run "$case" "$@" --out "$out/$name" -q > /dev/null || true
  local wall
  wall=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['performance']['wall_time_s'])" "$out/$name/summary.json")
  local ratio
  ratio=$(/usr/bin/python3 -c "print(f'{$est / $wall:.3f}')")
  echo "$name,\"$*\",$est,$wall,$ratio" >> "$csv.tmp"
  printf '| %s | %s | %.1f | %.1f | %s |\n' "$name" "$*" "$est" "$wall" "$ratio"
}
echo "| scene | overrides | estimate (s) | measured (s) | estimate / measured |"
echo "|---|---|---|---|---|"
run_one default cases/default.toml
run_one hard_fluid_3p5 cases/hard/pipe_slurry_3p5.toml --set run.end_time_s=1.0
run_one unresolved_75mm cases/unresolved/single_75mm_slurry.toml --set run.end_time_s=4.0
run_one resolved_20mm cases/crosscheck/single_20mm_viscous_resolved.toml --set run.end_time_s=0.6
run_one group_30mm cases/unresolved/slurry_group_30mm_section.toml --set run.end_time_s=6.0
# Groups through their whole lifting phase (the probe sees them at rest; they move, spread and
# leave afterwards): the resolved and unresolved cross-check groups, and the 20 mm water group of
# Table 2 held at 0.90 m/s for 10 s (carried out).
run_one group_resolved_20mm cases/crosscheck/group_20mm_viscous_resolved.toml
run_one group_unresolved_20mm cases/crosscheck/group_20mm_viscous_unresolved.toml
run_one water_group_20mm cases/unresolved/water_group_table2.toml --set inlet.ramp_max_m_s=0.9
# Runs that stop at their pick-up: the estimate is that of the expected end (the inlet reaching the
# stone's settling velocity; for a group plus its rise out of the section), not of run.end_time_s.
run_one default_stopped cases/default.toml --set analysis.stop_at_pickup=true
run_one unresolved_75mm_stopped cases/unresolved/single_75mm_slurry.toml --set analysis.stop_at_pickup=true
run_one group_unresolved_20mm_stopped cases/crosscheck/group_20mm_viscous_unresolved.toml --set analysis.stop_at_pickup=true
mv "$csv.tmp" "$csv"
