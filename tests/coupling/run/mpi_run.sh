#!/bin/sh
# `ballast run` on several MPI ranks (issue 8): the same scene run by plain `ballast` and by
# `mpirun -np RANKS ballast-mpi` (the fluid split along the pipe axis; stones, when the scene has
# them, held by every rank: a replicated DEM, or with --set coupling.dem_decomposition=slabs each
# rank integrating the stones of its slab, coupling/unresolved/UnresolvedCoupling.h). The fluid
# fields and the stones at the last output are bit-identical (ParaView reads the .pvti of the
# pieces and the stones' .vtp, check_ranks_run.py); so is every stone column of the series, while
# the fluid's sums over the blocks agree to round-off (compare_ranks_series.py); a run on RANKS
# stopped at its checkpoint (STOP_S) and restarted ends with the same series.csv, byte for byte,
# and the same fields as the uninterrupted one.
# Usage: mpi_run.sh BALLAST BALLAST_MPI MPIEXEC PVPYTHON CASE WORKDIR STOP_S END_S RANKS [--set K=V ...]
set -eu
ballast=$1 mpi=$2 mpiexec=$3 pvpython=$4 case=$5 work=$6 stop=$7 end=$8 ranks=$9
shift 9
here=$(dirname "$0")
rm -rf "$work" && mkdir -p "$work"
"$ballast" run "$case" "$@" --set run.end_time_s="$end" --out "$work/one" -q
"$mpiexec" -np "$ranks" --oversubscribe "$mpi" run "$case" "$@" --set run.end_time_s="$end" --out "$work/many" -q
"$mpiexec" -np "$ranks" --oversubscribe "$mpi" run "$case" "$@" --set run.end_time_s="$stop" --out "$work/restarted" -q
"$mpiexec" -np "$ranks" --oversubscribe "$mpi" run --restart "$work/restarted" --set run.end_time_s="$end" -q
# A checkpoint of several blocks refuses a one-rank restart, naming the rank count.
if "$ballast" run --restart "$work/many" -q 2> "$work/refused.txt"; then
  echo "a one-rank restart of a $ranks-rank checkpoint was accepted"; exit 1
fi
grep -q "mpirun -np $ranks" "$work/refused.txt"
cmp "$work/many/series.csv" "$work/restarted/series.csv"
python3 "$here/compare_ranks_series.py" "$work/one/series.csv" "$work/many/series.csv"
# With coupling.dem_decomposition = "slabs", stones must have changed rank in the DEM sub-steps
# (summary.json's dem_slab_moves), or the moves were not tested.
python3 - "$work/many/summary.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))["results"]
if "dem_slab_moves" in r:
    if r["dem_slab_moves"] < 1: sys.exit("no stone changed rank in the DEM sub-steps")
    print(f"{r['dem_slab_moves']} stone moves between the ranks' DEM slabs")
EOF
"$pvpython" "$here/../output/check_ranks_run.py" "$work/one" "$work/many" "$work/restarted"
echo "$ranks ranks: fluid and stones bit-identical to one rank, series to round-off, restart bit for bit"
