"""The fluid a resolved stone sees in its boundary layer, at one output step (pvpython).

Reads fluid_<step>.vti and stones_<step>.vtp of a run's vtk/ folder and prints, over the fluid
cells whose centres lie within two cells of the first stone's surface (the shell), the median and
mean of `apparent_viscosity` (Pa s, the power law plus any eddy viscosity) and `shear_rate` (1/s).
With the power law tau = K gamma^n the shell's molecular viscosity is K gamma^(n-1) at the median
shear rate: the difference is the closure's (docs/crosscheck.md, "WALE on the 75 mm stone").
Usage: pvpython tools/report/stone_shell.py OUT_RUN STEP
"""
import sys

import numpy as np
from paraview import servermanager as sm
from paraview.simple import XMLImageDataReader, XMLPolyDataReader
from vtk.util.numpy_support import vtk_to_numpy


def main(run, step):
    image = sm.Fetch(XMLImageDataReader(FileName=[f"{run}/vtk/fluid_{step:08d}.vti"]))
    stones = sm.Fetch(XMLPolyDataReader(FileName=[f"{run}/vtk/stones_{step:08d}.vtp"]))
    centre = vtk_to_numpy(stones.GetPoints().GetData())[0]
    radius = 0.5 * vtk_to_numpy(stones.GetPointData().GetArray("diameter"))[0]
    # The lattice's cells are the image's points (lbm/io/FluidVtk.h) or, in other writers, its cells.
    onCells = image.GetCellData().GetNumberOfArrays() > 0
    fields = image.GetCellData() if onCells else image.GetPointData()
    data = {fields.GetArrayName(k): vtk_to_numpy(fields.GetArray(k)) for k in range(fields.GetNumberOfArrays())}
    nx, ny, nz = (n - 1 if onCells else n for n in image.GetDimensions())
    origin, h, half = image.GetOrigin(), image.GetSpacing()[0], 0.5 if onCells else 0.0
    k = np.arange(nx * ny * nz)
    x = origin[0] + (k % nx + half) * h
    y = origin[1] + ((k // nx) % ny + half) * h
    z = origin[2] + (k // (nx * ny) + half) * h
    gap = np.sqrt((x - centre[0]) ** 2 + (y - centre[1]) ** 2 + (z - centre[2]) ** 2) - radius
    shell = (gap > 0.0) & (gap < 2.0 * h) & (data["cell_type"] == 0)
    print(f"shell: {shell.sum()} fluid cells within 2 cells ({2 * h:.4g} m) of the stone's surface")
    for name in ("apparent_viscosity", "shear_rate"):
        values = data[name][shell]
        print(f"{name}: median {np.median(values):.4g}, mean {values.mean():.4g}")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
