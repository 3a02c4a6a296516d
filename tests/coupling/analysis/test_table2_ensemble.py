#!/usr/bin/env python3
"""tools/report/table2_ensemble.py on a synthetic ensemble with known answers.

Reference: residuals that are linear in the held velocity U per seed, r_s(U) = a_s - b (U - U0),
so the linear interpolation between the two held velocities around 0.2 is exact and the crossing
is U_s = U0 + (a_s - 0.2) / b in closed form (checked to 1e-12). Mean, standard deviation and
standard error of the crossings are checked against the formulas; the protocol answer (lowest
held U below 0.2) against the grid; a seed that never falls below 0.2 leaves the size without a
pick-up; an unfinished run stops the tool with its path. Usage: test_table2_ensemble.py TOOL DIR
"""
import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys

tool, work = sys.argv[1], sys.argv[2]
spec = importlib.util.spec_from_file_location("table2_ensemble", tool)
t2 = importlib.util.module_from_spec(spec)
spec.loader.exec_module(t2)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def write(out, d, seed, u, residual, status="completed"):
    run = os.path.join(out, f"d{d}mm", f"seed{seed}_u{u}", "runs", f"inlet.ramp_max_m_s={u}")
    os.makedirs(run, exist_ok=True)
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"status": status, "results": {"residual_mass_fraction": residual},
                   "performance": {"wall_time_s": 60.0}}, f)


shutil.rmtree(work, ignore_errors=True)
out = os.path.join(work, "runs")
us = ["0.70", "0.75", "0.80"]
u0, b = 0.75, 4.0                     # residual falls 0.2 per 0.05 m/s
a = {1: 0.25, 2: 0.18, 3: 0.21}       # residual at U0 per seed
for s, a_s in a.items():
    for u in us:
        write(out, 20, s, u, a_s - b * (float(u) - u0))
# 50 mm: seed 2 never carries in the range.
for s in (1, 2):
    for u in us:
        write(out, 50, s, u, 0.3 if s == 2 else 0.5 - 4.0 * (float(u) - 0.70))

paper = {"diameters_mm": [20, 50], "experiment_m_s": [0.65, 0.91], "paper_simulation_m_s": [0.70, 0.97],
         "paper_simulation_error_mean_pct": 5.61, "paper_simulation_error_max_pct": 7.69}
table3 = {"restitution": {"ballast_ballast": 0.35, "ballast_wall": 0.55},
          "sliding_friction": {"ballast_ballast": 1.0, "ballast_wall": 0.5},
          "rolling_friction": {"ballast_ballast": 0.05, "ballast_wall": 0.15}}
runs, walls, models = t2.load_runs(out, table3)
rows = {r["d"]: r for r in t2.analyse(runs, paper)}
check(len(walls) == 15, f"15 runs read, got {len(walls)}")

r20 = rows[20]
exact = {s: u0 + (a_s - 0.2) / b for s, a_s in a.items()}
for s in a:
    kind, u = r20["cross"][s]
    check(kind == "=" and abs(u - exact[s]) < 1e-12, f"20 mm seed {s}: crossing {u} against {exact[s]}")
m = sum(exact.values()) / 3
sd = math.sqrt(sum((x - m) ** 2 for x in exact.values()) / 2)
check(abs(r20["pickup"] - m) < 1e-12, f"20 mm mean crossing {r20['pickup']} against {m}")
check(abs(r20["sd"] - sd) < 1e-12 and abs(r20["se"] - sd / math.sqrt(3)) < 1e-12, "20 mm sd and se")
check(abs(r20["error"] - (m / 0.65 - 1) * 100) < 1e-9, "20 mm error against the experiment")
# protocol: seed 1 (0.25 at 0.75) carries first at 0.80; seed 2 (0.18 at 0.75) at 0.75; seed 3 at 0.80.
check(r20["protocol"] == {1: 0.80, 2: 0.75, 3: 0.80}, f"20 mm protocol {r20['protocol']}")
mean_at_u0 = sum(a.values()) / 3
check(abs(r20["mean_cross"][1] - (u0 + (mean_at_u0 - 0.2) / b)) < 1e-12, "20 mm mean-curve crossing")

r50 = rows[50]
check(r50["cross"][2] == (">", 0.80), f"50 mm seed 2 never carries: {r50['cross'][2]}")
check("pickup" not in r50, "50 mm: no ensemble pick-up when a seed is not bracketed")
check(r50["protocol"][2] is None, "50 mm seed 2: no protocol answer")

# The whole tool writes its page and figure; an unfinished run stops it with the run's path.
doc, toml = os.path.join(work, "doc"), os.path.join(work, "paper.toml")
with open(toml, "w") as f:
    f.write("[group_pickup_water]\ndiameters_mm = [20, 50]\nexperiment_m_s = [0.65, 0.91]\n"
            "paper_simulation_m_s = [0.70, 0.97]\npaper_simulation_error_mean_pct = 5.61\n"
            "paper_simulation_error_max_pct = 7.69\n[ballast_working]\n"
            "restitution = { ballast_ballast = 0.35, ballast_wall = 0.55 }\n"
            "sliding_friction = { ballast_ballast = 1.0, ballast_wall = 0.5 }\n"
            "rolling_friction = { ballast_ballast = 0.05, ballast_wall = 0.15 }\n")
p = subprocess.run([sys.executable, tool, out, "--doc", doc, "--paper", toml], capture_output=True, text=True)
check(p.returncode == 0 and os.path.getsize(doc + ".md") > 0 and os.path.getsize(os.path.join(doc, "residual.png")) > 0,
      f"tool run: {p.returncode} {p.stderr[-300:]}")
write(out, 20, 4, "0.70", 0.5, status="unstable")
p = subprocess.run([sys.executable, tool, out, "--doc", doc, "--paper", toml], capture_output=True, text=True)
check(p.returncode != 0 and "seed4_u0.70" in p.stderr, f"unfinished run refused: {p.returncode} {p.stderr[-300:]}")

print("OK" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
