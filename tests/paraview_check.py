"""Checks that ParaView reads the solver's particles.xdmf and can render it.

Run with ParaView's batch interpreter, e.g.

    pvbatch tests/paraview_check.py out/particles.xdmf 13280 6 out/check.png

Arguments: the XDMF file, the expected number of particles at the last time,
the expected number of snapshots and the PNG to write. The file is opened with
ParaView's "XDMF Reader" (XDMFReader: it turns the Polyvertex topology into one
vertex cell per particle; the Xdmf3 readers give no cells). Checks:

  * the reader's time steps: the expected count, strictly increasing, from 0;
  * every snapshot loads, with one vertex cell per point;
  * at the last time: the expected number of points, the point arrays velocity
    (3 components), density, pressure, mass, kind, group and id, all finite;
    density within --density-range, mass > 0, kind within [0, 2], ids whole,
    non-negative and unique (one per particle);
  * a render of the last time (Points, point size 3, coloured by velocity
    magnitude, with a colour bar, seen from -y with z up) saved to the PNG,
    which must exist, be non-trivial in size and show particles (pixels other
    than the background colour).

Each check prints "ok" or "FAIL"; the exit status is 1 if any failed.

ParaView's Debian build renders through X only (no EGL, no OSMesa). With no
DISPLAY the script starts its own Xvfb (Debian package xvfb) on a free display
and stops it at the end, so `pvbatch tests/paraview_check.py ...` works
headless as it is; set SPH_NO_XVFB=1 to skip that. numpy is used
when pvbatch's Python has it, and pure Python otherwise. Exit status 2 on a
usage error. The script leaves with os._exit: a plain sys.exit() from pvbatch
with a render view alive ends in an X error and a wrong status.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
import pvdisplay  # noqa: E402
import time

T0 = time.time()

try:
    import numpy as np
except ImportError:
    np = None

REQUIRED = ("velocity", "density", "pressure", "mass", "kind", "group", "id")
IMAGE_SIZE = (1200, 600)
BACKGROUND = (1.0, 1.0, 1.0)

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="pvbatch tests/paraview_check.py",
        description="Check that ParaView's XDMF Reader loads the solver's particles.xdmf and "
                    "renders it. Exit status 1 if any check fails.")
    p.add_argument("xdmf", help="particles.xdmf written by sph")
    p.add_argument("points", type=int, help="expected number of particles at the last time")
    p.add_argument("steps", type=int, help="expected number of snapshots (time steps)")
    p.add_argument("png", help="PNG to render the last time to")
    p.add_argument("--density-range", default="900,1100", metavar="MIN,MAX",
                   help="allowed density in kg/m^3 (default 900,1100, for water)")
    a = p.parse_args(argv)
    try:
        lo, hi = (float(s) for s in a.density_range.split(","))
    except ValueError:
        p.error("--density-range wants MIN,MAX")
    a.density_range = (lo, hi)
    return a


def start_display(width, height):
    """A private Xvfb when there is no display (tools/pvdisplay.py), or None."""
    try:
        proc = pvdisplay.start_xvfb(width, height)
    except RuntimeError as e:
        print(f"note: {e}; the render check will fail", flush=True)
        return None
    if proc is not None:
        print(f"note: no DISPLAY; started Xvfb on {os.environ['DISPLAY']}", flush=True)
    return proc


def values(arr):
    """All values of a vtkDataArray as a flat list (or numpy array)."""
    if np is not None:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        return vtk_to_numpy(arr).ravel()
    n = arr.GetNumberOfTuples() * arr.GetNumberOfComponents()
    return [arr.GetValue(i) for i in range(n)]


def all_finite(v):
    if np is not None:
        return bool(np.all(np.isfinite(v)))
    return all(math.isfinite(x) for x in v)


def vmin_vmax(v):
    if np is not None:
        return float(np.min(v)), float(np.max(v))
    return min(v), max(v)


def check_ids(v, n):
    if np is not None:
        whole = bool(np.all(v == np.round(v)))
        uniq = int(np.unique(v).size)
    else:
        whole = all(x == round(x) for x in v)
        uniq = len(set(v))
    lo, hi = vmin_vmax(v) if len(v) else (0.0, -1.0)
    check(whole and lo >= 0, f"ids are whole and non-negative (min {lo:g}, max {hi:g})")
    check(uniq == n, f"ids unique: {uniq} distinct ids for {n} particles")


def scene_pixels(png):
    """Share of the scene's pixels that are not the background, and their colours.

    The scene is the image left of the colour bar (x < 0.85 w) less the corner of the
    orientation axes (x < 0.15 w, y < 0.25 h), so the bar and the axes alone do not count."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    arr = img.GetPointData().GetScalars()
    nc = arr.GetNumberOfComponents()
    bg = tuple(round(255 * c) for c in BACKGROUND)
    xs, xa, ya = int(0.85 * w), int(0.15 * w), int(0.25 * h)  # VTK images: row 0 at the bottom
    if np is not None:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        a = vtk_to_numpy(arr).reshape(h, w, nc)[:, :, :3].astype(int)
        inside = np.zeros((h, w), bool)
        inside[:, :xs] = True
        inside[:ya, :xa] = False
        px = a[inside]
        other = np.any(np.abs(px - np.array(bg)) > 8, axis=1)
        colours = len(np.unique(px[other], axis=0)) if other.any() else 0
        return float(other.mean()), colours, (w, h)
    n = other = 0
    seen = set()
    for y in range(0, h, 3):  # every 3rd row and column: quick enough in pure Python
        for x in range(0, xs, 3):
            if x < xa and y < ya:
                continue
            i = y * w + x
            p = tuple(int(arr.GetComponent(i, c)) for c in range(3))
            n += 1
            if max(abs(p[c] - bg[c]) for c in range(3)) > 8:
                other += 1
                seen.add(p)
    return other / max(n, 1), len(seen), (w, h)


