"""`mpirun -np N ballast-mpi run` writes what ParaView opens as one fluid (and one set of stones),
equal to one rank's: run with pvpython on run folders of the same scene. ONE ran on one rank (.vti
per output), the others on several (.vti pieces joined by a .pvti per output, named in
series.pvd; the stones' .vtp written once, by block 0). At the last time of each series.pvd every
array of every part must equal ONE's value for value, and the stones' positions too: the
decomposed fluid is bit-identical (tests/lbm/parallel/test_decomposed_fluid.cpp), every rank
holds the same stones, and a restart continues bit for bit.
Usage: pvpython check_ranks_run.py ONE MANY [MANY ...]
"""
import sys

from paraview.vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from pvd_last import open_last  # noqa: E402


def parts(data):
    """The datasets of a .pvd time: one image, or (with stones) the leaves of each part."""
    if not data.IsA("vtkMultiBlockDataSet"):
        return [data]
    out = []
    for i in range(data.GetNumberOfBlocks()):
        block = data.GetBlock(i)
        while block.IsA("vtkMultiBlockDataSet"):
            assert block.GetNumberOfBlocks() == 1, block.GetNumberOfBlocks()
            block = block.GetBlock(0)
        out.append(block)
    return out


def arrays(dataset):
    pd = dataset.GetPointData()
    named = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    if dataset.IsA("vtkPolyData"):
        named["(points)"] = vtk_to_numpy(dataset.GetPoints().GetData())
    return named


one, many = sys.argv[1], sys.argv[2:]
_, _, times_one, ref = open_last(one)
ref_parts = [arrays(p) for p in parts(ref)]
speed = (ref_parts[0]["velocity"] ** 2).sum(axis=1).max() ** 0.5
assert speed > 0.0, "the compared flow is at rest"
for run in many:
    summary, _, times, data = open_last(run)
    assert summary["derived"]["blocks"] > 1, f"{run} ran on one block"
    assert times == times_one, f"{run}: series times {times} against {times_one}"
    got = parts(data)
    assert len(got) == len(ref_parts), (len(got), len(ref_parts))
    assert got[0].GetExtent() == parts(ref)[0].GetExtent(), (got[0].GetExtent(), parts(ref)[0].GetExtent())
    for k, (p, r) in enumerate(zip(got, ref_parts)):
        a = arrays(p)
        assert list(a) == list(r), (k, list(a), list(r))
        for n in r:
            assert a[n].shape == r[n].shape and (a[n] == r[n]).all(), \
                f"{run}: part {k} array {n} differs from {one}: max |diff| {abs(a[n] - r[n]).max()}"
    print(f"pvpython: {run} ({summary['derived']['blocks']} blocks) opens as one image, extent {got[0].GetExtent()}"
          f"{', and the stones' if len(got) > 1 else ''}; {sum(len(r) for r in ref_parts)} arrays at "
          f"t = {times[-1]} s equal to {one}'s")
print(f"OK (max |u| {speed:.4g} m/s)")
