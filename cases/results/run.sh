#!/bin/sh
# Reproduces docs/results.md: the paper's single-stone size family (15-75 mm, slurry, Eq. 13 ramp,
# unresolved route on the default scene's 15 mm cells) as one sweep, 30 mm groups (Cv 3.0, 8.0, 18.7, 24 %) on a
# 0.6 m section (cases/unresolved/slurry_group_30mm_section.toml, Eq. 14 staircase),
# then the report, copied into docs/. About 40 minutes on 2 cores (2 for the sweep, 4 and 5.5 for the Cv 3 and 8 % groups, ~12 each for 18.7 and 24 %). The 30 kg groups on the 2 m pipe are sweeps of the same kind and take hours; the water
# experiment (Table 2) is cases/results/table2.sh.
#   sh cases/results/run.sh [OUT]      (default OUT: out/results)
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/results}
./build/ballast sweep cases/default.toml --set run.end_time_s=10.0 --set output.vtk_every_s=0 \
  --vary stones.diameter_m=0.015,0.03,0.05,0.075 --out "$out"
group="$out/runs/slurry_group_30mm"
[ -f "$group/summary.json" ] || ./build/ballast run cases/unresolved/slurry_group_30mm_section.toml --out "$group" -q
group8="$out/runs/slurry_group_30mm_cv8"  # the paper's Cv 8.1 %: 9 kg in the 0.6 m section (~9 min)
[ -f "$group8/summary.json" ] || ./build/ballast run cases/unresolved/slurry_group_30mm_section.toml \
  --set stones.total_mass_kg=9.0 --set run.end_time_s=55 --set checkpoint.every_s=0 --out "$group8" -q
# The concentration family (Fig. 11): 21 and 27 kg are the paper's Cv 18.7 and 24 % of the 0.6 m
# section (560 and 720 stones, ~12 min each; the staircase reaches 0.80 m/s at 49 s).
for cv in 18.7:21.0 24:27.0; do
  run="$out/runs/slurry_group_30mm_cv$(echo "$cv" | cut -d: -f1)"
  [ -f "$run/summary.json" ] || ./build/ballast run cases/unresolved/slurry_group_30mm_section.toml \
    --set stones.total_mass_kg=$(echo "$cv" | cut -d: -f2) --set run.end_time_s=49 --set checkpoint.every_s=0 --out "$run" -q
