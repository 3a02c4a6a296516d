#!/usr/bin/env python3
"""Writes a small synthetic tree of run folders for tools/report/report.py (plain python3).

    python3 report_fixture.py OUT_DIR

OUT_DIR/runs/<name>/summary.json + series.csv, laid out as coupling/run/Simulation.cpp writes them:
  group_30mm_30kg_staircase  unresolved, slurry, 30 kg of 30 mm stones, Eq. 14 staircase, stages
  single_20mm_unresolved     one 20 mm stone, viscous Newtonian fluid, ramp, unresolved (10 mm cells)
  single_20mm_resolved       the same scene, resolved (2.5 mm cells, 8 per diameter): pairs with the above
  single_75mm_unstable       a slurry run that stopped unstable: no series.csv, no pick-up
  water_{20,50}mm_held_U     10 kg water groups held at one inlet velocity U for 10 s (Table 2 protocol):
                             20 mm at 0.60 (not out), 0.65, 0.70; 50 mm at 0.85 (not out), 0.95
The numbers are plausible (the pair is docs/crosscheck.md's: 0.253 and 0.221 m/s), not computed.
"""
import csv
import json
import math
import os
import sys

SERIES_FLUID = ["step", "time_s", "inlet_velocity_m_s", "mass_flux_in_kg_s", "mass_flux_out_kg_s", "fluid_mass_kg",
                "max_velocity_m_s", "cells_at_viscosity_floor", "cells_at_viscosity_cap"]
SERIES_STONES = ["stones_in_pipe", "residual_mass_fraction", "stone_velocity_z_mean_m_s", "stone_velocity_z_std_m_s",
                 "stones_lifted", "stone_height_max_m", "collisions_total"]

SLURRY = {"density_kg_m3": 1100.0, "rheology": "power_law", "consistency_K_Pa_sn": 2.1, "flow_index_n": 0.22,
          "viscosity_floor_Pa_s": 0.01, "viscosity_cap_Pa_s": 10.0}
VISCOUS = {"density_kg_m3": 1100.0, "rheology": "newtonian", "viscosity_Pa_s": 1.0}


def stones(d, count=None, mass=None, screen=0.05):
    s = {"diameter_m": d, "density_kg_m3": 2650.0, "screen_height_m": screen, "youngs_modulus_Pa": 5e7,
         "poisson_ratio": 0.25, "settle_max_time_s": 5.0, "seed": 1, "lift_height_m": 0.0}
    if count is not None:
        s["count"] = count
    else:
        s["total_mass_kg"] = mass
    return s


def pipe(D, h):
    return {"shape": "pipe", "pipe_diameter_m": D, "height_m": h, "periodic_z": False, "wall": "bouzidi",
            "body_force_N_m3": [0.0, 0.0, 0.0], "fluid_gravity_m_s2": [0.0, 0.0, 0.0]}


def unresolved_coupling():
    return {"route": "unresolved", "drag": "schiller_naumann", "self_induced_correction": True,
            "drag_viscosity": "stone_shear", "buoyancy": True, "pressure_gradient_convection": True,
            "saffman": True, "magnus": True, "kernel_radius_factor": 3.0, "void_fraction_min": 0.05,
            "dem_substeps": 0}


def event(t, u):
    return {"time_s": t, "inlet_velocity_m_s": u}


def summary(name, inputs, dx, dt, cells, route, d, inserted, pickup, stones_in_pipe, residual, collisions,
            wall, mlups, status="completed", message=None, t_end=None):
    j = {"scene": name, "status": status, "inputs": inputs,
         "derived": {"model": "D3Q19 TRT", "dx_m": dx, "dt_s": dt, "cells": cells, "steps": 1000,
                     "stones": {"diameter_m": d, "diameter_cells": d / dx, "inserted_mass_kg": inserted,
                                "route": route}},
         "results": {"time_s": t_end, "stones_in_pipe": stones_in_pipe, "residual_mass_fraction": residual,
                     "collisions_total": collisions, "pickup": pickup},
         "performance": {"wall_time_s": wall, "mlups": mlups}}
    if message:
        j["message"] = message
    return j


