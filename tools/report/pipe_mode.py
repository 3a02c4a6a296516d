#!/usr/bin/env pvpython
"""The grid-scale mode and the friction factor of a clear pipe run (docs/unresolved.md, "A
grid-scale mode in the k-epsilon water pipe"), from the run's last fluid frame, read with ParaView.

    pvpython tools/report/pipe_mode.py RUN [--plane Z]

Prints, at plane Z (cells; default: two thirds up), the largest odd-even amplitude of u_z over the
fluid cells, a(z) = (u(z) - (u(z-1) + u(z+1)) / 2) / 2, and the Darcy friction factor from the
slope of the plane-mean pressure between 0.3 and 0.9 of the height, f = -dp/dz 2 D / (rho U^2), with
U the planes' mean velocity there and rho, D from the inputs in the run's summary.json. A single frame holds one
phase of a mode that also alternates in time; its spatial amplitude is what this reads."""
import argparse
import glob
import json
import os

import numpy as np
from paraview import servermanager as sm
from paraview.simple import XMLImageDataReader
from vtk.numpy_interface import dataset_adapter as dsa


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--plane", type=int)
    a = ap.parse_args()
    frame = sorted(glob.glob(os.path.join(a.run, "vtk", "fluid_*.vti")))[-1]
    inputs = json.load(open(os.path.join(a.run, "summary.json")))["inputs"]
    r = XMLImageDataReader(FileName=[frame])
    r.UpdatePipeline()
    image = sm.Fetch(r)
    d = dsa.WrapDataObject(image)
    nx, ny, nz = image.GetDimensions()
    dx = image.GetSpacing()[2]
    uz = np.array(d.PointData["velocity"]).reshape(nz, ny, nx, 3)[..., 2]
    p = np.array(d.PointData["pressure"]).reshape(nz, ny, nx)
    kind = np.array(d.PointData["cell_type"]).reshape(nz, ny, nx)
    fluid = kind[nz // 2] == kind[nz // 2][ny // 2, nx // 2]
    z = a.plane if a.plane is not None else 2 * nz // 3
    amp = 0.5 * (uz[z] - 0.5 * (uz[z - 1] + uz[z + 1]))
    zs = np.arange(int(0.3 * nz), int(0.9 * nz))
    pm = np.array([p[k][fluid].mean() for k in zs])
    U = np.mean([uz[k][fluid].mean() for k in zs])
    slope = np.polyfit(zs * dx, pm, 1)[0]
    rho, D = inputs["fluid"]["density_kg_m3"], inputs["domain"]["pipe_diameter_m"]
    print(f"{frame}: plane {z}, largest odd-even amplitude of u_z {np.abs(amp[fluid]).max():.4f} m/s; "
          f"planes {zs[0]}-{zs[-1]}: U {U:.3f} m/s, dp/dz {slope:.1f} Pa/m, friction factor {-slope * 2 * D / (rho * U * U):.4f}")


if __name__ == "__main__":
    main()
