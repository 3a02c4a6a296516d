#!/bin/sh
# Closed-box settling of the resolved route against ten Cate et al. (2002), fluid E2 (Re 4.1,
# rho_s/rho_f = 1.16) at 8, 12, 16 and 24 cells per diameter (~40 min on 2 cores, most of it the
# 24-cell run), then E1 and E4 at 16 cells. Writes docs/resolved/settling_box_*.csv and
# docs/resolved/settling_box.png (velocity against time beside the measured u_max).
set -e
cd "$(dirname "$0")/../.."
S=${SETTLING_STUDY:-./build/tests/coupling/settling_box_study}
OUT=${1:-out/settling_box}
mkdir -p docs/resolved
$S --fluid E2 --cells 8,12,16,24 --out "$OUT/E2"
$S --fluid E1 --cells 16 --out "$OUT/E1"
$S --fluid E4 --cells 16 --out "$OUT/E4"
for f in E1 E2 E4; do cp "$OUT/$f/settling_box.csv" "docs/resolved/settling_box_$f.csv"; done
/usr/bin/python3 - "$OUT" <<'PY'
import csv, sys
from pathlib import Path
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = Path(sys.argv[1])
fig, ax = plt.subplots(1, 2, figsize=(11, 4))
for f in sorted(out.glob("E2/settling_E2_*.csv"), key=lambda p: int(p.stem.split("_")[-1])):
    rows = list(csv.DictReader(f.open()))
    ax[0].plot([float(r["t_s"]) for r in rows], [-float(r["v_z_m_s"]) for r in rows], label=f.stem.split("_")[-1] + " cells/d")
ref = [r for r in csv.DictReader((out / "E2" / "settling_box.csv").open())]
ax[0].axhline(float(ref[0]["reference_m_s"]), color="k", ls="--", label="ten Cate E2, measured u_max")
ax[0].set_xlabel("t (s)"); ax[0].set_ylabel("settling velocity (m/s)"); ax[0].legend(); ax[0].grid(alpha=0.3)
ax[1].plot([float(r["cells_per_diameter"]) for r in ref], [100 * float(r["error"]) for r in ref], "o-")
ax[1].axhspan(-5, 5, color="tab:green", alpha=0.1, label="5 %")
ax[1].set_xlabel("cells per diameter"); ax[1].set_ylabel("u_max error vs ten Cate E2 (%)"); ax[1].grid(alpha=0.3); ax[1].legend()
fig.tight_layout()
fig.savefig("docs/resolved/settling_box.tmp.png", dpi=110)
Path("docs/resolved/settling_box.tmp.png").replace("docs/resolved/settling_box.png")
PY
cat docs/resolved/settling_box_*.csv