done
./build/ballast report "$out"
rm -rf docs/results && mkdir -p docs/results
cp "$out"/report/*.png docs/results/
{
  echo "# Results: single-stone size family and the 30 mm groups against Cv (reproduce: \`sh cases/results/run.sh\`)"
  tail -n +2 "$out/report.md" | sed -e 's|(report/|(results/|g'
  cat <<'NOTE'

## What this report does not hold yet

- Only the unresolved route: the single-stone family (15, 30, 50, 75 mm; the default scene: slurry,
  15 mm cells, a 0.6 m section, Eq. 13 ramp to 2 m/s at 10 s) and 30 mm groups of 3.4, 9, 21 and
  27 kg (Cv 3.0, 8.0, 18.7, 24 % of a 0.6 m section; a group leaves a shorter section sooner, so
  its "80 % out" is not the paper's 2 m criterion). The water
  experiment 20-50 mm (Table 2) has its own report, docs/table2.md and docs/table2_ganser.md
  (`cases/results/table2.sh`). The 30 kg groups of the size family on the 2 m pipe are sweeps of the same
  command; one group run takes 4-10 min on the 0.6 m section, hours on 2 m, so they are not in
  this report yet. The resolved
  route at 16+ cells per diameter costs hours per size on 2 cores, so its runs have their own
  report of the same kind: docs/resolved/pickup_report.md (`sh cases/resolved/pickup_convergence.sh`:
  the 30, 50 and 75 mm slurry stones at 8-24 cells per diameter beside their unresolved twins on
  a 0.3 m section, paired: 50 mm −1.0 % and 75 mm −1.2 % at 16 and 24 cells); docs/crosscheck.md
  for the 20 mm pairs.
- The paper's 30 kg group of 30 mm stones on the 2 m pipe (Fig. 10's group point; 801 stones,
  Cv 8.1 %; `ballast run cases/unresolved/slurry_group_30kg.toml --set output.vtk_every_s=4`, 2278 s
  wall on one core of a shared host, 2026-12-18): onset 0.40 m/s, 80 % out at 0.85 m/s (51 s)
  against the paper's 0.70 m/s (+21 %). The group stays whole to 0.75 m/s (residual 1.00, 740 of
  801 stones lifted, the highest at 1.65 m), starts to leave at 0.80 (0.98) and leaves at 0.85.
  Stages: jumping 0.05-0.40, uniform 0.45-0.50, delivery 0.55, uniform 0.60, delivery 0.65-0.95
  m/s, against the paper's jumping 0.1-0.3, suspension 0.4-0.75, uniform 0.75-0.95, delivery
  above 0.95. With `coupling.magnus = false` (docs/unresolved.md, "The Magnus lift holds the wall
  layer"; 1794 s wall): 80 % out at 0.85 m/s too (50.5 s), the residual 0.775 at the end of the
  0.80 m/s level against 0.98 with Eq. 11. In the slurry Eq. 11 barely moves this group; on a
  staircase of 3 s levels the 2 m transit of the lifted stones sets the level at which 80 % are out.
- The 60 and 75 mm 30 kg groups on the same pipe (100 and 51 stones; `sh cases/results/groups_30kg.sh`,
  docs/results_30kg.md with its Fig. 10 analogue; runs to 74 and 86 s, restarted to 116 and 110 s
  with their first time steps, ~50 min each on one core of a shared host): **with Eq. 11 neither is carried out**.
  - 60 mm: lifted at 1.05-1.15 m/s (90 of 100 stones above the bed, the highest at 1.2-1.9 m), then
    the group hovers with a mean velocity of 0.00-0.02 m/s while the residual falls slowly:
    0.99 at 1.25, 0.96 at 1.55, 0.84 at 1.75 and 0.42 at 1.95 m/s. The paper's group pick-up is
    0.95 m/s; ours is above 1.95.
  - 75 mm (D/d = 4): onset 1.35 m/s; at 1.55 m/s 35 stones rise to 0.68 m and stay there, mean
    velocity 0.000 +- 0.003 m/s, up to 1.85 m/s (residual 1.00); the fastest fluid in the pipe
    runs at 3.8 m/s. It is a plug wedged across the pipe: restarted at 110 s with VTK frames
    (`ballast run --restart RUN --set run.end_time_s=114 --set output.vtk_every_s=1 --set
    lattice.dt_s=0.0005972588991616818`, then `pvpython tools/report/wall_contacts.py RUN`), the
    50 stones sit at z = 0.34-0.78 m, 38 of them against the wall, all at rest (|v| < 1 mm/s). In
    units of their submerged weight W, the fluid pushes them up with 4.0 W (buoyancy included)
    and their contacts, whose only outside partner is the wall, push them down with 2.3 W. Eq. 11
    presses them into the wall with 1.6 W (1.8 W on those touching it; Saffman: −0.3 W).
  - The 60 mm group the same way (restart from 116 s to 120 s with VTK frames, same tool): 42
    stones at z = 1.35-1.91 m, all against the wall and at rest but one, the fluid carrying 2.0 W
    and the contacts −0.3 W; Eq. 11 presses them into the wall with 1.1 W (Saffman: −0.3 W).
    So in the slurry too, Eq. 11 pins the large stones that lag the fluid to the wall.
  - **Without Eq. 11** (`--set coupling.magnus=false`, same time steps) both groups leave: 60 mm
    80 % out at 1.10 m/s (67.6 s; paper 0.95 m/s, +16 %), 75 mm at 1.40 m/s (85.7 s), against
    > 1.95 and > 1.85 m/s with it. The 30 mm group leaves at 0.85 m/s either way.
  - The single stones lift at 1.21 (50 mm) and 1.52 m/s (75 mm) on the 0.6 m section. The
    paper's groups leave below those; ours of the large stones stay far above.
- "group" for a single stone is the time the stone left the 0.6 m section (80 % of the mass out).
- The 30 mm group (measured 2026-12-17, after the inflow fix: 244 s wall): 80 % out at 0.70 m/s
  at Cv 3.0 %, where the paper's Fig. 11 gives about 1.1 m/s (2.7 %; 0.70 m/s belongs to 8.1 %):
  lower than the paper, on a shorter section (0.6 m against 2 m) that a lifted group leaves
  sooner; onset 0.55 m/s (0.60 before the inflow fix). Its stages by the rule of
  coupling/analysis/Stages.h are jumping to 0.50, uniform 0.55, delivery 0.60-0.65, then the few
  stones left rock on the screen (jumping 0.70-0.80, 0.90) between short deliveries until
  delivery from 0.95 m/s; the paper's suspension (0.4-0.75) does not appear: in a 0.6 m section a
  lifted stone leaves instead of hanging in the pipe. 6916 collisions in total.
- At the paper's concentration (9 kg, 240 stones, Cv 8.0 % of the section, `slurry_group_30mm_cv8`,
  327 s wall): onset 0.45 m/s, 80 % out at 0.75 m/s against the paper's 0.70 (Fig. 10, 30 kg in
  2 m): +7 %. Stages: jumping to 0.45, uniform 0.50-0.60, delivery 0.65-0.90, against the
  paper's jumping 0.1-0.3, suspension 0.4-0.75, uniform 0.75-0.95.
- The concentration family (Fig. 11; 2026-12-17, 3.4 / 9 / 21 / 27 kg, Cv 3.0 / 8.0 / 18.7 /
  24 % of the 0.6 m section, 244 / 327 / 498 / 567 s wall): 80 % out at 0.70 / 0.75 / 0.70 /
  0.70 m/s, onset 0.55 / 0.45 / 0.40 / 0.40 m/s. The paper's group pick-up falls from 1.1 m/s at
  2.7 % to 0.42 m/s at 18.7 % and then levels off; ours stays at 0.70-0.75 m/s: **the paper's
  trend is not reproduced.** The onset falls with Cv as the paper's pick-up does, and the
  collision count grows and saturates (6.9e3, 7.9e4, 1.9e5, 2.5e5), as the paper's frequency does
  (20, 523, 615). On this short section the criterion is how fast the last 20 % drain (the last
  stones rock on the screen), which a denser bed does not shorten; the paper's 2 m pipe and
  30 kg groups are a run of hours per point here.
- The single-stone family (2026-12-17): 15 / 30 / 50 / 75 mm lifted at 0.47 / 0.81 / 1.21 / 1.52
  m/s (before the inflow fix 0.49 / 0.81 / 1.24 / 1.58), against the paper's 1.00 m/s at 30 mm
  and 1.68 m/s at 75 mm: -19 % and -10 %.
- Collisions (Fig. 11, right) are this code's count of contact starts over the whole run; the
  paper's 20 / 523 / 615 are a "collision frequency" of unstated window and definition: the two
  agree in growing with Cv, not in magnitude.
NOTE
} > docs/results.md
echo "docs/results.md and docs/results/*.png written"
