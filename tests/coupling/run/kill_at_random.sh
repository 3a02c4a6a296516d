#!/bin/sh
# Runs killed by SIGKILL at five spread-out moments (issue 9): with a checkpoint every step
# (0.0005 s) and VTK output every second step, writing takes most of the run, so the kills land
# during output and during checkpoint writes as well as between them. The ramp is twice the
# case's (8 m/s^2) so that both stones leave the pipe (at 0.38-0.39 s) inside a 0.45 s run. After each kill every file
# the run left under its final name is whole (VTK files end with </VTKFile>, every series.csv row
# has the header's field count, no summary.json yet), and when a checkpoint exists
# `ballast run --restart` continues to the same series.csv, byte for byte, as the uninterrupted
# run. Usage: kill_at_random.sh BALLAST CASE WORKDIR
set -eu
ballast=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
sets="--set run.end_time_s=0.45 --set inlet.ramp_rate_m_s2=8 --set output.vtk_every_s=0.001 --set checkpoint.every_s=0.0005"
t0=$(date +%s.%N)
"$ballast" run "$case" $sets --out "$work/whole" -q
length=$(echo "$(date +%s.%N) $t0" | awk '{print $1 - $2}')
restarted=0
for k in 1 2 3 4 5; do
  dir="$work/killed$k"
  # Kill moments spread over the run: (k - 0.5)/5 of its length, jittered by +-25 % of a slot.
  delay=$(awk -v k="$k" -v L="$length" 'BEGIN { srand(k); print L * ((k - 0.5) / 5 + (rand() - 0.5) / 10) }')
  "$ballast" run "$case" $sets --out "$dir" -q &
  pid=$!
  sleep "$delay"
  kill -9 $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
  [ -f "$dir/summary.json" ] && { echo "kill $k after ${delay}s: the run had ended"; continue; }
  for f in $(find "$dir" -name '*.vti' -o -name '*.vtp' -o -name '*.pvd'); do
    [ "$(tail -c 12 "$f" | tr -d '\n ')" = "</VTKFile>" ] || { echo "kill $k: $f is not whole"; exit 1; }
  done
  if [ -f "$dir/series.csv" ]; then
    awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$dir/series.csv" ||
      { echo "kill $k: series.csv has a broken row"; exit 1; }
  fi
  # A temporary left behind means the kill came in the middle of a write (it is never read).
  during=$(find "$dir" -name '*.tmp*' | sed "s|$dir/||" | tr '\n' ' ')
  what="files whole${during:+ (killed while writing $during)}"
  if [ -f "$dir/checkpoint.h5" ]; then
    "$ballast" run --restart "$dir" -q
    cmp "$work/whole/series.csv" "$dir/series.csv"
    restarted=$((restarted + 1))
    what="$what, restart identical"
  fi
  echo "kill $k after ${delay}s of ${length}s: $what"
done
[ "$restarted" -ge 3 ] || { echo "only $restarted of 5 kills came after a checkpoint: make the case longer"; exit 1; }
echo "5 kills: every file whole, $restarted restarts identical to the uninterrupted run"
