"""ParaView opens a decomposed fluid as one dataset: run with pvpython on the folder written by
write_decomposed_fluid (mpirun). The .pvti (one .vti piece per rank) must read as one image with
the whole grid's extent, and every array must equal, value for value, the undivided run's
whole.vti (the decomposed run is bit-identical, tests/lbm/parallel/test_decomposed_fluid.cpp).
"""
import sys

from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy

folder = sys.argv[1]


def read(name):
    r = simple.OpenDataFile(f"{folder}/{name}")  # ParaView picks the reader by extension
    assert r is not None, f"ParaView has no reader for {name}"
    r.UpdatePipeline()
    print(f"{name}: {r.GetXMLName()}")
    return simple.servermanager.Fetch(r)


parts = read("fluid.pvti")
whole = read("whole.vti")
assert parts.GetExtent() == whole.GetExtent(), (parts.GetExtent(), whole.GetExtent())
assert parts.GetNumberOfPoints() == whole.GetNumberOfPoints()
pd, wd = parts.GetPointData(), whole.GetPointData()
names = [wd.GetArrayName(i) for i in range(wd.GetNumberOfArrays())]
assert names == [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())], names
for n in names:
    a, b = vtk_to_numpy(pd.GetArray(n)), vtk_to_numpy(wd.GetArray(n))
    assert (a == b).all(), f"array {n} differs: max |diff| {abs(a - b).max()}"
speed = (vtk_to_numpy(pd.GetArray("velocity")) ** 2).sum(axis=1).max() ** 0.5
assert speed > 0.0, "the compared flow is at rest"
print(f"pvpython: fluid.pvti opens as one image, extent {parts.GetExtent()}, {len(names)} arrays equal to "
      f"the undivided run (max |u| {speed:.4g} m/s): OK")
