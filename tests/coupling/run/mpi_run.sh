#!/bin/sh
# `ballast run` on two MPI ranks (issue 8): the same scene run by plain `ballast` and by
# `mpirun -np 2 ballast-mpi` (the fluid split along the pipe axis). The fluid fields at every
# output are bit-identical (ParaView reads the .pvti of the pieces, check_ranks_run.py); the series'
# sums over the blocks agree to round-off (their summation order differs: 1e-12 of each column's
# largest value); a two-rank run stopped at its checkpoint and restarted ends with the same
# series.csv, byte for byte, and the same fields as the uninterrupted one.
# Usage: mpi_run.sh BALLAST BALLAST_MPI MPIEXEC PVPYTHON CASE WORKDIR
set -eu
ballast=$1 mpi=$2 mpiexec=$3 pvpython=$4 case=$5 work=$6
here=$(dirname "$0")
rm -rf "$work" && mkdir -p "$work"
"$ballast" run "$case" --out "$work/one" -q
"$mpiexec" -np 2 --oversubscribe "$mpi" run "$case" --out "$work/two" -q
"$mpiexec" -np 2 --oversubscribe "$mpi" run "$case" --set run.end_time_s=0.5 --out "$work/restarted" -q
"$mpiexec" -np 2 --oversubscribe "$mpi" run --restart "$work/restarted" --set run.end_time_s=1.0 -q
# A checkpoint of two blocks refuses a one-rank restart, naming the rank count.
if "$ballast" run --restart "$work/two" -q 2> "$work/refused.txt"; then
  echo "a one-rank restart of a two-rank checkpoint was accepted"; exit 1
fi
grep -q "mpirun -np 2" "$work/refused.txt"
cmp "$work/two/series.csv" "$work/restarted/series.csv"
python3 - "$work/one/series.csv" "$work/two/series.csv" <<'PY'
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(a) == len(b) > 10, (len(a), len(b))
for col in a[0]:
    x, y = [float(r[col]) for r in a], [float(r[col]) for r in b]
    scale = max(1e-300, max(abs(v) for v in x))
    worst = max(abs(p - q) for p, q in zip(x, y)) / scale
    assert worst <= 1e-12, f"series column {col}: two ranks differ from one by {worst:.3g} of its largest value"
print(f"series.csv: {len(a)} rows, every column within 1e-12 of the one-rank run")
PY
"$pvpython" "$here/../output/check_ranks_run.py" "$work/one" "$work/two" "$work/restarted"
echo "two ranks: fluid bit-identical to one rank, series to round-off, restart bit for bit"
