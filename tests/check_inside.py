#!/usr/bin/env python3
"""No leak: every fluid particle of a run's last snapshot lies inside the container, and no
particle was lost (the last snapshot holds as many as the first).

  check_inside.py OUTPUT_DIR --box xmin,ymin,zmin,xmax,ymax,zmax --margin DP/2  (inf: an open side)

The box is the container's inner faces; a fluid particle is out once its centre is past the
centres of the innermost wall particles, dp/2 behind the faces (--margin): it is then in the wall.
"""
import argparse
import glob
import os
import sys

import h5py
import numpy as np

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("dir")
ap.add_argument("--box", required=True, help="inner faces of the container")
ap.add_argument("--margin", type=float, required=True, help="dp/2: the innermost wall particles' centres behind the faces [m]")
a = ap.parse_args()
lo_hi = np.array([float(v) for v in a.box.split(",")])
lo, hi = lo_hi[:3] - a.margin, lo_hi[3:] + a.margin
snaps = sorted(glob.glob(os.path.join(a.dir, "particles_*.h5")))
if not snaps:
    sys.exit(f"no snapshots in {a.dir}")
with h5py.File(snaps[0], "r") as f:
    n0 = f["id"].shape[0]
with h5py.File(snaps[-1], "r") as f:
    x, kind, t = f["position"][:], f["kind"][:], f.attrs["time"]
fluid = x[kind == 0]
out = np.any((fluid < lo) | (fluid > hi), axis=1)
ok = out.sum() == 0 and x.shape[0] == n0
print(f"t = {float(np.ravel(t)[0]):.4g} s: {out.sum()} of {fluid.shape[0]} fluid particles outside the container, "
      f"{x.shape[0]} particles of {n0} at the start  {'ok' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
