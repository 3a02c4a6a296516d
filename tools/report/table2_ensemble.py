#!/usr/bin/env python3
"""Table 2 (the paper's water experiment) from an ensemble of runs: several insertion seeds per
held velocity (cases/results/table2_ensemble.sh writes OUT/d<D>mm/seed<S>_u<U>/, each a one-run
`ballast sweep` folder).

Per size it lists the residual mass fraction after the 10 s hold for every seed and velocity, and
gives the pick-up velocity three ways:
  - protocol: per seed, the lowest held velocity that left less than 0.2 (the paper's protocol,
    Sec. 3.2, on this grid);
  - crossing: per seed, where the residual crosses 0.2, linear between the two velocities that
    bracket it (the first pair at or above 0.2, then below it); the ensemble's mean and its standard error;
  - mean curve: where the seeds' mean residual crosses 0.2.
The errors against the experiment (paper.toml [group_pickup_water]) use the crossing mean.
Writes DOC.md and DOC.png (temp file, then rename).

  python3 tools/report/table2_ensemble.py OUT --doc docs/table2_ensemble [--paper paper.toml]
"""
import argparse
import glob
import json
import math
import os
import re
import sys
import tomllib

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_PAPER = os.path.join(os.path.dirname(REPO), "shared", "reference", "paper.toml")
CRITERION = 0.2  # the group criterion: more than 80 % of the mass out (Table 2)


# The model of a run as its summary.json records it. The contact coefficients are case keys since
# 2026-12-25; a run built before that used Table 3's (paper.toml [ballast_working]).
MODEL_KEYS = (("coupling", "drag"), ("stones", "shape_factor"), ("coupling", "magnus"))
CONTACT_KEYS = ("restitution", "sliding_friction", "rolling_friction")


def model_of(summary, table3):
    inputs = summary.get("inputs", {})
    keys = [(sec, key, inputs.get(sec, {}).get(key)) for sec, key in MODEL_KEYS]
    for prefix, pair in (("", "ballast_ballast"), ("wall_", "ballast_wall")):
        keys += [("stones", prefix + k, inputs.get("stones", {}).get(prefix + k, table3[k][pair])) for k in CONTACT_KEYS]
    return tuple(f"{sec}.{key} = {json.dumps(value)}" for sec, key, value in keys)


def load_runs(out, table3):
    """{diameter_mm: {(seed, U): residual}}, the wall times and the models the runs used; a run
    whose summary.json says it did not complete stops the tool (a run without one is not listed)."""
    runs, walls, models = {}, [], set()
    pattern = os.path.join(out, "d*mm", "seed*_u*", "runs", "*", "summary.json")
    for path in sorted(glob.glob(pattern)):
        m = re.search(r"d(\d+)mm/seed(\d+)_u([0-9.]+)/", path.replace(os.sep, "/"))
        if not m:
            continue
        with open(path) as f:
            s = json.load(f)
        if s.get("status") != "completed":
            sys.exit(f"table2_ensemble.py: {path} ended {s.get('status')}")
        d, seed, u = int(m.group(1)), int(m.group(2)), float(m.group(3))
        runs.setdefault(d, {})[(seed, u)] = s["results"]["residual_mass_fraction"]
        walls.append(s["performance"]["wall_time_s"])
        models.add(model_of(s, table3))
    return runs, walls, models


def crossing(points):
    """points: [(U, residual)] sorted by U. The U where the residual first falls through the
    criterion, linear between the bracketing pair; ('<=', U0) or ('>', Umax) outside the range."""
    if points[0][1] < CRITERION:
        return ("<=", points[0][0])
    for (ua, ra), (ub, rb) in zip(points, points[1:]):
        if ra >= CRITERION > rb:
            return ("=", ua + (ra - CRITERION) * (ub - ua) / (ra - rb))
    return (">", points[-1][0])


def protocol(points):
    """The lowest held U that carried the group out, or None."""
    return next((u for u, r in points if r < CRITERION), None)


def mean_std(xs):
    m = sum(xs) / len(xs)
    s = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float("nan")
    return m, s


