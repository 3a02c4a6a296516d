"""Stone positions in the pipe at chosen times (the paper's Fig. 6), rendered with ParaView.

    pvpython tools/report/render_stones.py RUN_DIR --times 1.0,2.5 --out PREFIX
             [--size 800x1200] [--zrange Z0,Z1]

RUN_DIR is a run folder of a scene with [stones]: its .pvd series (RUN_DIR/series.pvd, else any
RUN_DIR/*.pvd or RUN_DIR/vtk/*.pvd; coupling/output/VtkSeries.cpp) holds per output time a fluid
.vti (part 0) and the stones' .vtp (part 1). For each requested time, the nearest output time is
drawn: the pipe wall as a translucent surface (the contour between Wall cells and the rest of
`cell_type`, lbm/grid/CellFlags.h), a slice through the pipe axis coloured by the fluid's axial
velocity, and the stones as spheres of their `diameter` coloured by their axial velocity; camera
side-on (looking along +y, z up), parallel projection. Writes PREFIX_t<time>.png (time: the
time requested, %g; the image states the output time drawn), each to a temporary name first and
then renamed.

Needs an X display (Debian's ParaView renders through GLX): without DISPLAY the script starts its
own Xvfb (Debian package xvfb) with -noreset and stops it at the end. (With xvfb-run, pass
`-s "-screen 0 1920x1920x24 -noreset"`: without -noreset every other ParaView start on one Xvfb
aborts with "bad X server connection".)
Exit codes: 0 done, 2 bad arguments, no .pvd, no stones part, or a time not in the series
(farther from every output time than half the output interval).
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET



def scalar_bar(ps, lut, view, title, position):
    """A black-on-white colour legend of lut at position (view fractions), a third of the height."""
    bar = ps.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.Position = position
    bar.ScalarBarLength = 0.3
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]

def fail(msg):
    print(f"render_stones.py: {msg}", file=sys.stderr)
    sys.exit(2)


def start_xvfb():
    """A private Xvfb when there is no DISPLAY: (process or None)."""
    if os.environ.get("DISPLAY"):
        return None
    exe = shutil.which("Xvfb")
    if exe is None:
        fail("no DISPLAY and no Xvfb on PATH: install xvfb (Debian) or run under an X server")
    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", "1920x1920x24", "-nolisten", "tcp",
                             "-noreset"], pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    number = b""
    with os.fdopen(r, "rb") as f:
        while not number.endswith(b"\n"):
            c = f.read(1)
            if not c:
                break
            number += c
    if not number.strip().isdigit():
        proc.terminate()
        fail("Xvfb did not start (no display number)")
    os.environ["DISPLAY"] = ":" + number.strip().decode()
    return proc


def find_pvd(run):
    for pattern in ("series.pvd", "*.pvd", os.path.join("vtk", "*.pvd")):
        hits = sorted(glob.glob(os.path.join(run, pattern)))
        if hits:
            return hits[0]
    fail(f"no .pvd series in {run} (looked for series.pvd, *.pvd, vtk/*.pvd): was output.vtk_every_s > 0?")


def read_pvd(path):
    """{part: [(time, absolute file)]} sorted by time."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        fail(f"{path}: not a readable .pvd ({e})")
    parts = {}
    base = os.path.dirname(os.path.abspath(path))
    for ds in root.iter("DataSet"):
        try:
            t, part = float(ds.get("timestep")), int(ds.get("part", "0"))
        except (TypeError, ValueError):
            continue
        parts.setdefault(part, []).append((t, os.path.join(base, ds.get("file", ""))))
    for v in parts.values():
        v.sort()
    return parts


def nearest(entries, t, tol):
    best = min(entries, key=lambda e: abs(e[0] - t))
    if abs(best[0] - t) > tol:
        times = [e[0] for e in entries]
        fail(f"time {t:g} s is not in the series: output times {times[0]:g} .. {times[-1]:g} s "
             f"({len(times)} of them, every ~{tol * 2:g} s); nearest {best[0]:g} s")
    return best


def pipe_geometry(run, fluid_bounds):
    """(centre x, centre y, diameter, z0, z1) from summary.json, else from the image bounds."""
    import json
    x0, x1, y0, y1, z0, z1 = fluid_bounds
    cx, cy, D = 0.5 * (x0 + x1), 0.5 * (y0 + y1), max(x1 - x0, y1 - y0)
    try:
        with open(os.path.join(run, "summary.json")) as f:
            dom = json.load(f)["inputs"]["domain"]
        D = float(dom.get("pipe_diameter_m", D))
    except (OSError, ValueError, KeyError, TypeError):
        pass
    return cx, cy, D, z0, z1


