"""What holds a group of stones up or down: the axial force balance of the stones in the pipe,
frame by frame (pvpython; a run with output.vtk_every_s > 0).

Stone-stone contacts cancel in the sum over stones, so the sum of the stones' contact forces
(`force` in stones_*.vtp) is what the walls exert on the group: the screen can only push up, so
once the group's lowest stone is clear of it the sum is the pipe wall's friction alone. Per frame:
  - the stones in the pipe, how many touch the pipe wall (centre within d/2 + 1 mm of it), the
    lowest stone's clearance above the screen, and their mean u_z (m/s);
  - the axial sums over the submerged weight W = sum (1 - rho_f/rho_s) m g of: the fluid's force
    less the buoyancy it holds (fluid_force_z - rho_f V g with coupling.buoyancy on, so that 1
    means the fluid carries the submerged weight), and the walls' force;
  - the net, (fluid_force_z + walls - m g) / W: 0 for a group at rest or moving steadily.
A group held by the pipe wall against an upward fluid force (a jammed plug: Janssen's arching,
Janssen 1895; Nedderman 1992, Ch. 3) shows fluid > 1 with walls < 0 while it is clear of the screen.
Usage: pvpython tools/report/axial_balance.py OUT_RUN
"""
import glob
import json
import os
import sys

import numpy as np
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

folder = sys.argv[1]
summary = json.load(open(os.path.join(folder, "summary.json")))
inputs = summary["inputs"]
diameter = inputs["domain"]["pipe_diameter_m"]
rho_s, rho_f = inputs["stones"]["density_kg_m3"], inputs["fluid"]["density_kg_m3"]
screen = inputs["stones"]["screen_height_m"]
height = inputs["domain"]["height_m"]
g = 9.81
# The pipe's axis is the centre of the lattice's square cross-section (coupling/run/StoneGroup.cpp).
axis = 0.5 * summary["derived"]["cells"][0] * summary["derived"]["dx_m"]
# fluid_force holds the buoyancy rho_f V g where the scene adds it (coupling.buoyancy, default on).
buoyancy = 1.0 if inputs.get("coupling", {}).get("buoyancy", True) else 0.0

for name in sorted(glob.glob(os.path.join(folder, "vtk", "stones_*.vtp"))):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(name)
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0:
        print(f"{os.path.basename(name)}: no stones")
        continue
    p = data.GetPointData()
    pos = vtk_to_numpy(data.GetPoints().GetData())
    inside = (pos[:, 2] > 0.0) & (pos[:, 2] < height)
    if not inside.any():
        print(f"{os.path.basename(name)}: no stone in the pipe")
        continue
    d = vtk_to_numpy(p.GetArray("diameter"))[inside]
    volume = np.pi / 6.0 * d ** 3
    weight = ((rho_s - rho_f) * volume * g).sum()
    fluid_z = vtk_to_numpy(p.GetArray("fluid_force"))[inside, 2].sum()
    walls_z = vtk_to_numpy(p.GetArray("force"))[inside, 2].sum()
    fluid = (fluid_z - (rho_f * volume * g).sum() * buoyancy) / weight
    walls = walls_z / weight
    net = (fluid_z + walls_z - (rho_s * volume * g).sum()) / weight
    z = pos[inside, 2]
    r = np.hypot(pos[inside, 0] - axis, pos[inside, 1] - axis)
    at_wall = int((r > 0.5 * diameter - 0.5 * d - 1e-3).sum())
    clearance = (z - 0.5 * d).min() - screen
    vz = vtk_to_numpy(p.GetArray("velocity"))[inside, 2].mean()
    print(f"{os.path.basename(name)}: {inside.sum()} stones ({at_wall} at the wall), lowest {clearance * 1e3:+.1f} mm "
          f"above the screen, mean u_z {vz:+.4f} m/s | over W: fluid {fluid:+.3f}, walls {walls:+.3f}, "
          f"net {net:+.3f}")