def spread(x):
    """A standard deviation or error for the tables; one seed has none (–)."""
    return "–" if math.isnan(x) else f"{x:.3f}"


def analyse(runs, paper):
    exp = dict(zip(paper["diameters_mm"], paper["experiment_m_s"]))
    sim = dict(zip(paper["diameters_mm"], paper["paper_simulation_m_s"]))
    rows = []
    for d in sorted(runs):
        r = runs[d]
        seeds = sorted({s for s, _ in r})
        us = sorted({u for _, u in r})
        per_seed = {s: sorted((u, r[(s, u)]) for u in us if (s, u) in r) for s in seeds}
        cross = {s: crossing(p) for s, p in per_seed.items()}
        inside = [c[1] for c in cross.values() if c[0] == "="]
        mean_curve = sorted((u, mean_std([r[(s, u)] for s in seeds if (s, u) in r])[0]) for u in us)
        row = dict(d=d, seeds=seeds, us=us, r=r, cross=cross, protocol={s: protocol(p) for s, p in per_seed.items()},
                   mean_curve=mean_curve, mean_cross=crossing(mean_curve), experiment=exp.get(d), paper=sim.get(d))
        prot = [p for p in row["protocol"].values() if p is not None]
        if len(prot) == len(seeds) and row["experiment"]:
            row["protocol_mean"] = mean_std(prot)[0]
            row["protocol_error"] = (row["protocol_mean"] / row["experiment"] - 1) * 100
        if len(inside) == len(seeds):
            m, sd = mean_std(inside)
            row.update(pickup=m, sd=sd, se=sd / math.sqrt(len(inside)))
            if row["experiment"]:
                row["error"] = (m / row["experiment"] - 1) * 100
        rows.append(row)
    return rows


def fmt_cross(c):
    return f"{c[1]:.3f}" if c[0] == "=" else f"{c[0]} {c[1]:.3f}"


