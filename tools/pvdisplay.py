"""A display for ParaView's batch interpreter on a headless machine.

Debian's ParaView renders only through X (no EGL, no OSMesa). Without a DISPLAY, start_xvfb()
starts a private Xvfb on a free display (Debian package xvfb) that ends with the caller;
SPH_NO_XVFB=1 turns this off. Used by tools/render_frames.py and tests/paraview_check.py.
"""
import os
import select
import shutil
import subprocess
import time


def needs_x():
    """True if this VTK renders through an X window."""
    try:
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the factory)
        from vtkmodules.vtkRenderingCore import vtkRenderWindow
        return vtkRenderWindow().GetClassName() == "vtkXOpenGLRenderWindow"
    except Exception:
        return False


def _die_with_parent():
    """In the Xvfb child: get SIGTERM when pvbatch ends, even by a crash."""
    try:
        import ctypes
        import signal
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except Exception:
        pass


def start_xvfb(width, height):
    """Returns the Xvfb process (DISPLAY set), or None when no display is needed; raises
    RuntimeError when one is needed and cannot be had."""
    if os.environ.get("DISPLAY") or os.environ.get("SPH_NO_XVFB") == "1" or not needs_x():
        return None
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        raise RuntimeError("no DISPLAY, and this ParaView renders through X: install Xvfb (apt-get install xvfb)")
    rfd, wfd = os.pipe()
    proc = subprocess.Popen(
        [xvfb, "-displayfd", str(wfd), "-screen", "0", f"{max(width, 1280)}x{max(height, 1024)}x24",
         "-nolisten", "tcp", "-noreset"],  # no server reset when a client leaves: a client connecting then fails
        pass_fds=(wfd,), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL, preexec_fn=_die_with_parent)
    os.close(wfd)
    num = b""
    deadline = time.time() + 20
    while not num.endswith(b"\n") and time.time() < deadline:
        ready, _, _ = select.select([rfd], [], [], max(deadline - time.time(), 0))
        if not ready:
            break
        chunk = os.read(rfd, 32)
        if not chunk:
            break
        num += chunk
    os.close(rfd)
    if not num.strip().isdigit():
        proc.kill()
        raise RuntimeError("Xvfb did not start")
    os.environ["DISPLAY"] = ":" + num.decode().strip()
    return proc


def stop_xvfb(proc):
    if proc is None:
        return
    proc.terminate()
    try:
        proc.wait(timeout=5)
    except Exception:
        proc.kill()


def open_series(path):
    """ParaView's legacy XDMF reader on sph's particles.xdmf (the Xdmf3 readers make no cells
    from a Polyvertex topology), and its time values as a list of floats."""
    from paraview.simple import XDMFReader
    reader = XDMFReader(FileNames=[os.path.abspath(path)])
    reader.UpdatePipelineInformation()
    ts = reader.TimestepValues
    if ts is None:
        ts = []
    return reader, ([float(ts)] if isinstance(ts, (int, float)) else [float(t) for t in ts])