def write_run(folder, summ, rows=None):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(summ, f, indent=2)
    if rows is not None:
        with open(os.path.join(folder, "series.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(SERIES_FLUID + SERIES_STONES)
            for r in rows:
                w.writerow([f"{x:.10g}" for x in r])


def fluid_part(step, t, u, area, rho, mass):
    q = rho * u * area
    return [step, t, u, q, q, mass, 1.3 * u, 0, 0]


def group_run(folder):
    """Eq. 14 staircase 0 -> 1.10 m/s; the bed lifts from 0.35, leaves from 0.75, 80 % out at 0.95 m/s."""
    D, h, d, n = 0.3, 2.0, 0.03, 801
    m1 = 2650.0 * math.pi / 6 * d ** 3
    area = math.pi * D * D / 4
    rows, step, dt_row = [], 0, 0.1
    t = 0.0
    collisions = 0.0
    while t <= 68.0 + 1e-9:
        u = round(0.05 * math.floor((t + 1.0) / 3.0), 10)
        if u < 0.75:
            residual = 1.0
        else:
            residual = max(0.02, 1.0 - 0.92 * min(1.0, (u - 0.70) / 0.30) ** 1.5)
        if u <= 0.30:
            vz, lifted = 0.005 * u, int(40 * u)
        elif u <= 0.70:
            vz, lifted = -0.03 - 0.05 * (u - 0.35), int(200 + 500 * (u - 0.35))
        elif u <= 0.90:
            vz, lifted = 0.01 * math.sin(10 * u), int(0.8 * n * residual)
        else:
            vz, lifted = 0.05 + 0.4 * (u - 0.9), int(0.9 * n * residual)
        collisions += 2.0 * lifted * dt_row
        inpipe = int(round(n * residual))
        rows.append(fluid_part(step, t, u, area, 1100.0, 155.0) +
                    [inpipe, residual, vz, 0.05 + 0.1 * u, lifted, min(h, 0.1 + 2.2 * u), collisions])
        step += 25
        t = round(t + dt_row, 10)
    stages = [{"stage": "jumping", "from_inlet_m_s": 0.05, "to_inlet_m_s": 0.30},
              {"stage": "suspension", "from_inlet_m_s": 0.35, "to_inlet_m_s": 0.70},
              {"stage": "uniform", "from_inlet_m_s": 0.75, "to_inlet_m_s": 0.90},
              {"stage": "delivery", "from_inlet_m_s": 0.95, "to_inlet_m_s": 1.10}]
    inputs = {"run": {"name": "group-30mm-30kg", "end_time_s": 68.0, "health_check_every_steps": 50},
              "lattice": {"velocity_set": "D3Q19", "collision": "regularized", "dx_m": 0.015, "target_mach": 0.1},
              "les": {"enabled": True, "smagorinsky_constant": 0.17}, "fluid": SLURRY, "domain": pipe(D, h),
              "inlet": {"law": "staircase", "step_m_s": 0.05, "step_period_s": 3.0, "step_offset_s": 1.0,
                        "profile": "plug"},
              "stones": stones(d, mass=30.0), "coupling": unresolved_coupling(),
              "output": {"vtk_every_s": 1.0, "series_every_s": 0.1}}
    pickup = {"onset": event(17.0, 0.30), "single_stone_lifted": event(20.0, 0.35), "pump": None,
              "group_80_percent_out": event(56.0, 0.95), "stages": stages}
    write_run(folder, summary("group-30mm-30kg", inputs, 0.015, 0.0025, [22, 22, 135], "unresolved", d,
                              n * m1, pickup, rows[-1][9], rows[-1][10], rows[-1][15], 905.0, 1.9, t_end=68.0), rows)


def single_runs(folder_u, folder_r):
    D, h, d = 0.1, 0.25, 0.02
    area = math.pi * D * D / 4
    m1 = 2650.0 * math.pi / 6 * d ** 3

    def series(pick_t):
        rows = []
        for k in range(301):
            t = 0.01 * k
            u = max(0.0, 0.2 * (t - 0.2))
            up = t >= pick_t
            z = 0.04 + (0.05 * (t - pick_t) if up else 0.0)  # lifted, still in the pipe at 3 s
            rows.append(fluid_part(10 * k, t, u, area, 1100.0, 2.16) +
                        [1, 1.0, 0.05 if up else 0.0, 0.0, 1 if up else 0, z, 0])
        return rows

    base = {"fluid": VISCOUS, "domain": pipe(D, h),
            "inlet": {"law": "ramp", "ramp_start_s": 0.2, "ramp_rate_m_s2": 0.2, "profile": "plug"},
            "stones": stones(d, count=1, screen=0.03), "output": {"vtk_every_s": 0.5, "series_every_s": 0.01}}
    iu = dict(base, run={"name": "crosscheck-unresolved", "end_time_s": 3.0},
              lattice={"collision": "trt", "dx_m": 0.01, "target_mach": 0.1}, coupling=unresolved_coupling())
    ir = dict(base, run={"name": "crosscheck-resolved", "end_time_s": 3.0},
              lattice={"collision": "trt", "dx_m": 0.0025, "target_mach": 0.1},
              coupling={"route": "resolved", "sphere_boundary": "bouzidi", "lubrication": True,
                        "average_two_steps": False, "dem_substeps": 0})
    pu = {"onset": event(1.195, 0.199), "single_stone_lifted": event(1.465, 0.253), "pump": None,
          "group_80_percent_out": None, "stages": []}
    pr = {"onset": event(1.105, 0.181), "single_stone_lifted": event(1.305, 0.221), "pump": None,
          "group_80_percent_out": None, "stages": []}
    write_run(folder_u, summary("crosscheck-unresolved", iu, 0.01, 1.03e-3, [12, 12, 25], "unresolved", d, m1, pu,
                                1, 1.0, 0, 1.6, 2.1, t_end=3.0), series(1.465))
    write_run(folder_r, summary("crosscheck-resolved", ir, 0.0025, 2.58e-4, [42, 42, 100], "resolved", d, m1, pr,
                                1, 1.0, 4, 83.0, 1.8, t_end=3.0), series(1.305))


WATER = {"density_kg_m3": 1000.0, "rheology": "newtonian", "viscosity_Pa_s": 0.001}


def held_runs(runs):
    """(d, U, residual at the end, time of 80 % out or None): flow from 1.5 s, held from ~1.8 s, to 11.5 s."""
    D, h = 0.2, 2.0
    area = math.pi * D * D / 4
    for d, U, residual, t_out in [(0.02, 0.60, 0.93, None), (0.02, 0.65, 0.12, 9.5), (0.02, 0.70, 0.04, 6.0),
                                  (0.05, 0.85, 0.97, None), (0.05, 0.95, 0.10, 8.0)]:
        n = round(10.0 / (2140.0 * math.pi / 6 * d ** 3))
        rows = []
        for k in range(116):
            t = 0.1 * k
            u = min(U, max(0.0, 2.0 * (t - 1.5)))
            res = 1.0 if (t_out is None or t < 2.0) else max(residual, 1.0 - 0.8 * (t - 2.0) / (t_out - 2.0))
            if t_out is None:
                res = 1.0 - (1.0 - residual) * min(1.0, max(0.0, (t - 2.0) / 9.5))
            rows.append(fluid_part(10 * k, t, u, area, 1000.0, 63.0) +
                        [round(n * res), res, 0.1 * (1 - res), 0.05, round(n * 0.5), 1.9, 100 * k])
        st = stones(d, mass=10.0)
        st["density_kg_m3"] = 2140.0
        inputs = {"run": {"name": "water-group-table2", "end_time_s": 11.5},
                  "lattice": {"velocity_set": "D3Q19", "collision": "regularized", "dx_m": 0.015, "target_mach": 0.1},
                  "rans": {"model": "k_epsilon"}, "fluid": WATER, "domain": pipe(D, h),
                  "inlet": {"law": "ramp", "ramp_start_s": 1.5, "ramp_rate_m_s2": 2.0, "ramp_max_m_s": U,
                            "profile": "plug"},
                  "stones": st, "coupling": unresolved_coupling(), "output": {"vtk_every_s": 0.0, "series_every_s": 0.1}}
        out = event(t_out, U) if t_out is not None else None
        pickup = {"onset": event(1.9, U), "single_stone_lifted": event(2.0, U), "pump": None,
                  "group_80_percent_out": out, "stages": []}
        m1 = 2140.0 * math.pi / 6 * d ** 3
        name = f"water_{round(1000 * d)}mm_held_{U:.2f}"
        write_run(os.path.join(runs, name),
                  summary("water-group-table2", inputs, 0.015, 8.7e-4, [16, 16, 133], "unresolved", d, n * m1, pickup,
                          rows[-1][9], rows[-1][10], rows[-1][15], 300.0, 1.2, t_end=11.5), rows)


def unstable_run(folder):
    inputs = {"run": {"name": "single-75mm"}, "fluid": SLURRY, "domain": pipe(0.3, 1.0),
              "inlet": {"law": "ramp", "ramp_start_s": 0.5, "ramp_rate_m_s2": 0.2},
              "stones": stones(0.075, count=1), "coupling": unresolved_coupling()}
    s = {"scene": "single-75mm", "status": "unstable",
         "message": "unstable at step 812 (t = 2.03 s): velocity = 0.61 (lattice units; allowed <= 0.5)",
         "inputs": inputs, "derived": {"dx_m": 0.015}, "results": {"time_s": 2.03}}
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(s, f, indent=2)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    runs = os.path.join(sys.argv[1], "runs")
    group_run(os.path.join(runs, "group_30mm_30kg_staircase"))
    single_runs(os.path.join(runs, "single_20mm_unresolved"), os.path.join(runs, "single_20mm_resolved"))
    unstable_run(os.path.join(runs, "single_75mm_unstable"))
    held_runs(runs)
    print(f"report_fixture.py: 9 runs under {runs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
