#!/usr/bin/env python3
"""Checks a run with inflow and outflow (docs/model.md, "Inflow and outflow") from its
inout.csv and snapshots:

    check_inout.py DIR --length L --velocity U --t-end T [--skip 1] [--tol 0.02] [--ids]

- bookkeeping, at every row: injected - removed equals the change in the fluid, inlet-buffer
  and outlet-buffer particles since the first row (no particle appears or vanishes otherwise);
- balance: over each flow-through time L/U after the first --skip ones, the time-mean fluid
  volume (sum m/rho) is within --tol of the initial one, and the particles injected and removed
  in it agree within --tol of those injected;
- --ids: the first snapshot's ids are 0 .. N0-1; in the last one every id is unique, and the
  ids from N0 on (the injected particles') lie below N0 + injected: new ids are never reused.

Prints each measured number with its bound, then "ok" or "FAIL"; exit status 1 on a failure,
2 on missing output.
"""
import argparse
import csv
import glob
import os
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("dir")
ap.add_argument("--length", type=float, required=True, help="distance from the inflow to the outflow plane [m]")
ap.add_argument("--velocity", type=float, required=True, help="inflow velocity [m/s]")
ap.add_argument("--t-end", type=float, required=True, help="the run's end time (-ts_max_time) [s]: the last row holds until then")
ap.add_argument("--skip", type=int, default=1, help="flow-through times of start-up left out")
ap.add_argument("--tol", type=float, default=0.02)
ap.add_argument("--ids", action="store_true", help="check the particle ids in the snapshots (needs h5py)")
a = ap.parse_args()

path = os.path.join(a.dir, "inout.csv")
if not os.path.exists(path):
    sys.exit(f"{path} not found")
with open(path) as f:
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
if len(rows) < 2:
    sys.exit(f"{path}: fewer than 2 rows")
failed = []


def check(ok, text):
    print(f"{text}  {'ok' if ok else 'FAIL'}")
    if not ok:
        failed.append(text)


held = lambda r: r["fluid_particles"] + r["inlet_particles"] + r["outlet_particles"]
r0 = rows[0]
bad = [r for r in rows if r["injected"] - r["removed"] != held(r) - held(r0)]
check(not bad, f"bookkeeping: injected - removed = change in the particles held, at {len(rows) - len(bad)} of {len(rows)} rows" + (f" (first miss at step {bad[0]['step']:.0f})" if bad else ""))

T = a.length / a.velocity
t_end = a.t_end
nwin = int(t_end / T + 1e-9)
check(nwin > a.skip, f"the run spans {t_end / T:.2f} flow-through times L/U = {T:g} s, more than the {a.skip} left out")


def at(t):
    """The row in force at time t (the last one written at or before t)."""
    return [r for r in rows if r["time"] <= t + 1e-12][-1]


V0 = r0["fluid_volume"]
for k in range(a.skip, nwin):
    t0, t1 = k * T, (k + 1) * T
    # The volume is piecewise constant between rows: integrate it over [t0, t1].
    pts = [t0] + [r["time"] for r in rows if t0 < r["time"] < t1] + [t1]
    mean = sum(at(p)["fluid_volume"] * (q - p) for p, q in zip(pts[:-1], pts[1:])) / T
    check(abs(mean / V0 - 1) <= a.tol, f"flow-through {k + 1} (t = {t0:.3g} .. {t1:.3g} s): mean fluid volume {mean:.6g} m^3, {100 * (mean / V0 - 1):+.2f} % of the initial {V0:.6g} (bound {100 * a.tol:g} %)")
    inj = at(t1)["injected"] - at(t0)["injected"]
    rem = at(t1)["removed"] - at(t0)["removed"]
    check(inj > 0 and abs(inj - rem) <= a.tol * inj, f"flow-through {k + 1}: {inj:.0f} particles injected, {rem:.0f} removed ({100 * (rem / inj - 1) if inj else 0:+.2f} %, bound {100 * a.tol:g} %)")

if a.ids:
    import h5py
    import numpy as np

    snaps = sorted(glob.glob(os.path.join(a.dir, "particles_*.h5")))
    if len(snaps) < 2:
        sys.exit(f"{a.dir}: fewer than 2 snapshots")
    ids0 = np.sort(h5py.File(snaps[0], "r")["id"][:].astype(np.int64).ravel())
    n0 = len(ids0)
    check(np.array_equal(ids0, np.arange(n0)), f"first snapshot: the ids of its {n0} particles are 0 .. {n0 - 1}")
    ids = h5py.File(snaps[-1], "r")["id"][:].astype(np.int64).ravel()
    new = ids[ids >= n0]
    injected = rows[-1]["injected"]
    check(len(np.unique(ids)) == len(ids), f"last snapshot: its {len(ids)} ids are unique")
    check(len(new) > 0 and new.max() < n0 + injected, f"last snapshot: {len(new)} injected particles, ids {new.min() if len(new) else 0} .. {new.max() if len(new) else 0}, within [{n0}, {n0 + injected:.0f}) (N0 + injected)")

print(f"{'FAILED: ' + '; '.join(failed) if failed else 'all checks passed'}")
sys.exit(1 if failed else 0)
