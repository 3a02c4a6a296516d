"""pvpython check of a particle .vtp written by dem_write_sample_vtp: array names and one value.

Usage: pvpython check_vtp.py particles.vtp
"""
import sys

from paraview import servermanager  # noqa: F401  (initialises ParaView's VTK)
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

reader = vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
poly = reader.GetOutput()
data = poly.GetPointData()
expected = ["id", "diameter", "velocity", "angular_velocity", "force", "torque", "contact_count"]
missing = [name for name in expected if data.GetArray(name) is None]
if missing:
    sys.exit(f"missing arrays: {missing}")
if poly.GetNumberOfPoints() != 2:
    sys.exit(f"expected 2 points, found {poly.GetNumberOfPoints()}")
diameter = data.GetArray("diameter").GetValue(1)
if diameter != 0.04:  # the second sample stone has radius 0.02 m
    sys.exit(f"diameter of stone 1 is {diameter}, expected 0.04")
print("check_vtp: OK")
