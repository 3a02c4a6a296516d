"""`mpirun -np 2 ballast-mpi run` writes what ParaView opens as one fluid, equal to one rank's: run
with pvpython on run folders of the same scene. ONE ran on one rank (.vti per output), the others
on several (.vti pieces joined by a .pvti per output, named in series.pvd). At the last time of
each series.pvd every array must equal ONE's value for value: the decomposed fluid is
bit-identical (tests/lbm/parallel/test_decomposed_fluid.cpp), and a restart continues bit for bit.
Usage: pvpython check_ranks_run.py ONE MANY [MANY ...]
"""
import sys

from paraview.vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from pvd_last import open_last  # noqa: E402

one, many = sys.argv[1], sys.argv[2:]
_, _, times_one, ref = open_last(one)
rd = ref.GetPointData()
names = [rd.GetArrayName(i) for i in range(rd.GetNumberOfArrays())]
speed = (vtk_to_numpy(rd.GetArray("velocity")) ** 2).sum(axis=1).max() ** 0.5
assert speed > 0.0, "the compared flow is at rest"
for run in many:
    summary, _, times, data = open_last(run)
    assert summary["derived"]["blocks"] > 1, f"{run} ran on one block"
    assert times == times_one, f"{run}: series times {times} against {times_one}"
    assert data.GetExtent() == ref.GetExtent(), (data.GetExtent(), ref.GetExtent())
    pd = data.GetPointData()
    assert names == [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())], names
    for n in names:
        a, b = vtk_to_numpy(pd.GetArray(n)), vtk_to_numpy(rd.GetArray(n))
        assert (a == b).all(), f"{run}: array {n} differs from {one}: max |diff| {abs(a - b).max()}"
    print(f"pvpython: {run} ({summary['derived']['blocks']} blocks) opens as one image, extent {data.GetExtent()}, "
          f"{len(names)} arrays at t = {times[-1]} s equal to {one}'s")
print(f"OK (max |u| {speed:.4g} m/s)")