def main(argv):
    args = parse_args(argv)
    if not check(os.path.isfile(args.xdmf), f"{args.xdmf} exists"):
        return 1
    global XVFB
    XVFB = start_display(*IMAGE_SIZE)

    from paraview import servermanager
    from paraview.simple import (ForceTime, GetActiveViewOrCreate, Show,
                                 ColorBy, GetColorTransferFunction, GetScalarBar,
                                 Render, SaveScreenshot, GetParaViewVersion)
    print(f"note: ParaView {GetParaViewVersion()}, "
          f"numpy {'available' if np is not None else 'not available'}, "
          f"startup {time.time() - T0:.1f} s", flush=True)

    reader, ts = pvdisplay.open_series(args.xdmf)

    check(len(ts) == args.steps, f"{len(ts)} time steps (expected {args.steps})")
    check(all(b > a for a, b in zip(ts, ts[1:])), "times strictly increasing")
    check(bool(ts) and abs(ts[0]) < 1e-12, f"first time is 0 (got {ts[0] if ts else 'none'})")
    if ts:
        print(f"      times: {', '.join(f'{t:.6g}' for t in ts)}")
    t_last = ts[-1] if ts else 0.0

    # Every snapshot loads with one vertex cell per point.
    bad = []
    for t in ts:
        reader.UpdatePipeline(t)
        di = reader.GetDataInformation()
        if di.GetNumberOfPoints() <= 0 or di.GetNumberOfCells() != di.GetNumberOfPoints():
            bad.append(f"t={t:g}: {di.GetNumberOfPoints()} points, {di.GetNumberOfCells()} cells")
    check(not bad, "every snapshot loads with one vertex cell per point"
          + (" (" + "; ".join(bad) + ")" if bad else ""))

    # The last time, fetched from the pipeline.
    reader.UpdatePipeline(t_last)
    di = reader.GetDataInformation()
    check(di.GetNumberOfPoints() == args.points,
          f"{di.GetNumberOfPoints()} points at t = {t_last:g} (expected {args.points})")
    present = sorted(reader.PointData.keys())
    missing = [a for a in REQUIRED if a not in present]
    extra = [a for a in present if a not in REQUIRED]
    check(not missing, f"point arrays {', '.join(present)}"
          + (f"; missing {', '.join(missing)}" if missing else "")
          + (f" (besides the required: {', '.join(extra)})" if extra else ""))

    data = servermanager.Fetch(ForceTime(Input=reader, ForcedTime=t_last, IgnorePipelineTime=1))
    n = data.GetNumberOfPoints()
    pd = data.GetPointData()
    check(n == di.GetNumberOfPoints(), f"fetched {n} points at t = {t_last:g}")

    def arr(name, comps=1):
        a = pd.GetArray(name)
        if a is None:
            return None
        ok = a.GetNumberOfComponents() == comps and a.GetNumberOfTuples() == n
        check(ok, f"{name}: {a.GetNumberOfTuples()} x {a.GetNumberOfComponents()} values")
        v = values(a)
        check(all_finite(v), f"{name}: all finite")
        return v if ok else None

    vel = arr("velocity", 3)
    if vel is not None:
        vmax = pd.GetArray("velocity").GetRange(-1)[1]
        check(vmax < 1e3, f"velocity magnitude up to {vmax:.4g} m/s")
    rho = arr("density")
    if rho is not None:
        lo, hi = vmin_vmax(rho)
        dlo, dhi = args.density_range
        check(dlo <= lo and hi <= dhi,
              f"density in [{lo:.6g}, {hi:.6g}], within [{dlo:g}, {dhi:g}]")
    p = arr("pressure")
    if p is not None:
        lo, hi = vmin_vmax(p)
        print(f"      pressure in [{lo:.6g}, {hi:.6g}] Pa")
    m = arr("mass")
    if m is not None:
        lo, hi = vmin_vmax(m)
        check(lo > 0, f"mass in [{lo:.6g}, {hi:.6g}], positive")
    k = arr("kind")
    if k is not None:
        lo, hi = vmin_vmax(k)
        check(0 <= lo and hi <= 2, f"kind in [{lo:g}, {hi:g}], within [0, 2]")
        if np is not None:
            counts = {int(c): int((k == c).sum()) for c in np.unique(k)}
        else:
            counts = {}
            for x in k:
                counts[int(x)] = counts.get(int(x), 0) + 1
        check(counts.get(0, 0) > 0, "there are fluid particles (kind 0): "
              + ", ".join(f"kind {c}: {counts[c]}" for c in sorted(counts)))
    g = arr("group")
    if g is not None:
        lo, hi = vmin_vmax(g)
        print(f"      group in [{lo:g}, {hi:g}]")
    ids = arr("id")
    if ids is not None:
        check_ids(ids, n)

    # Render the last time.
    png = os.path.abspath(args.png)
    os.makedirs(os.path.dirname(png), exist_ok=True)
    if os.path.exists(png):
        os.remove(png)
    t_render = time.time()
    try:
        view = GetActiveViewOrCreate("RenderView")
        view.ViewSize = list(IMAGE_SIZE)
        view.ViewTime = t_last
        view.OrientationAxesVisibility = 1
        view.UseColorPaletteForBackground = 0
        view.Background = list(BACKGROUND)
        view.OrientationAxesLabelColor = [0, 0, 0]
        disp = Show(reader, view)
        disp.SetRepresentationType("Points")
        disp.PointSize = 3
        ColorBy(disp, ("POINTS", "velocity", "Magnitude"))
        disp.RescaleTransferFunctionToDataRange(False, True)
        disp.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(GetColorTransferFunction("velocity"), view)
        bar.Title = "velocity magnitude"
        bar.ComponentTitle = "[m/s]"
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        bar.TitleFontSize = bar.LabelFontSize = 16
        bar.RangeLabelFormat = "%.4g"
        bar.WindowLocation = "Any Location"
        bar.Orientation = "Vertical"
        bar.Position = [0.88, 0.15]
        bar.ScalarBarLength = 0.7
        Render(view)  # paraview.simple resets the camera on a view's first render
        # Side view: looking along +y, x to the right, z up; the scene left of the colour bar.
        b = di.GetBounds()
        c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        w, h = IMAGE_SIZE
        scale = 1.1 * max((b[5] - b[4]) / 2, (b[1] - b[0]) / 2 / (0.8 * w / h), 1e-9)
        c[0] += 0.1 * 2 * scale * w / h
        view.CameraFocalPoint = c
        view.CameraPosition = [c[0], c[1] - 10 * max(b[1] - b[0], b[5] - b[4], 1e-9), c[2]]
        view.CameraViewUp = [0, 0, 1]
        view.CameraParallelProjection = 1
        view.CameraParallelScale = scale
        Render(view)
        SaveScreenshot(png, view, ImageResolution=list(IMAGE_SIZE))
    except Exception as e:  # a Python error; a crash of the GL layer ends the process
        check(False, f"render: {type(e).__name__}: {e}")
    size = os.path.getsize(png) if os.path.exists(png) else 0
    if check(size > 10000, f"{png}: {size} bytes (render took {time.time() - t_render:.1f} s)"):
        frac, colours, dims = scene_pixels(png)
        check(tuple(dims[:2]) == IMAGE_SIZE, f"image is {dims[0]}x{dims[1]}")
        check(frac > 0.005 and colours > 20,
              f"image shows particles: {100 * frac:.1f}% of the scene's pixels not background, "
              f"{colours} colours")

    print(f"{'FAIL' if failures else 'ok'}: {len(failures)} failed check(s), "
          f"{time.time() - T0:.1f} s in all", flush=True)
    return 1 if failures else 0


XVFB = None

if __name__ == "__main__":
    try:
        rc = main(sys.argv[1:])
    except SystemExit as e:  # argparse: --help, usage errors
        rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    except Exception:
        import traceback
        traceback.print_exc()
        print("FAIL: the check script raised", flush=True)
        rc = 1
    pvdisplay.stop_xvfb(XVFB)
    # sys.exit() from pvbatch with a render view alive ends in an X error (GLXBadContext) and
    # exit status 1 or an abort, whatever the status asked for: leave without the teardown.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(rc)
