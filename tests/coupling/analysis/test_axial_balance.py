"""tools/report/axial_balance.py on a synthetic frame with known forces (pvpython).

Reference: the balance by hand. Three 50 mm stones (rho_s 2140, water), clear of the screen, one
at the pipe wall. Their fluid forces are chosen so that fluid_force_z - rho_f V g sums to 1.3 W
(W the submerged weight), and their contact forces sum to -0.3 W axially (the walls hold the
group down) with a stone-stone pair that cancels; so the tool must print fluid +1.300,
walls -0.300, net +0.000, 1 stone at the wall. Usage: pvpython test_axial_balance.py TOOL PVPYTHON DIR
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
import numpy as np

tool, pvpython, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.join(work, "vtk"))
cells, dx, D = 16, 0.015, 0.2
axis = 0.5 * cells * dx
json.dump({"inputs": {"stones": {"density_kg_m3": 2140.0, "screen_height_m": 0.05}, "fluid": {"density_kg_m3": 1000.0},
                      "domain": {"height_m": 2.0, "pipe_diameter_m": D}},
           "derived": {"cells": [cells, cells, 133], "dx_m": dx}}, open(os.path.join(work, "summary.json"), "w"))
d = 0.05
pos = np.array([[axis, axis, 0.5], [axis + 0.02, axis, 0.56], [axis + D / 2 - d / 2, axis, 0.62]])
V = math.pi / 6 * d ** 3
W1 = (2140.0 - 1000.0) * V * 9.81  # one stone's submerged weight
buoy = 1000.0 * V * 9.81
fluid = np.array([[0.1, 0.0, buoy + 1.0 * W1], [0.0, 0.2, buoy + 1.5 * W1], [0.0, 0.0, buoy + 1.4 * W1]])
contact = np.array([[0.0, 0.0, 0.7], [0.0, 0.0, -0.7], [0.0, 0.0, -0.9 * W1]])  # a pair, and the wall
poly, pts = vtkPolyData(), vtkPoints()
pts.SetData(numpy_to_vtk(pos, deep=1))
poly.SetPoints(pts)
for name, a in (("diameter", np.full(3, d)), ("velocity", np.zeros((3, 3))), ("force", contact), ("fluid_force", fluid)):
    arr = numpy_to_vtk(np.ascontiguousarray(a), deep=1)
    arr.SetName(name)
    poly.GetPointData().AddArray(arr)
w = vtkXMLPolyDataWriter()
w.SetFileName(os.path.join(work, "vtk", "stones_000000.vtp"))
w.SetInputData(poly)
w.Write()
out = subprocess.run([pvpython, tool, work], capture_output=True, text=True)
print(out.stdout, out.stderr)
m = re.search(r"3 stones \((\d+) at the wall\).*fluid ([-+0-9.]+), walls ([-+0-9.]+), net ([-+0-9.]+)", out.stdout)
ok = m is not None and m.group(1) == "1" and abs(float(m.group(2)) - 1.3) < 1e-3 \
    and abs(float(m.group(3)) + 0.3) < 1e-3 and abs(float(m.group(4))) < 1e-3
print("OK" if ok else "FAIL")
sys.exit(0 if ok else 1)
