"""The wake and the outlet of a drag calibration run, frame by frame (pvpython).

Reads the frames `ballast drag --vtk-every N` writes (units: D, U, rho U^2) and prints per frame:
  - the share of outlet cells with backflow (u_z < 0) and the smallest u_z there;
  - two diameters behind the sphere (centre at L/3): the largest lateral speed and the centroid
    of the velocity deficit 1 - u_z relative to the axis, in D (0 while the wake is axisymmetric);
  - the plane-mean pressure next to the inlet and next to the outlet.
Usage: pvpython tools/report/drag_wake.py OUT/re<Re>_n<n>_d<D> D
"""
import glob
import os
import sys

import numpy as np
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

folder, d = sys.argv[1], float(sys.argv[2])
for f in sorted(glob.glob(os.path.join(folder, "vtk", "fluid_*.vti"))):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(f)
    reader.Update()
    data = reader.GetOutput()
    nx, ny, nz = data.GetDimensions()
    u = vtk_to_numpy(data.GetPointData().GetArray("velocity")).reshape(nz, ny, nx, 3)
    p = vtk_to_numpy(data.GetPointData().GetArray("pressure")).reshape(nz, ny, nx)
    outlet = u[-1, :, :, 2]
    z = int(round(nz / 3 + 2 * d))
    lateral = np.sqrt(u[z, :, :, 0] ** 2 + u[z, :, :, 1] ** 2)
    deficit = np.clip(1.0 - u[z, :, :, 2], 0.0, None)
    yy, xx = np.mgrid[0:ny, 0:nx]
    cx = (deficit * xx).sum() / deficit.sum() - (nx - 1) / 2
    cy = (deficit * yy).sum() / deficit.sum() - (ny - 1) / 2
    print(f"{os.path.basename(f)}: outlet backflow {100 * (outlet < 0).mean():.2f} % (min u_z {outlet.min():+.3f}) | "
          f"2 D behind: max lateral {lateral.max():.3f}, wake centroid ({cx / d:+.3f}, {cy / d:+.3f}) D | "
          f"mean p next to inlet {p[1].mean():+.4f}, next to outlet {p[-2].mean():+.4f}")
