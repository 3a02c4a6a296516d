#!/bin/sh
# Drag error against resolution and cost per boundary scheme and operator (issue 7): a fixed
# sphere at Re 10 in the W = 8 D periodic box; Bouzidi and simple bounce-back with TRT, Bouzidi
# with the regularized operator; 8 and 12 cells per diameter (~12 min on 2 idle cores). Writes docs/resolved/drag_schemes.csv and docs/resolved/drag_schemes.png.
set -e
B=${BALLAST:-./build/ballast}
OUT=${1:-out/drag_schemes}
$B drag --re 10 --cells-per-diameter 8,12 --out "$OUT/bouzidi"
$B drag --re 10 --cells-per-diameter 8,12 --simple --out "$OUT/simple"
$B drag --re 10 --cells-per-diameter 8,12 --collision regularized --out "$OUT/regularized"
/usr/bin/python3 "$(dirname "$0")/plot_drag_schemes.py" "$OUT"