def markdown(rows, walls, models, out, paper, image):
    model = "; ".join("`" + "`, `".join(m) + "`" for m in sorted(models))
    L = ["# Table 2 as an ensemble of insertion seeds", "",
         "Written by `tools/report/table2_ensemble.py` from the runs of `sh cases/results/table2_ensemble.sh "
         f"{out}` (unresolved route, `cases/unresolved/water_group_table2.toml`; one 10 s hold per run). "
         f"Model, as the runs' summary.json files record it: {model}"
         f"{' (the runs differ!)' if len(models) > 1 else ''}. "
         f"{len(walls)} runs, {sum(walls) / 60:.0f} min of run time in all "
         f"({min(walls) / 60:.1f}-{max(walls) / 60:.1f} min each, 1 thread, two runs at a time).", "",
         "Criterion: less than 20 % of the mass left in the pipe after the hold (Table 2). "
         "*protocol*: per seed, the lowest held velocity that carried (the paper's protocol on this grid). "
         "*crossing*: per seed, where the residual falls through 0.2, linear between the two held "
         "velocities around it; mean ± standard error over the seeds (± the seeds' standard deviation "
         "in brackets). *mean curve*: where the seeds' mean residual crosses 0.2.", ""]
    for row in rows:
        L += [f"## {row['d']} mm", "", "| U [m/s] | " + " | ".join(f"seed {s}" for s in row["seeds"]) + " | mean | sd |",
              "|---:|" + "---:|" * (len(row["seeds"]) + 2)]
        for u in row["us"]:
            vals = [row["r"].get((s, u)) for s in row["seeds"]]
            have = [v for v in vals if v is not None]
            m, sd = mean_std(have)
            L.append(f"| {u:.3f} | " + " | ".join("–" if v is None else f"{v:.3f}" for v in vals)
                     + f" | {m:.3f} | {spread(sd)} |")
        L += ["", "| seed | protocol | crossing |", "|---:|---:|---:|"]
        for s in row["seeds"]:
            p = row["protocol"][s]
            L.append(f"| {s} | {'> ' + format(row['us'][-1], '.3f') if p is None else format(p, '.3f')} | {fmt_cross(row['cross'][s])} |")
        L.append("")
    L += ["## Against the experiment", "",
          "| d | pick-up, crossing mean ± se (sd) | mean curve | protocol, per seed | experiment | error (crossing) | error (protocol mean) | paper's simulation |",
          "|---|---|---|---|---|---|---|---|"]
    errors, protocol_errors = [], []
    for row in rows:
        prot = ", ".join("–" if row["protocol"][s] is None else f"{row['protocol'][s]:.3f}" for s in row["seeds"])
        if "pickup" in row:
            pick = f"{row['pickup']:.3f} ± {spread(row['se'])} ({spread(row['sd'])})"
        else:
            pick = "not bracketed by every seed"
        err = f"{row['error']:+.1f} %" if "error" in row else "–"
        if "error" in row:
            errors.append(abs(row["error"]))
        perr = f"{row['protocol_error']:+.1f} %" if "protocol_error" in row else "–"
        if "protocol_error" in row:
            protocol_errors.append(abs(row["protocol_error"]))
        L.append(f"| {row['d']} mm | {pick} | {fmt_cross(row['mean_cross'])} | {prot} | "
                 f"{row['experiment']:.2f} | {err} | {perr} | {row['paper']:.2f} |")
    missing = [f"{row['d']} mm" for row in rows if "error" not in row]
    if errors:
        left = f"; left out, without an ensemble pick-up: {', '.join(missing)}" if missing else ""
        L += ["", f"Mean |error| {sum(errors) / len(errors):.1f} %, max {max(errors):.1f} % over {len(errors)} sizes{left} "
              f"(the paper's simulation: {paper['paper_simulation_error_mean_pct']} % and "
              f"{paper['paper_simulation_error_max_pct']} %, over 10-50 mm). The crossing interpolates between "
              "held velocities; the paper's protocol takes the lowest carrying one of its grid, so the protocol "
              "column is the like-for-like comparison."]
    if protocol_errors:
        L += ["", f"By the protocol (the seeds' mean of the lowest carrying velocity): mean |error| "
              f"{sum(protocol_errors) / len(protocol_errors):.1f} %, max {max(protocol_errors):.1f} % "
              f"over {len(protocol_errors)} sizes."]
    L += ["", f"![residual against held velocity]({image})", ""]
    return "\n".join(L)


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(rows), figsize=(3.2 * len(rows), 3.2), sharey=True, squeeze=False)
    for ax, row in zip(axes[0], rows):
        for s in row["seeds"]:
            pts = sorted((u, row["r"][(s, u)]) for u in row["us"] if (s, u) in row["r"])
            ax.plot(*zip(*pts), "o:", ms=4, lw=0.8, label=f"seed {s}")
        ax.plot(*zip(*row["mean_curve"]), "k-", lw=1.5, label="mean")
        ax.axhline(CRITERION, color="grey", lw=0.8)
        if row["experiment"]:
            ax.axvline(row["experiment"], color="tab:red", lw=1, label="experiment")
        if row["paper"]:
            ax.axvline(row["paper"], color="tab:red", ls="--", lw=1, label="paper's simulation")
        ax.set_title(f"{row['d']} mm")
        ax.set_xlabel("held inlet velocity [m/s]")
    axes[0][0].set_ylabel("residual mass fraction after 10 s")
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--doc", default="docs/table2_ensemble")
    ap.add_argument("--paper", default=DEFAULT_PAPER)
    a = ap.parse_args()
    with open(a.paper, "rb") as f:
        reference = tomllib.load(f)
    paper = reference["group_pickup_water"]
    runs, walls, models = load_runs(a.out, reference["ballast_working"])
    if not runs:
        sys.exit(f"table2_ensemble.py: no finished runs under {a.out}")
    rows = analyse(runs, paper)
    os.makedirs(a.doc, exist_ok=True)
    plot(rows, os.path.join(a.doc, "residual.png"))
    md = markdown(rows, walls, models, a.out, paper, os.path.basename(a.doc) + "/residual.png")
    tmp = a.doc + ".md.tmp"
    with open(tmp, "w") as f:
        f.write(md)
    os.replace(tmp, a.doc + ".md")
    print(f"{a.doc}.md, {a.doc}/residual.png")


if __name__ == "__main__":
    main()
