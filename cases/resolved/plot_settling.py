#!/usr/bin/python3
"""Figure of the closed-box settling study (cases/resolved/settling_box.sh): settling velocity of the
ten Cate E2 sphere against time at each resolution beside the measured u_max, and the error of u_max
against cells per diameter and against wall time (the speed-against-error view).
    plot_settling.py OUT_DIR PNG"""
import csv
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, png = Path(sys.argv[1]), Path(sys.argv[2])
fig, ax = plt.subplots(1, 3, figsize=(15, 4))
for f in sorted((out / "E2").glob("settling_E2_*.csv"), key=lambda p: int(p.stem.split("_")[-1])):
    rows = list(csv.DictReader(f.open()))
    ax[0].plot([float(r["t_s"]) for r in rows], [-float(r["v_z_m_s"]) for r in rows], label=f.stem.split("_")[-1] + " cells/d")
table = list(csv.DictReader((out / "E2" / "settling_box.csv").open()))
ax[0].axhline(float(table[0]["reference_m_s"]), color="k", ls="--", label="ten Cate E2, measured u_max")
ax[0].set_xlabel("t (s)"); ax[0].set_ylabel("settling velocity (m/s)"); ax[0].legend(); ax[0].grid(alpha=0.3)
labels = {"E2": "Bouzidi, TRT, double", "E2_simple": "simple bounce-back", "E2_regularized": "regularized",
          "E2_single": "single precision", "E2_noavg": "no two-step averaging"}
for v, label in labels.items():
    f = out / v / "settling_box.csv"
    if not f.exists():
        continue
    rows = list(csv.DictReader(f.open()))
    cells = [float(r["cells_per_diameter"]) for r in rows]
    err = [100 * abs(float(r["error"])) for r in rows]
    wall = [float(r["wall_s"]) for r in rows]
    ax[1].plot(cells, err, "o-", label=label)
    ax[2].plot(wall, err, "o-", label=label)
for a in ax[1:]:
    a.axhspan(0, 5, color="tab:green", alpha=0.08)
    a.set_ylabel("|u_max error| vs ten Cate E2 (%)"); a.grid(alpha=0.3); a.legend(fontsize=8)
ax[1].set_xlabel("cells per diameter")
ax[2].set_xlabel("wall time (s, shared 2-core machine)"); ax[2].set_xscale("log")
fig.tight_layout()
tmp = png.with_name(png.stem + ".tmp.png")
fig.savefig(tmp, dpi=110)
tmp.replace(png)
