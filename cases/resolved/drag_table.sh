#!/bin/sh
# Full drag calibration table of the resolved route (long: hours on 2 cores). Writes
# out/resolved_drag/drag.csv and one drag.csv per run below (Re,n,cells_per_diameter,Cd,reference_Cd,error,...,rule,
# cd_uncertainty,...), which the unresolved route can load as a drag law.
# Boxes: Re <= 10 in W = 12 D, L = 24 D (the inlet 8 D upstream: at Re 10 an inlet 4 D upstream
# raises Cd by 1.6 %, docs/resolved.md); Re >= 100 in W = 8 D, L = 12 D (blockage 1.6 %). Re 300
# and 1000 shed vortices and stop by the stationary rule (coupling/resolved/drag/DragConvergence.h).
set -e
B=${BALLAST:-./build/ballast}
OUT=${1:-out/resolved_drag}
$B drag --re 1,10 --cells-per-diameter 8,16 --n 1 --width 12 --length 24 --out "$OUT/newtonian_low_re"
$B drag --re 100 --cells-per-diameter 16,24 --n 1 --width 8 --length 12 --out "$OUT/newtonian"
# tau < 0.53 (Re 100 at 8 cells, Re 300): TRT diverges at the inlet there (docs/speed-vs-error.md)
$B drag --re 100 --cells-per-diameter 8 --n 1 --width 8 --length 12 --collision regularized --out "$OUT/newtonian_reg"
$B drag --re 300 --cells-per-diameter 8,16,24 --n 1 --width 8 --length 12 --collision regularized --out "$OUT/newtonian_reg300"
$B drag --re 1000 --cells-per-diameter 16 --n 1 --width 8 --length 12 --les --collision regularized --out "$OUT/newtonian_les"
$B drag --re 1,10,100 --cells-per-diameter 16 --n 0.5,0.22 --width 8 --length 12 --out "$OUT/power_law"
# One table for coupling.drag_table_csv: the rows of all runs (written whole, then renamed).
{ head -n 1 "$OUT/newtonian/drag.csv"; for f in "$OUT"/*/drag.csv; do tail -n +2 "$f"; done; } > "$OUT/drag.csv.tmp"
mv "$OUT/drag.csv.tmp" "$OUT/drag.csv"
