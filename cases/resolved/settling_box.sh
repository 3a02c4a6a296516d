#!/bin/sh
# Closed-box settling of the resolved route against ten Cate et al. (2002), fluid E2 (Re 4.1,
# rho_s/rho_f = 1.16): Bouzidi + TRT at 8, 12, 16 and 24 cells per diameter (~80 min on the shared
# 2-core machine, 63 of them the 24-cell run), then the variants of docs/speed-vs-error.md (simple
# bounce-back, regularized operator, single precision, no two-step load averaging) at 8-12 cells.
# Writes docs/resolved/settling_box_*.csv and docs/resolved/settling_box.png.
# Other fluids: settling_box_study --fluid E1|E3|E4 --cells 16 --out DIR.
set -e
cd "$(dirname "$0")/../.."
S=${SETTLING_STUDY:-./build/tests/coupling/settling_box_study}
OUT=${1:-out/settling_box}
mkdir -p docs/resolved
$S --cells 8,12,16,24 --out "$OUT/E2"
$S --cells 8,12 --boundary simple --out "$OUT/E2_simple"
$S --cells 8 --collision regularized --out "$OUT/E2_regularized"
$S --cells 8,12 --precision single --out "$OUT/E2_single"
$S --cells 8 --no-average --out "$OUT/E2_noavg"
for v in E2 E2_simple E2_regularized E2_single E2_noavg; do cp "$OUT/$v/settling_box.csv" "docs/resolved/settling_box_$v.csv"; done
/usr/bin/python3 cases/resolved/plot_settling.py "$OUT" docs/resolved/settling_box.png
