"""Renders the particles of an sph run to PNG frames with ParaView.

Run it with ParaView's batch interpreter (Debian: apt-get install paraview xvfb):

    pvbatch tools/render_frames.py output/dam_break/particles.xdmf output/dam_break/frames \\
        --times 0,0.05,0.1,0.15

writes output/dam_break/frames/frame_0000.png ... frame_0003.png: the snapshots
nearest to the times asked for, the fluid coloured by --field (vectors by their
magnitude) with one colour range for all frames and a colour bar, the walls as
small grey points, and the snapshot's time on each frame. More:

    # every snapshot, seen from above, pressure in a fixed range, and a GIF
    pvbatch tools/render_frames.py out/particles.xdmf out/frames --times all --view xy \\
        --field pressure --range 0,2000 --animation out/dam_break.gif

Views (parallel projection): xz looks along +y with x to the right and z up
(the side of a dam break in the x-z plane); xy looks down -z, x right, y up;
yz looks along -x, y right, z up; iso looks down from the low-x, low-y
corner, x to the right. The walls on the camera's side of the tank's middle
are cut away so they do not hide the fluid (--all-walls keeps them);
--fluid-only leaves the walls out.

--animation NAME.gif|NAME.avi assembles the frames as well: a GIF with Pillow
(from pvbatch's Python), else ffmpeg, else ImageMagick's convert; an AVI with
VTK's FFMPEG writer, else ffmpeg. The PNG frames are kept either way.

The file is opened with ParaView's "XDMF Reader" (the Xdmf3 readers give no
cells for the solver's Polyvertex topology). Debian's ParaView renders through
X only: with no DISPLAY the script starts its own Xvfb (package xvfb) and stops
it at the end; set SPH_NO_XVFB=1 to skip that.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvdisplay  # noqa: E402
import time

FIELDS = {  # name -> (title on the colour bar, vector?)
    "velocity": ("velocity magnitude [m/s]", True),
    "pressure": ("pressure [Pa]", False),
    "density": ("density [kg/m^3]", False),
}
# Direction the camera looks along and its up vector.
VIEWS = {
    "xz": ((0, 1, 0), (0, 0, 1)),
    "xy": ((0, 0, -1), (0, 1, 0)),
    "yz": ((-1, 0, 0), (0, 0, 1)),
    "iso": ((0.55, 1.0, -0.6), (0, 0, 1)),
}
BACKGROUND = [1.0, 1.0, 1.0]
TEXT = [0.0, 0.0, 0.0]
WALL = [0.62, 0.62, 0.62]
MOVING_WALL = [0.35, 0.35, 0.35]


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="pvbatch tools/render_frames.py",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description=__doc__.split("\n\n", 1)[1].split("\nViews")[0],
        epilog="Run with pvbatch, not python3: it needs ParaView's Python modules.")
    p.add_argument("xdmf", help="particles.xdmf written by sph")
    p.add_argument("outdir", help="folder for frame_NNNN.png (made if missing)")
    p.add_argument("--field", choices=sorted(FIELDS), default="velocity",
                   help="colour the fluid by this (vectors by magnitude; default velocity)")
    p.add_argument("--times", default="all", metavar="all|T1,T2,...",
                   help="'all' snapshots (default) or times in s; each picks the nearest snapshot")
    p.add_argument("--size", default="1600x800", metavar="WxH",
                   help="image size in pixels (default 1600x800)")
    p.add_argument("--view", choices=sorted(VIEWS), default="xz",
                   help="xz (default; from -y, x right, z up), xy (from +z), yz (from +x), "
                        "iso (from -x,-y,+z)")
    p.add_argument("--fluid-only", action="store_true",
                   help="draw the fluid (kind 0) only, no wall particles")
    p.add_argument("--all-walls", action="store_true",
                   help="keep the walls on the camera's side (they may hide the fluid)")
    p.add_argument("--range", metavar="MIN,MAX",
                   help="colour range (default: min and max of the field over the fluid in "
                        "all frames rendered)")
    p.add_argument("--point-size", type=float, metavar="PX",
                   help="fluid point size in pixels (default: about one particle spacing)")
    p.add_argument("--animation", metavar="OUT.gif|OUT.avi",
                   help="also assemble the frames into this GIF or AVI")
    p.add_argument("--fps", type=float, default=5.0, help="animation frame rate (default 5)")
    a = p.parse_args(argv)
    try:
        w, h = (int(s) for s in a.size.lower().split("x"))
        if w < 16 or h < 16:
            raise ValueError
        a.size = (w, h)
    except ValueError:
        p.error("--size wants WxH, e.g. 1600x800")
    if a.times.strip().lower() == "all":
        a.times = None
    else:
        try:
            a.times = [float(s) for s in a.times.split(",") if s.strip()]
        except ValueError:
            p.error("--times wants 'all' or a comma-separated list of times")
        if not a.times:
            p.error("--times is empty")
    if a.range is not None:
        try:
            lo, hi = (float(s) for s in a.range.split(","))
            if not hi > lo:
                raise ValueError
            a.range = (lo, hi)
        except ValueError:
            p.error("--range wants MIN,MAX with MIN < MAX")
    if a.animation and os.path.splitext(a.animation)[1].lower() not in (".gif", ".avi"):
        p.error("--animation must end in .gif or .avi")
    if a.fps <= 0:
        p.error("--fps must be positive")
    return a


# --- a display for ParaView builds that render through X -----------------------------------

def start_xvfb(width, height):
    """A private Xvfb when there is no display (tools/pvdisplay.py), or None."""
    try:
        return pvdisplay.start_xvfb(width, height)
    except RuntimeError as e:
        sys.exit(f"render_frames: {e}")


# --- animation -----------------------------------------------------------------------------

def make_animation(frames, out, fps):
    """Assembles the PNG frames into out (.gif or .avi); returns a message."""
    ext = os.path.splitext(out)[1].lower()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    folder = os.path.dirname(frames[0])
    pattern = os.path.join(folder, "frame_%04d.png")
    ffmpeg = shutil.which("ffmpeg")
    if ext == ".gif":
        try:
            from PIL import Image
            imgs = [Image.open(f).convert("RGB") for f in frames]
            pal = [im.quantize(colors=255, method=Image.Quantize.MEDIANCUT) for im in imgs]
            pal[0].save(out, save_all=True, append_images=pal[1:], loop=0,
                        duration=max(int(round(1000 / fps)), 20), optimize=False)
            return f"wrote {out} with Pillow ({len(frames)} frames)"
        except ImportError:
            pass
        if ffmpeg:
            subprocess.run([ffmpeg, "-y", "-loglevel", "error", "-framerate", f"{fps:g}",
                            "-i", pattern, "-frames:v", str(len(frames)),
                            "-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", out],
                           check=True)
            return f"wrote {out} with ffmpeg"
        convert = shutil.which("convert") or shutil.which("magick")
        if convert:
            subprocess.run([convert, "-delay", str(max(int(round(100 / fps)), 2)), "-loop", "0"]
                           + frames + [out], check=True)
            return f"wrote {out} with {os.path.basename(convert)}"
        return (f"no GIF written: ParaView cannot write GIFs and neither Pillow, ffmpeg nor "
                f"ImageMagick's convert is here; the PNG frames are in {folder}")
    # .avi
    try:
        from vtkmodules.vtkIOFFMPEG import vtkFFMPEGWriter
        from vtkmodules.vtkIOImage import vtkPNGReader
        from vtkmodules.vtkImagingCore import vtkImageExtractComponents
    except ImportError:
        vtkFFMPEGWriter = None
    if vtkFFMPEGWriter is not None:
        reader = vtkPNGReader()
        rgb = vtkImageExtractComponents()  # drop an alpha channel if there is one
        rgb.SetComponents(0, 1, 2)
        rgb.SetInputConnection(reader.GetOutputPort())
        writer = vtkFFMPEGWriter()
        writer.SetFileName(out)
        writer.SetRate(max(int(round(fps)), 1))
        writer.SetBitRate(8000000)
        writer.SetInputConnection(rgb.GetOutputPort())
        reader.SetFileName(frames[0])
        rgb.Update()
        writer.Start()
        for f in frames:
            reader.SetFileName(f)
            rgb.Modified()
            writer.Write()
        writer.End()
        if writer.GetError():
            return f"the FFMPEG writer failed on {out}"
        return f"wrote {out} with VTK's FFMPEG writer ({len(frames)} frames)"
    if ffmpeg:
        subprocess.run([ffmpeg, "-y", "-loglevel", "error", "-framerate", f"{fps:g}",
                        "-i", pattern, "-frames:v", str(len(frames)), "-c:v", "mjpeg", "-q:v", "3",
                        out], check=True)
        return f"wrote {out} with ffmpeg"
    return (f"no AVI written: this ParaView has no FFMPEG writer and ffmpeg is missing; "
            f"the PNG frames are in {folder}")


# --- rendering -----------------------------------------------------------------------------

def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _unit(a):
    n = math.sqrt(_dot(a, a)) or 1.0
    return [x / n for x in a]


def main(argv):
    args = parse_args(argv)
    if not os.path.isfile(args.xdmf):
        sys.exit(f"render_frames: {args.xdmf}: no such file")
    global XVFB
    XVFB = start_xvfb(*args.size)

    from paraview.simple import (Threshold, Clip, Text, GetActiveViewOrCreate,
                                 Show, ColorBy, GetColorTransferFunction, GetScalarBar,
                                 Render, SaveScreenshot)

    reader, ts = pvdisplay.open_series(args.xdmf)
    if not ts:  # a file without time values: one frame
        ts = [0.0]
    if args.times is None:
        frames_t = list(ts)
    else:
        frames_t = []
        gaps = [b - a for a, b in zip(ts, ts[1:])]
        tol = 0.01 * min(gaps) if gaps else 0.0
        for t in args.times:
            near = min(ts, key=lambda s: abs(s - t))
            if near in frames_t:
                print(f"t = {t:g} s: nearest snapshot t = {near:g} s is already a frame; skipped")
                continue
            if abs(near - t) > tol:
                print(f"t = {t:g} s: using the nearest snapshot, t = {near:g} s")
            frames_t.append(near)
    field, vector = args.field, FIELDS[args.field][1]

    def kind_between(lo, hi):
        return Threshold(Input=reader, Scalars=["POINTS", "kind"], LowerThreshold=lo,
                         UpperThreshold=hi, ThresholdMethod="Between")

    fluid = kind_between(-0.5, 0.5)

    # Bounds of everything over the frames: the camera stays put from frame to frame.
    bounds = [math.inf, -math.inf] * 3
    for t in frames_t:
        reader.UpdatePipeline(t)
        b = reader.GetDataInformation().GetBounds()
        for i in range(3):
            bounds[2 * i] = min(bounds[2 * i], b[2 * i])
            bounds[2 * i + 1] = max(bounds[2 * i + 1], b[2 * i + 1])
    if not all(math.isfinite(x) for x in bounds):
        sys.exit(f"render_frames: {args.xdmf} has no points")
    centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    ext = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
    diag = math.sqrt(sum(e * e for e in ext)) or 1.0

    # Colour range: given, or over the fluid in all frames.
    if args.range:
        crange = args.range
    else:
        lo, hi = math.inf, -math.inf
        for t in frames_t:
            fluid.UpdatePipeline(t)
            if field not in fluid.PointData.keys():
                continue  # no fluid at this time
            r = fluid.PointData[field].GetRange(-1 if vector else 0)
            lo, hi = min(lo, r[0]), max(hi, r[1])
        if not (math.isfinite(lo) and math.isfinite(hi)):
            sys.exit(f"render_frames: no fluid particles with '{field}' in {args.xdmf}")
        if hi - lo < 1e-12 * max(abs(hi), 1.0):
            lo, hi = lo - 0.5 * max(abs(lo), 1e-3), hi + 0.5 * max(abs(hi), 1e-3)
        crange = (lo, hi)
    print(f"colour range for {field}{' magnitude' if vector else ''}: "
          f"[{crange[0]:.6g}, {crange[1]:.6g}]")

    # The view and camera.
    w, h = args.size
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [w, h]
    view.UseColorPaletteForBackground = 0
    view.Background = BACKGROUND
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = TEXT
    direction, up = VIEWS[args.view]
    direction = _unit(direction)
    up = _unit([up[i] - _dot(up, direction) * direction[i] for i in range(3)])
    right = _cross(direction, up)
    # The scene goes in the part of the image left of the colour bar, between the time
    # label at the top and the orientation axes at the bottom.
    bar_x = 1 - 190 / w  # the colour bar with its labels needs about 190 pixels
    x0, x1, y0, y1 = 0.0, bar_x - 0.03, 0.13, 0.92
    corners = [[bounds[2 * i + ((k >> i) & 1)] - centre[i] for i in range(3)] for k in range(8)]
    half_w = max(max(abs(_dot(c, right)) for c in corners), 1e-9)
    half_h = max(max(abs(_dot(c, up)) for c in corners), 1e-9)
    half_d = max(abs(_dot(c, direction)) for c in corners)
    # Half the height of the image in m at the focal point.
    half_img = 1.04 * max(half_h / (y1 - y0), half_w / ((x1 - x0) * w / h))
    view.CameraParallelProjection = 1
    dist = 2 * diag + half_d
    scale = half_img
    # Move the focal point so that the scene's centre lands in the middle of that part.
    sx = (0.5 - (x0 + x1) / 2) * 2 * half_img * w / h
    sy = (0.5 - (y0 + y1) / 2) * 2 * half_img
    focal = [centre[i] + sx * right[i] + sy * up[i] for i in range(3)]
    px_per_m = h / (2 * half_img)

    def place_camera():
        view.CameraFocalPoint = focal
        view.CameraPosition = [focal[i] - dist * direction[i] for i in range(3)]
        view.CameraViewUp = list(up)
        if scale:
            view.CameraParallelScale = scale

    # Fluid: coloured points about one particle spacing across.
    fd = Show(fluid, view)
    fd.SetRepresentationType("Points")
    if args.point_size:
        psize = args.point_size
    else:
        fluid.UpdatePipeline(frames_t[0])
        pd = fluid.PointData
        dp = 0.0
        if "mass" in pd.keys() and "density" in pd.keys():  # spacing from the volume m/rho
            dp = (max(pd["mass"].GetRange()[1], 0.0)
                  / max(pd["density"].GetRange()[0], 1e-30)) ** (1 / 3)
        psize = min(max(0.9 * dp * px_per_m, 2.0), 30.0)
    fd.PointSize = psize
    fd.RenderPointsAsSpheres = 1
    ColorBy(fd, ("POINTS", field, "Magnitude") if vector else ("POINTS", field))
    lut = GetColorTransferFunction(field)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(crange[0], crange[1])
    fd.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = FIELDS[field][0]
    bar.ComponentTitle = ""
    bar.TitleColor = TEXT
    bar.LabelColor = TEXT
    bar.TitleFontSize = 20
    bar.LabelFontSize = 18
    bar.RangeLabelFormat = "%.4g"
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [bar_x, 0.15]
    bar.ScalarBarLength = 0.7
    bar.ScalarBarThickness = 20

    # Walls: small grey points; those between the camera and the middle cut away.
    if not args.fluid_only:
        for lo, hi, colour in ((0.5, 1.5, WALL), (1.5, 2.5, MOVING_WALL)):
            src = kind_between(lo, hi)
            if not args.all_walls:
                src = Clip(Input=src, ClipType="Plane", Crinkleclip=1)
                src.ClipType.Origin = centre
                src.ClipType.Normal = [-d for d in direction]  # keep the far half
                src.Invert = 1
            wd = Show(src, view)
            wd.SetRepresentationType("Points")
            wd.PointSize = max(psize / 3, 1.5)
            wd.RenderPointsAsSpheres = 0
            wd.ColorArrayName = ["POINTS", ""]
            wd.AmbientColor = wd.DiffuseColor = colour

    label = Text(Text="")
    ld = Show(label, view)
    ld.WindowLocation = "Upper Left Corner"
    ld.FontSize = 28
    ld.Color = TEXT

    os.makedirs(args.outdir, exist_ok=True)
    written = []
    for i, t in enumerate(frames_t):
        view.ViewTime = t
        label.Text = f"t = {t:.4f} s"
        if i == 0:
            Render(view)  # paraview.simple resets the camera on a view's first render
        place_camera()
        Render(view)
        out = os.path.join(args.outdir, f"frame_{i:04d}.png")
        SaveScreenshot(out, view, ImageResolution=[w, h])
        written.append(out)
        print(f"{out}: t = {t:.6g} s", flush=True)
    print(f"{len(written)} frame(s) in {args.outdir}")

    if args.animation:
        print(make_animation(written, args.animation, args.fps))
    return 0


XVFB = None

if __name__ == "__main__":
    try:
        rc = main(sys.argv[1:])
    except SystemExit as e:
        if isinstance(e.code, str):
            print(e.code, file=sys.stderr)
        rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    except Exception:
        import traceback
        traceback.print_exc()
        rc = 1
    pvdisplay.stop_xvfb(XVFB)
    # sys.exit() from pvbatch with a render view alive ends in an X error (GLXBadContext) and
    # exit status 1 or an abort, whatever the status asked for: leave without the teardown.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(rc)
