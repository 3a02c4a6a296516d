#!/usr/bin/python3
"""The single-stone slurry pick-up against resolution and cost, both routes
(cases/resolved/pickup_convergence.sh; discussion in docs/crosscheck.md, "In the slurry").

    plot_pickup_convergence.py [--runs DIR] --csv CSV --png PNG [--paper paper.toml]

--runs DIR: rebuild CSV from the run folders DIR/*/summary.json first (rows of folders that are
gone are kept from the old CSV, so a partial rerun adds to the table; the column `source` says
where a row came from); without it, plot CSV as is.
Left: pick-up against cells per diameter, the unresolved twin and the paper (Fig. 10) as lines.
Right: difference to the paper against the cost, fluid cell updates (cells x steps: a measure
that does not depend on the machine; the wall times of the CSV come from a shared machine).
The paper gives single-stone values for 30 and 75 mm only (../shared/reference/paper.toml).
"""
import argparse
import csv
import json
import os
import tomllib
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
FIELDS = ["run", "stone_mm", "route", "cells_per_diameter", "grid", "steps", "cell_updates",
          "onset_m_s", "pickup_m_s", "pickup_time_s", "status", "wall_s", "mlups", "source"]


def row_of(folder, j):
    """One CSV row from a run folder and its summary.json j; None without a single-stone pick-up."""
    d, p = j["derived"], j["results"].get("pickup") or {}
    single = p.get("single_stone_lifted")
    if single is None:
        return None
    onset = p.get("onset") or {}
    diameter = j["inputs"]["stones"]["diameter_m"]
    route = (d.get("stones") or {}).get("route") or j["inputs"].get("coupling", {}).get("route", "unresolved")
    nx, ny, nz = d["cells"]
    # Steps to the pick-up: the cost of the answer, whatever the run did after it.
    steps = round(single["time_s"] / d["dt_s"])
    return {"run": folder.name, "stone_mm": round(1000 * diameter, 3), "route": route,
            "cells_per_diameter": round(diameter / d["dx_m"], 3), "grid": f"{nx}x{ny}x{nz}",
            "steps": steps, "cell_updates": d["fluid_cells"] * steps,
            "onset_m_s": f'{onset.get("inlet_velocity_m_s", float("nan")):.4f}',
            "pickup_m_s": f'{single["inlet_velocity_m_s"]:.4f}', "pickup_time_s": f'{single["time_s"]:.4f}',
            "status": j["status"], "wall_s": f'{j["performance"]["wall_time_s"]:.0f}',
            "mlups": f'{j["performance"]["mlups"]:.1f}', "source": "summary.json"}


def rebuild(runs, csv_path):
    rows = {}
    if csv_path.exists():
        rows = {r["run"]: r for r in csv.DictReader(csv_path.open())}
    for s in sorted(runs.glob("*/summary.json")):
        j = json.loads(s.read_text())
        r = row_of(s.parent, j)
        if r is None:
            print(f"{s.parent}: no single-stone pick-up in its summary.json (status {j['status']}): no row; "
                  "remove the folder to rerun it with a later end time")
        else:
            rows[r["run"]] = r
    tmp = csv_path.with_suffix(".tmp")
    with tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        for r in sorted(rows.values(), key=lambda r: (float(r["stone_mm"]), r["route"], float(r["cells_per_diameter"]))):
            w.writerow(r)
    os.replace(tmp, csv_path)


def plot(csv_path, png, paper):
    rows = list(csv.DictReader(csv_path.open()))
    ref = tomllib.loads(paper.read_text())["working_condition"]["single_pickup_m_s"] if paper.exists() else {}
    fig, ax = plt.subplots(1, 2, figsize=(14, 4.8))
    for k, mm in enumerate(sorted({float(r["stone_mm"]) for r in rows})):
        colour = f"C{k}"
        mine = [r for r in rows if float(r["stone_mm"]) == mm]
        res = sorted((r for r in mine if r["route"] == "resolved"), key=lambda r: float(r["cells_per_diameter"]))
        unres = [r for r in mine if r["route"] != "resolved"]
        paper_v = ref.get(f"d{mm:g}mm")
        ax[0].plot([float(r["cells_per_diameter"]) for r in res], [float(r["pickup_m_s"]) for r in res], "s-",
                   color=colour, label=f"{mm:g} mm, resolved")
        for r in unres:
            ax[0].axhline(float(r["pickup_m_s"]), color=colour, ls="--", lw=1,
                          label=f"{mm:g} mm, unresolved ({float(r['cells_per_diameter']):.1f} cells/d)")
        if paper_v is not None:
            ax[0].axhline(paper_v, color=colour, ls=":", lw=1.5, label=f"{mm:g} mm, paper (Fig. 10)")
            for group, marker in ((res, "s-"), (unres, "o")):
                ax[1].plot([float(r["cell_updates"]) for r in group],
                           [100 * (float(r["pickup_m_s"]) / paper_v - 1) for r in group], marker, color=colour,
                           label=f"{mm:g} mm, {'resolved' if group is res else 'unresolved'}")
    ax[0].set_xlabel("cells per stone diameter")
    ax[0].set_ylabel("single-stone pick-up, inlet velocity (m/s)")
    ax[0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax[1].axhline(0, color="k", lw=0.8)
    ax[1].set_xscale("log")
    ax[1].set_xlabel("fluid cell updates to the pick-up (cells x steps)")
    ax[1].set_ylabel("pick-up against the paper's FLUENT + EDEM value (%)")
    ax[1].legend(fontsize=7)
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Single stone in the slurry (Eq. 12), Eq. 13 ramp, 0.3 m section of the 300 mm pipe "
                 "(30 mm at 16 cells: 0.2 m)", fontsize=10)
    fig.tight_layout()
    tmp = png.with_name(png.stem + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png)


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--runs", type=Path)
    a.add_argument("--csv", type=Path, required=True)
    a.add_argument("--png", type=Path, required=True)
    a.add_argument("--paper", type=Path, default=REPO.parent / "shared" / "reference" / "paper.toml")
    o = a.parse_args()
    if o.runs:
        rebuild(o.runs, o.csv)
    plot(o.csv, o.png, o.paper)


if __name__ == "__main__":
    main()
