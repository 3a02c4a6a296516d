"""ParaView opens the flow that `ballast drag --vtk-every N` writes: run with pvpython on a case folder.

The frames are in units of the sphere's diameter D and the stream U. Checks, on the last frame:
  - the number of solid cells (cell_type 5) against the sphere's volume pi/6 D^3 in cells
    (cells whose centre lies inside; for D = 8 cells the staircase count is within 5 % of it);
  - the mean velocity through the inlet plane against 1 (the uniform inlet U), to 1 %;
  - the image spacing against 1 / D (lengths in diameters).
Arguments: FOLDER D. Exits non-zero with a message on any mismatch.
"""
import math
import sys

from paraview.simple import PVDReader
from paraview import servermanager
from paraview.vtk.util.numpy_support import vtk_to_numpy

folder, d = sys.argv[1], float(sys.argv[2])
reader = PVDReader(FileName=folder + "/series.pvd")
times = list(reader.TimestepValues)
assert len(times) >= 2, f"expected a series, got times {times}"
reader.UpdatePipeline(times[-1])
data = servermanager.Fetch(reader)
pd = data.GetPointData()
cell_type = vtk_to_numpy(pd.GetArray("cell_type"))
velocity = vtk_to_numpy(pd.GetArray("velocity"))
nx, ny, nz = data.GetDimensions()
solid = int((cell_type == 5).sum())
sphere = math.pi / 6.0 * d ** 3
assert abs(solid / sphere - 1.0) < 0.05, (solid, sphere)
w = velocity.reshape(nz, ny, nx, 3)[0, :, :, 2]  # the inlet plane z = 0 (x fastest)
inlet = float(w.mean())
assert abs(inlet - 1.0) < 0.01, inlet
spacing = data.GetSpacing()
assert all(abs(s - 1.0 / d) < 1e-12 for s in spacing), spacing
print(f"pvpython: {len(times)} frames, {nx}x{ny}x{nz}, solid {solid} cells (sphere {sphere:.1f}), inlet u_z {inlet:.5f} U: OK")
