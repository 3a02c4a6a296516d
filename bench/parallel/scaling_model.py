#!/usr/bin/env python3
"""Scaling model of the MPI decomposition to full-height pipes (docs/scaling.md, issue 8).

Input: the halo cost measured here (bench/parallel/halo_cost, JSON): the compute time per cell
of one rank (one core) and the shared-memory message latency and bandwidth between two ranks.
Assumed (not measurable on this 2-core machine, stated in docs/scaling.md): a node of CORES
cores with NODE_BW of memory bandwidth, and a network of latency NET_ALPHA and bandwidth NET_BETA
per node.

Model (no overlap of communication and computation: an upper bound on the step time):
  pipe: 0.3 m diameter, HEIGHT m, 16 or 24 cells per 75 mm stone: dx = 0.075/cpd,
  N = ceil(0.3/dx) + 2 cells across (walls), Z = HEIGHT/dx planes, N^2 Z cells;
  P nodes each hold a slab of Z/P planes along the axis; inside a node CORES ranks split the slab
  along the axis while it has >= 2 planes per rank, else across (y, then x);
  compute per node = max(cells/node * t_cell / CORES, cells/node * bytes_cell / NODE_BW);
  intra-node halo: per rank and split axis 2 Sendrecv of 5 populations x face cells x 8 B, at the
  measured alpha, beta; inter-node halo: the node's two axial faces, NET_ALPHA + bytes/NET_BETA
  each way; one allreduce per step (k-epsilon sub-steps, stone forces): 2 log2(P CORES) NET_ALPHA.
The stones (75 mm at the paper's Cv 8 % over the whole pipe, the DEM's time per stone and step
measured by bench/parallel/dem_slabs on one rank, SUBSTEPS DEM steps per fluid step):
  replicated DEM (every rank integrates every stone): stones x SUBSTEPS x t_stone;
  DEM slabs (coupling.dem_decomposition = "slabs"): as many slabs as ranks, but each inner slab at
  least 1.01 halo thick (halo = 2 r + skin), so at most HEIGHT / (1.01 halo) hold stones; a rank
  holds its share and the ghosts of two halos, capped at every stone; per DEM step its stones and
  4 messages (the lengths and the ghosts, both ways) at the network latency between nodes, the
  measured one inside a node; per fluid step the gather of every stone's row (ROW_BYTES) to every
  rank and the mirror join (T_JOIN per stone, measured with the coupled run, docs/scaling.md).
Outputs: docs/scaling/model.csv, docs/scaling/scaling.png, docs/scaling/tables.md.
Usage: /usr/bin/python3 bench/parallel/scaling_model.py docs/scaling/halo_cost.json \
           docs/scaling/dem_slabs_2026-12-21.jsonl
"""
import csv
import json
import math
import sys
from pathlib import Path

CORES = 64            # cores per node (assumed)
NODE_BW = 200e9       # B/s memory bandwidth per node (assumed, 2-socket DDR5)
NET_ALPHA = 2e-6      # s, network latency (assumed, InfiniBand HDR)
NET_BETA = 12.5e9     # B/s per node and direction (assumed, HDR100 = 100 Gb/s)
HEIGHT = 30.0         # m
DIAMETER = 0.3        # m
STONE = 0.075         # m
CROSSING = 5          # D3Q19 populations crossing a face
BYTES_CELL = 2 * 19 * 8 + 1 + 16  # two lattices + flag + shear state, without write-allocate (assumed avoided on the node)
STONES_CV = 0.08      # stone volume fraction over the pipe (paper: slurry working condition)
SUBSTEPS = 30         # DEM steps per fluid step (25-37 in the benchmark scenes, docs/performance.md)
SKIN = 0.003          # m, the DEM's neighbour skin (dem.neighbor_skin_m default)
ROW_BYTES = 35 * 8    # one stone's row in the mirror join (every per-stone array of dem::Particles)
T_JOIN = 0.19e-6      # s per stone and fluid step: the rank's piece + the mirror join (1602 stones, 0.30 ms; docs/scaling.md)


def grid(cpd):
    dx = STONE / cpd
    n = math.ceil(DIAMETER / dx) + 2
    return dx, n, round(HEIGHT / dx)