def inlet_at(run, t):
    import csv
    try:
        with open(os.path.join(run, "series.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        best = min(rows, key=lambda r: abs(float(r["time_s"]) - t))
        return float(best["inlet_velocity_m_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def main():
    ap = argparse.ArgumentParser(description="Render the stones of a run at chosen times (pvpython).")
    ap.add_argument("run", metavar="RUN_DIR")
    ap.add_argument("--times", required=True, help="comma-separated times in s, e.g. 1.0,2.5")
    ap.add_argument("--out", required=True, help="output prefix: PREFIX_t<time>.png")
    ap.add_argument("--size", default="800x1200", help="image size WxH in pixels [800x1200]")
    ap.add_argument("--zrange", default=None, help="show only Z0,Z1 m of the pipe (default: all of it)")
    a = ap.parse_args()
    try:
        times = [float(x) for x in a.times.split(",") if x.strip()]
        width, height = (int(x) for x in a.size.lower().split("x"))
        zrange = [float(x) for x in a.zrange.split(",")] if a.zrange else None
    except ValueError as e:
        fail(f"bad --times, --size or --zrange: {e}")
    if not times:
        fail("--times is empty")
    if zrange is not None and (len(zrange) != 2 or zrange[1] <= zrange[0]):
        fail("--zrange needs Z0,Z1 with Z1 > Z0")
    if not os.path.isdir(a.run):
        fail(f"{a.run}: not a folder")
    pvd = find_pvd(a.run)
    parts = read_pvd(pvd)
    if 0 not in parts:
        fail(f"{pvd}: no fluid part (part 0)")
    if 1 not in parts:
        fail(f"{pvd}: no stones part (part 1): a scene without [stones]?")
    out_dir = os.path.dirname(os.path.abspath(a.out))
    if not os.path.isdir(out_dir):
        fail(f"output folder {out_dir} does not exist")
    ts = [e[0] for e in parts[1]]
    gaps = sorted(b - c for b, c in zip(ts[1:], ts[:-1]) if b > c)
    tol = 0.5 * gaps[len(gaps) // 2] if gaps else 1e-9
    tol = max(tol, 1e-9 * max(1.0, abs(ts[-1])))
    picks = []
    for t in times:  # check every time before rendering anything
        ts_stones, stones_file = nearest(parts[1], t, tol)
        ts_fluid, fluid_file = nearest(parts[0], ts_stones, tol)
        for f in (stones_file, fluid_file):
            if not os.path.isfile(f):
                fail(f"{pvd} names {f}, which is missing")
        picks.append((t, ts_stones, fluid_file, stones_file))

    xvfb = start_xvfb()
    try:
        return render(a, picks, width, height, zrange)
    finally:
        if xvfb is not None:
            xvfb.terminate()
            xvfb.wait(timeout=10)


def render(a, picks, width, height, zrange):
    from paraview import simple as ps  # after the argument checks: ParaView takes seconds to load

    view = ps.CreateView("RenderView")
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.EnableRenderOnInteraction = 0
    written = []
    for t_req, t, fluid_file, stones_file in picks:
        for src in list(ps.GetSources().values()):
            ps.Delete(src)
        fluid = ps.XMLImageDataReader(FileName=[fluid_file])
        stones = ps.XMLPolyDataReader(FileName=[stones_file])
        fluid.UpdatePipeline()
        stones.UpdatePipeline()
        fi = fluid.GetDataInformation()
        cx, cy, D, z0, z1 = pipe_geometry(a.run, fi.GetBounds())
        if zrange:
            z0, z1 = max(z0, zrange[0]), min(z1, zrange[1])
        n_stones = stones.GetDataInformation().GetNumberOfPoints()
        names = [fluid.PointData.GetArray(i).GetName() for i in range(fluid.PointData.GetNumberOfArrays())]

        # the pipe wall: contour between Wall cells (cell_type 1) and the rest, translucent
        if "cell_type" in names:
            notwall = ps.Calculator(Input=fluid, ResultArrayName="not_wall", Function="min(abs(cell_type-1),1)")
            wall = ps.Contour(Input=notwall, ContourBy=["POINTS", "not_wall"], Isosurfaces=[0.5])
            if zrange:
                wall = ps.Clip(Input=wall, ClipType="Box", Invert=1)
                wall.ClipType.Position = [cx - D, cy - D, z0]
                wall.ClipType.Length = [2 * D, 2 * D, z1 - z0]
            wd = ps.Show(wall, view)
            ps.ColorBy(wd, None)
            wd.DiffuseColor = [0.55, 0.6, 0.7]
            wd.AmbientColor = [0.55, 0.6, 0.7]
            wd.Opacity = 0.18
        # slice through the axis (normal y) coloured by the fluid's axial velocity
        if "velocity" in names:
            sl = ps.Slice(Input=fluid)
            sl.SliceType = "Plane"
            sl.SliceType.Origin = [cx, cy + 0.02 * D, 0.5 * (z0 + z1)]  # just behind the axis
            sl.SliceType.Normal = [0.0, 1.0, 0.0]
            if zrange:
                sl = ps.Clip(Input=sl, ClipType="Box", Invert=1)
                sl.ClipType.Position = [cx - D, cy - D, z0]
                sl.ClipType.Length = [2 * D, 2 * D, z1 - z0]
            sd = ps.Show(sl, view)
            ps.ColorBy(sd, ("POINTS", "velocity", "Z"))
            lut = ps.GetColorTransferFunction("velocity")
            lut.ApplyPreset("Grayscale", True)
            lut.VectorMode = "Component"
            lut.VectorComponent = 2
            lo, hi = sl.PointData["velocity"].GetRange(2)
            lut.RescaleTransferFunction(min(lo, 0.0), max(hi, 0.05))  # at rest the range is round-off
            lut.AutomaticRescaleRangeMode = "Never"
            sd.Opacity = 0.55
            sd.SetScalarBarVisibility(view, True)
            scalar_bar(ps, lut, view, "fluid u_z [m/s]", [0.02, 0.05])
        # the stones: spheres of their diameter, coloured by their axial velocity
        if n_stones > 0:
            vz = ps.Calculator(Input=stones, ResultArrayName="stone_u_z", Function="velocity_Z")
            gl = ps.Glyph(Input=vz, GlyphType="Sphere")
            gl.GlyphMode = "All Points"
            gl.ScaleArray = ["POINTS", "diameter"]
            gl.ScaleFactor = 1.0  # the sphere source has radius 0.5: diameter 1 before scaling
            gl.OrientationArray = ["POINTS", "No orientation array"]
            gl.GlyphType.ThetaResolution = 24
            gl.GlyphType.PhiResolution = 16
            gd = ps.Show(gl, view)
            ps.ColorBy(gd, ("POINTS", "stone_u_z"))
            slut = ps.GetColorTransferFunction("stone_u_z")
            lo, hi = vz.PointData["stone_u_z"].GetRange()
            top = max(abs(lo), abs(hi), 0.05)  # symmetric: up (warm) and down (cool) as in Figs. 7-8
            slut.ApplyPreset("Turbo", True)
            slut.RescaleTransferFunction(-top, top)
            slut.AutomaticRescaleRangeMode = "Never"
            gd.SetScalarBarVisibility(view, True)
            scalar_bar(ps, slut, view, "stone u_z [m/s]", [0.80, 0.05])
        u_in = inlet_at(a.run, t)
        label = f"t = {t:.3f} s" + (f"\ninlet {u_in:.3f} m/s" if u_in is not None else "") + f"\n{n_stones} stones"
        text = ps.Text(Text=label)
        td = ps.Show(text, view)
        td.WindowLocation = "Upper Left Corner"
        td.Justification = "Left"
        td.FontSize = 14
        td.Color = [0.0, 0.0, 0.0]

        ps.Render(view)  # the first render resets the camera: set it afterwards
        zc = 0.5 * (z0 + z1)
        view.CameraFocalPoint = [cx, cy, zc]
        view.CameraPosition = [cx, cy - 10.0 * max(D, z1 - z0), zc]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        view.CameraParallelProjection = 1
        aspect = width / float(height)
        view.CameraParallelScale = 0.53 * max(z1 - z0, 1.3 * D / aspect)
        ps.Render(view)

        path = f"{a.out}_t{t_req:g}.png"
        tmp = os.path.join(os.path.dirname(os.path.abspath(path)), "." + os.path.basename(path) + ".tmp.png")
        ps.SaveScreenshot(tmp, view, ImageResolution=[width, height], TransparentBackground=0)
        if not os.path.isfile(tmp):
            fail(f"ParaView wrote no image for t = {t:g} s")
        os.replace(tmp, path)
        written.append(path)
        print(f"render_stones.py: t = {t:g} s (requested {t_req:g}), {n_stones} stones -> {path}")
    for src in list(ps.GetSources().values()):
        ps.Delete(src)
    ps.Delete(view)
    return 0


if __name__ == "__main__":
    rc = main()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(rc)  # ParaView 5.11 (Debian) can crash in its own teardown after a render: skip it
