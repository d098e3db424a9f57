#!/usr/bin/env python3
"""Checks of floating bodies against theory, from body_NAME.csv (bodies.h).

  check_floating.py spin CSV_DT CSV_HALF --inertia ixx,iyy,izz,ixy,ixz,iyz --omega wx,wy,wz
      Torque-free rotation (no fluid in reach, no gravity): the angular velocity against
      Euler's equations integrated here (RK4, 100 steps per output interval), the angular
      momentum I w and the kinetic energy w.I w/2 conserved, their drift falling with the
      step at the scheme's order (CSV_HALF: the same run at half the step).
  check_floating.py draft CSV GAUGE_CSV --height H --ratio RB --window T0,T1 [--tol 0.02]
      A box of height H and density RB times the water's, released near its equilibrium:
      over the window its mean draft (the water level of the height gauges minus the bottom
      of the box, z - H/2) within tol of RB H (Archimedes).
Exit status 1 if a check fails.
"""
import argparse
import sys

import numpy as np

failed = []


def check(ok, what):
    print(f"{what}  {'ok' if ok else 'FAIL'}", flush=True)
    if not ok:
        failed.append(what)


def rotation(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def euler_reference(I, w0, times):
    """Body-frame angular velocity of torque-free motion, I dW/dt = -W x I W, at times."""
    Iinv = np.linalg.inv(I)
    f = lambda W: -Iinv @ np.cross(W, I @ W)
    W, t, out = np.array(w0, float), 0.0, []
    for tk in times:
        n = max(1, int(np.ceil((tk - t) / 1e-5)))
        h = (tk - t) / n
        for _ in range(n):
            k1 = f(W); k2 = f(W + h / 2 * k1); k3 = f(W + h / 2 * k2); k4 = f(W + h * k3)
            W = W + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t = tk
        out.append(W.copy())
    return np.array(out)


def invariants(d, I0):
    L, E, Wb = [], [], []
    for r in d:
        R = rotation([r["q0"], r["q1"], r["q2"], r["q3"]])
        w = np.array([r["wx"], r["wy"], r["wz"]])
        I = R @ I0 @ R.T
        L.append(I @ w); E.append(0.5 * w @ I @ w); Wb.append(R.T @ w)
    return np.array(L), np.array(E), np.array(Wb)


def spin(a):
    v = [float(s) for s in a.inertia.split(",")]
    I0 = np.array([[v[0], v[3], v[4]], [v[3], v[1], v[5]], [v[4], v[5], v[2]]])
    w0 = [float(s) for s in a.omega.split(",")]
    drift = []
    for path in (a.csv, a.csv_half):
        d = np.genfromtxt(path, delimiter=",", names=True)
        L, E, Wb = invariants(d, I0)
        dL = np.abs(L - L[0]).max() / np.linalg.norm(L[0])
        dE = np.abs(E - E[0]).max() / E[0]
        ref = euler_reference(I0, w0, d["time"])
        err = np.abs(Wb - ref).max() / np.linalg.norm(w0)
        print(f"{path}: {len(d)} rows to t = {d['time'][-1]:.4g} s; |L - L0|/|L0| {dL:.3e}, |E - E0|/E0 {dE:.3e}, "
              f"body-frame angular velocity against Euler's equations {err:.3e} of |w0|")
        drift.append((dL, dE, err))
        Wn = np.linalg.norm(Wb - Wb[0], axis=1).max() / np.linalg.norm(w0)
    check(Wn > 0.2, f"the body nutates (non-diagonal inertia): its angular velocity changes by {Wn:.2f} of |w0|")
    for k, name in enumerate(("angular momentum", "kinetic energy", "angular velocity")):
        check(drift[0][k] < a.tol, f"{name}: error {drift[0][k]:.2e} < {a.tol:g}")
        order = np.log2(drift[0][k] / drift[1][k])
        check(order > a.order - 0.3, f"{name}: error falls as dt^{order:.2f} with the step (scheme order {a.order:g})")


def draft(a):
    d = np.genfromtxt(a.csv, delimiter=",", names=True)
    g = np.genfromtxt(a.gauge, delimiter=",", names=True)
    t0, t1 = (float(s) for s in a.window.split(","))
    m = (d["time"] >= t0) & (d["time"] <= t1)
    mg = (g["time"] >= t0) & (g["time"] <= t1)
    cols = [c for c in g.dtype.names if c not in ("step", "time")]
    level = np.mean([g[c][mg].mean() for c in cols])
    z = d["z"][m]
    got = level - (z.mean() - a.height / 2)
    want = a.ratio * a.height
    print(f"window [{t0:g}, {t1:g}] s: water level {level:.5f} m, centre of mass {z.mean():.5f} m "
          f"(swinging {z.max() - z.min():.2e} m), draft {got:.5f} m against rho_b/rho_w H = {want:.5f} m")
    check(abs(got - want) <= a.tol * want, f"draft within {100 * a.tol:g} % ({100 * (got - want) / want:+.2f} %)")


ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
sub = ap.add_subparsers(dest="mode", required=True)
s = sub.add_parser("spin")
s.add_argument("csv"); s.add_argument("csv_half")
s.add_argument("--inertia", required=True); s.add_argument("--omega", required=True)
s.add_argument("--tol", type=float, default=1e-6); s.add_argument("--order", type=float, default=2)
s = sub.add_parser("draft")
s.add_argument("csv"); s.add_argument("gauge")
s.add_argument("--height", type=float, required=True); s.add_argument("--ratio", type=float, required=True)
s.add_argument("--window", required=True); s.add_argument("--tol", type=float, default=0.02)
a = ap.parse_args()
spin(a) if a.mode == "spin" else draft(a)
print("FAILED: " + "; ".join(failed) if failed else "all checks passed")
sys.exit(1 if failed else 0)