def split_in_node(n, planes):
    """Ranks per axis (x, y, z) for CORES ranks on a slab of n x n x planes."""
    pz = min(CORES, max(1, planes // 2))
    while CORES % pz:
        pz -= 1
    rest = CORES // pz
    py = 1
    while py * py < rest:
        py *= 2
    px = rest // py
    return px, py, pz


def step_time(cpd, nodes, measured, height=HEIGHT):
    dx, n, _ = grid(cpd)
    z = round(height / dx)
    planes = max(1, z // nodes)
    cells = n * n * planes
    compute = max(cells * measured["t_cell"] / CORES, cells * BYTES_CELL / NODE_BW)
    px, py, pz = split_in_node(n, planes)
    bx, by, bz = n / px, n / py, planes / pz
    faces = {0: by * bz if px > 1 else 0, 1: bx * bz if py > 1 else 0, 2: bx * by if pz > 1 else 0}
    intra = sum(2 * (measured["alpha"] + CROSSING * f * 8 / measured["beta"]) for f in faces.values() if f)
    face_bytes = CROSSING * n * n * 8
    inter = 2 * (NET_ALPHA + face_bytes / NET_BETA) if nodes > 1 else 0.0
    reduce = 2 * math.log2(nodes * CORES) * NET_ALPHA if nodes > 1 else 0.0
    return {"cells": n * n * z, "planes_per_node": planes, "compute": compute, "intra": intra,
            "inter": inter, "reduce": reduce, "step": compute + intra + inter + reduce,
            "ranks": (px, py, pz)}


def stone_count():
    return round(STONES_CV * (math.pi / 4 * DIAMETER**2 * HEIGHT) / (math.pi / 6 * STONE**3))


def dem_time(nodes, measured, slabs):
    """DEM seconds per fluid step on a rank, replicated or in slabs (module docstring)."""
    n = stone_count()
    t = measured["t_stone"]
    if not slabs:
        return n * SUBSTEPS * t
    ranks = nodes * CORES
    halo = STONE + SKIN
    used = max(1, min(ranks, math.floor(HEIGHT / (1.01 * halo))))
    thick = HEIGHT / used
    held = min(n, n / used * (1 + 2 * halo / thick))
    alpha = NET_ALPHA if nodes > 1 else measured["alpha"]
    gather = n * ROW_BYTES / (NET_BETA if nodes > 1 else measured["beta"]) + 2 * math.log2(max(ranks, 2)) * alpha
    return SUBSTEPS * (held * t + 4 * alpha) + gather + n * T_JOIN


def measured_from(path):
    j = json.loads(Path(path).read_text())
    pp = sorted(j["ping_pong"], key=lambda r: r["bytes"])
    alpha = pp[0]["seconds"]
    big = pp[-1]
    beta = big["bytes"] / max(big["seconds"] - alpha, 1e-12)
    # one rank, one thread: compute-only step time per cell
    t_cell = j["compute_only_s"] / j["block_cells"] * j["omp_threads"]
    return {"alpha": alpha, "beta": beta, "t_cell": t_cell, "json": j}


def stone_time_from(path):
    """s per stone and DEM step on one rank (bench/parallel/dem_slabs' one-rank row)."""
    for line in Path(path).read_text().splitlines():
        r = json.loads(line)
        if r["ranks"] == 1:
            return r["step_s"] / r["stones"]
    raise SystemExit(f"{path}: no one-rank row")


def main():
    m = measured_from(sys.argv[1] if len(sys.argv) > 1 else "docs/scaling/halo_cost.json")
    m["t_stone"] = stone_time_from(sys.argv[2] if len(sys.argv) > 2 else "docs/scaling/dem_slabs_2026-12-21.jsonl")
    out = Path("docs/scaling")
    out.mkdir(parents=True, exist_ok=True)
    node_counts = [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1000]
    rows = []
    for cpd in (16, 24):
        t1 = step_time(cpd, 1, m)["step"]
        t1_stones = t1 + dem_time(1, m, True)
        for p in node_counts:
            s = step_time(cpd, p, m)
            dem_rep, dem_slabs = dem_time(p, m, False), dem_time(p, m, True)
            weak = step_time(cpd, p, m, height=p * 1.0)  # 1 m of pipe per node
            weak1 = step_time(cpd, 1, m, height=1.0)
            rows.append({"cells_per_stone": cpd, "nodes": p, "cells": s["cells"], "planes_per_node": s["planes_per_node"],
                         "step_s": s["step"], "compute_s": s["compute"], "intra_halo_s": s["intra"],
                         "inter_halo_s": s["inter"], "allreduce_s": s["reduce"],
                         "strong_efficiency": t1 / (p * s["step"]), "weak_efficiency": weak1["step"] / weak["step"],
                         "steps_per_s": 1.0 / s["step"], "dem_replicated_s": dem_rep, "dem_slabs_s": dem_slabs,
                         "step_with_stones_s": s["step"] + dem_slabs,
                         "strong_efficiency_with_stones": t1_stones / (p * (s["step"] + dem_slabs))})
    with open(out / "model.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = [f"Measured here: t_cell = {m['t_cell'] * 1e9:.1f} ns per cell and core (compute only), "
             f"shared-memory alpha = {m['alpha'] * 1e6:.2f} us, beta = {m['beta'] / 1e9:.2f} GB/s; "
             f"MPI messages {m['json']['message_share'] * 100:.1f} % of the 2-rank step "
             f"(decomposed - isolated step: {m['json']['step_difference_share'] * 100:+.1f} %, within the timing noise). "
             f"DEM: {m['t_stone'] * 1e6:.3f} us per stone and step (bench/parallel/dem_slabs, one rank), "
             f"{stone_count()} stones of {STONE * 1e3:.0f} mm (Cv {STONES_CV * 100:.0f} %), {SUBSTEPS} DEM steps per fluid step.", "",
             "| cells/stone | nodes | cells | planes/node | step (ms) | compute | intra halo | inter halo | allreduce | strong eff. | weak eff. | DEM replicated (ms) | DEM slabs (ms) | step with stones in slabs (ms) | strong eff. with stones |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['cells_per_stone']} | {r['nodes']} | {r['cells']:.3g} | {r['planes_per_node']} | "
                     f"{r['step_s'] * 1e3:.3g} | {r['compute_s'] * 1e3:.3g} | {r['intra_halo_s'] * 1e3:.3g} | "
                     f"{r['inter_halo_s'] * 1e3:.3g} | {r['allreduce_s'] * 1e3:.3g} | {r['strong_efficiency']:.2f} | "
                     f"{r['weak_efficiency']:.2f} | {r['dem_replicated_s'] * 1e3:.3g} | {r['dem_slabs_s'] * 1e3:.3g} | "
                     f"{r['step_with_stones_s'] * 1e3:.3g} | {r['strong_efficiency_with_stones']:.2f} |")
    (out / "tables.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for cpd, style, color in ((16, "o-", "C0"), (24, "s-", "C1")):
        sel = [r for r in rows if r["cells_per_stone"] == cpd]
        nodes = [r["nodes"] for r in sel]
        ax[0].loglog(nodes, [r["steps_per_s"] for r in sel], style, color=color, label=f"{cpd} cells / 75 mm")
        ax[0].loglog(nodes, [1.0 / r["step_with_stones_s"] for r in sel], style.replace("-", ":"), color=color, mfc="none",
                     label=f"{cpd} cells, with {stone_count()} stones in DEM slabs")
        ax[1].semilogx(nodes, [r["strong_efficiency"] for r in sel], style, color=color, label=f"strong, {cpd} cells")
        ax[1].semilogx(nodes, [r["weak_efficiency"] for r in sel], style.replace("-", "--"), color=color,
                       mfc="none", label=f"weak (1 m of pipe per node), {cpd} cells")
    ax[0].set_xlabel("nodes")
    ax[0].set_ylabel("fluid steps per second, 30 m pipe")
    ax[0].grid(True, which="both", alpha=0.3)
    ax[0].legend()
    ax[1].set_xlabel("nodes")
    ax[1].set_ylabel("parallel efficiency")
    ax[1].set_ylim(0, 1.05)
    ax[1].grid(True, which="both", alpha=0.3)
    ax[1].legend(fontsize=8)
    fig.suptitle(f"30 m pipe, model: {CORES} cores/node, {NODE_BW / 1e9:.0f} GB/s per node, network "
                 f"{NET_ALPHA * 1e6:.0f} us + {NET_BETA / 1e9:.1f} GB/s (assumed);\n"
                 f"compute per cell and shared-memory messages measured here", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "scaling.png", dpi=120)


if __name__ == "__main__":
    main()
