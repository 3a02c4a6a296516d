#!/bin/sh
# Full drag calibration table of the resolved route (long: hours on 2 cores). Writes
# out/resolved_drag/drag.csv (Re,n,cells_per_diameter,Cd,reference_Cd,error,...), which the
# unresolved route can load as a drag law. W = 8 D periodic box (blockage 1.6 %), L = 12 D.
set -e
B=${BALLAST:-./build/ballast}
OUT=${1:-out/resolved_drag}
$B drag --re 1,10,100,300 --cells-per-diameter 8,16,24 --n 1 --width 8 --length 12 --out "$OUT/newtonian"
$B drag --re 1000 --cells-per-diameter 16 --n 1 --width 8 --length 12 --les --out "$OUT/newtonian_les"
$B drag --re 1,10,100 --cells-per-diameter 16 --n 0.5,0.22 --width 8 --length 12 --out "$OUT/power_law"
