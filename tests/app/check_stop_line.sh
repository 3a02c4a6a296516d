#!/bin/sh
# `ballast check` tells whether the run will stop at its pick-up (analysis.stop_at_pickup, with
# analysis.stop_delay_s) and after which event: the single-stone lift for one stone, 80 % of the
# group out for several (coupling/analysis/PickUp.h). Without the key there is no such line.
# Usage: check_stop_line.sh BALLAST SOURCE_DIR
set -eu
ballast=$1 src=$2
single="$src/cases/default.toml"
group="$src/cases/crosscheck/group_20mm_viscous_unresolved.toml"
expect() {  # expect PATTERN CASE [--set ...]: the check's stop line matches PATTERN whole (none: "")
  pattern=$1 case=$2
  shift 2
  out=$("$ballast" check "$case" "$@") || { echo "ballast check $case $* failed"; exit 1; }
  got=$(printf '%s\n' "$out" | grep '^stop ' || true)
  if [ -z "$pattern" ]; then
    [ -z "$got" ] || { echo "$case $*: unexpected stop line '$got'"; exit 1; }
  else
    printf '%s\n' "$got" | grep -qx "$pattern" || { echo "$case $*: stop line '$got', expected /$pattern/"; exit 1; }
  fi
}
expect "" "$single"
# The expected end: the inlet (0.2 m/s^2 from 0.5 s) at the 30 mm stone's settling velocity, 0.789
# m/s (coupling/analysis/PickUpEstimate.h), at 4.446 s, plus the delay: 4.796 s.
expect "stop  *0\.35 s after the single-stone pick-up (analysis\.stop_at_pickup).*to t = 6\.5 s.*expected end near t = 4\.79[0-9] s.*" "$single" \
  --set analysis.stop_at_pickup=true --set analysis.stop_delay_s=0.35
expect "stop  *0\.2 s after the group pick-up (80 % out) (analysis\.stop_at_pickup).*" "$group" \
  --set analysis.stop_at_pickup=true
echo "ballast check: no stop line by default; the delay and the event when analysis.stop_at_pickup is on"
