"""Plot of cases/resolved/drag_schemes.sh: Cd error against wall time per boundary scheme and operator.

Two errors per run: against Schiller-Naumann (the unconfined sphere; the W = 8 D periodic box
adds its confinement, the same for every scheme and resolution), and against the finest Bouzidi
run (the discretisation error alone, as far as 12 cells resolve it).
Usage: /usr/bin/python3 cases/resolved/plot_drag_schemes.py OUT_DIR
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = Path(sys.argv[1])
rows = []
VARIANTS = (("bouzidi", "Bouzidi, TRT", "o"), ("simple", "simple bounce-back, TRT", "s"),
            ("regularized", "Bouzidi, regularized", "^"))
for scheme, _, _ in VARIANTS:
    for r in csv.DictReader(open(out / scheme / "drag.csv")):
        r["scheme"] = scheme
        rows.append(r)
best = max((r for r in rows if r["scheme"] == "bouzidi"), key=lambda r: float(r["cells_per_diameter"]))
cd_best = float(best["Cd"])
docs = Path("docs/resolved")
docs.mkdir(parents=True, exist_ok=True)
with open(docs / "drag_schemes.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["scheme", "Re", "cells_per_diameter", "Cd", "error_vs_schiller_naumann", "error_vs_finest_bouzidi", "wall_s", "steps"])
    for r in rows:
        w.writerow([r["scheme"], r["Re"], r["cells_per_diameter"], r["Cd"], r["error"],
                    f"{float(r['Cd']) / cd_best - 1:.5f}", r["wall_s"], r["steps"]])
fig, ax = plt.subplots(figsize=(6, 4))
for scheme, label, marker in VARIANTS:
    sel = [r for r in rows if r["scheme"] == scheme]
    t = [float(r["wall_s"]) for r in sel]
    ax.plot(t, [100 * float(r["error"]) for r in sel], marker + "-", label=f"{label}: vs Schiller-Naumann")
    ax.plot(t, [100 * (float(r["Cd"]) / cd_best - 1) for r in sel], marker + "--", mfc="none",
            label=f"{label}: vs Bouzidi TRT at {best['cells_per_diameter']} cells")
    for r, x in zip(sel, t):
        ax.annotate(f"{r['cells_per_diameter']}", (x, 100 * float(r["error"])), textcoords="offset points", xytext=(4, 4))
ax.set_xscale("log")
ax.set_xlabel("wall time (s, 2 threads)")
ax.set_ylabel("Cd error (%)")
ax.set_title("Fixed sphere, Re 10, W = 8 D periodic box (labels: cells per diameter)", fontsize=9)
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(docs / "drag_schemes.png", dpi=120)
print(open(docs / "drag_schemes.csv").read())
