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
  check_floating.py buoyancy CSV GAUGE_CSV --width B --bottom ZB --window T0,T1 [--tol 0.01]
      A box of width B held with its bottom at ZB (-NAME_fix x,z,ry, 2D): the mean vertical
      force on it within tol of Archimedes' rho0 g B (level - ZB).
  check_floating.py momentum DIR --body NAME --mass M [--tol 1e-9]
      No gravity, no walls (periodic): at each snapshot of DIR the fluid's momentum plus the
      body's, M times its velocity in body_NAME.csv, equal to the first within tol relative
      (the CSV's 10 digits), while the body, pushed at t = 0, gives some of it to the water.
  check_floating.py roll CSV --expect upright|capsize
      A box set rolling (2D: pitch, the angle about y) with a metacentric height GM > 0
      (upright: its first swing between 10 and 30 degrees, then back towards upright: the
      largest angle over the last third of the run at most 0.6 of the first swing) or GM < 0
      (capsize: it turns past 60 degrees).
  check_floating.py response CSV GAUGE_CSV --period T --window T0,T1 [--gauge h_04] [--plot PNG]
      A body in regular waves (cases/floating_box_waves.opts): the first-harmonic amplitudes at
      the wave period of its heave, its pitch and the incident wave (the gauge upstream), the
      heave response amplitude (heave over wave amplitude), and its drift. Reported, with a plot
      of heave, pitch and the wave against time; nothing asserted.
  check_floating.py heave CSV --mass M --added-mass MA --width B [--periods 1.25] [--tol 0.1]
      A body released above its equilibrium, heave only: a damped cosine z_eq + A e^(-k t)
      cos(w t + phi) fitted to its height over the first `periods` periods of theory,
      2 pi sqrt((M + MA)/(rho g B)) (B: its waterline width; MA its heave added mass); the
      period 2 pi/w within tol of it, and the motion decays (k > 0, and over the window's last
      quarter the swing at most half the release offset). The window: the release, the first
      trough and crest, while the swing stands well above the body's noise.
  check_floating.py rest CSV --height H --floor Z --dp DP
      A box heavier than water sinking onto a fixed floor at Z: its bottom (z - H/2) never
      below the floor's face, and at the end at rest (below 0.02 m/s) within 2 dp above it.
  check_floating.py contact DIR --groups G1,G2 --dp DP [--min 0.5]
      Two objects (their groups, -sph_objects order from 0) that meet: in every snapshot of
      DIR the closest pair of their particles at least min dp apart (no body through another),
      and in the last one closer than 1.5 dp (they touch).
Exit status 1 if a check fails.
"""
import argparse
import glob
import os
import sys

import h5py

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


def buoyancy(a):
    d = np.genfromtxt(a.csv, delimiter=",", names=True)
    g = np.genfromtxt(a.gauge, delimiter=",", names=True)
    t0, t1 = (float(s) for s in a.window.split(","))
    m, mg = (d["time"] >= t0) & (d["time"] <= t1), (g["time"] >= t0) & (g["time"] <= t1)
    level = np.mean([g[c][mg].mean() for c in g.dtype.names if c not in ("step", "time")])
    got, want = d["fz"][m].mean(), a.rho * a.g * a.width * (level - a.bottom)
    print(f"window [{t0:g}, {t1:g}] s: water level {level:.5f} m, vertical force {got:.3f} N/m (std {d['fz'][m].std():.2f}) "
          f"against rho0 g B (level - bottom) = {want:.3f} N/m")
    check(abs(got - want) <= a.tol * want, f"buoyancy within {100 * a.tol:g} % ({100 * (got - want) / want:+.2f} %)")


def momentum(a):
    d = np.genfromtxt(os.path.join(a.dir, f"body_{a.body}.csv"), delimiter=",", names=True)
    total, body = [], []
    for path in sorted(glob.glob(os.path.join(a.dir, "particles_*.h5"))):
        with h5py.File(path, "r") as h:
            t = float(np.ravel(h.attrs["time"])[0])
            fluid = h["kind"][:].ravel() == 0
            P = (h["mass"][:].ravel()[fluid, None] * h["velocity"][:][fluid]).sum(axis=0)
        r = d[np.argmin(np.abs(d["time"] - t))]
        assert abs(r["time"] - t) < 1e-9, f"no row of body_{a.body}.csv at t = {t}"
        B = a.mass * np.array([r["vx"], r["vy"], r["vz"]])
        total.append(P + B); body.append(B)
    total, body = np.array(total), np.array(body)
    scale = np.linalg.norm(total[0])
    drift = np.abs(total - total[0]).max() / scale
    print(f"{len(total)} snapshots to t = {d['time'][-1]:.3g} s: momentum {total[0]}, the body's from {body[0]} to {body[-1]}")
    check(drift < a.tol, f"fluid + body momentum conserved: {drift:.2e} relative < {a.tol:g}")
    share = np.linalg.norm(body[1:], axis=1).max() / np.linalg.norm(body[0])
    check(share < 0.8, f"the body gives the water momentum: its own at most {share:.2f} of the first after t = 0")


def roll(a):
    d = np.genfromtxt(a.csv, delimiter=",", names=True)
    t, ang = d["time"], np.degrees(np.abs(d["pitch"]))
    late = t >= t[-1] * 2 / 3
    print(f"{len(t)} rows to t = {t[-1]:.3g} s: largest angle {ang.max():.1f} degrees at t = {t[np.argmax(ang)]:.2f} s, "
          f"over the last third {ang[late].max():.1f} degrees")
    if a.expect == "capsize":
        check(ang.max() > 60, f"GM < 0: it capsizes ({ang.max():.1f} degrees > 60)")
        return
    first = ang[t <= t[-1] / 3].max()
    check(10 <= first <= 30, f"GM > 0: the first swing, {first:.1f} degrees, between 10 and 30")
    check(ang[late].max() <= 0.6 * first, f"it rights itself: {ang[late].max():.1f} degrees over the last third, at most 0.6 of the first swing")


def harmonic(t, y, period):
    A = np.c_[np.sin(2 * np.pi * t / period), np.cos(2 * np.pi * t / period), np.ones_like(t)]
    c = np.linalg.lstsq(A, y, rcond=None)[0]
    return np.hypot(c[0], c[1]), c[2]


def response(a):
    d = np.genfromtxt(a.csv, delimiter=",", names=True)
    g = np.genfromtxt(a.gauge_csv, delimiter=",", names=True)
    t0, t1 = (float(s) for s in a.window.split(","))
    m, mg = (d["time"] >= t0) & (d["time"] <= t1), (g["time"] >= t0) & (g["time"] <= t1)
    heave, _ = harmonic(d["time"][m], d["z"][m], a.period)
    pitch, _ = harmonic(d["time"][m], np.degrees(d["pitch"][m]), a.period)
    wave, level = harmonic(g["time"][mg], g[a.gauge][mg], a.period)
    drift = d["x"][m][-1] - d["x"][m][0]
    print(f"window [{t0:g}, {t1:g}] s at T = {a.period:g} s: incident wave amplitude {wave:.4f} m (gauge {a.gauge}), "
          f"heave amplitude {heave:.4f} m: response {heave / wave:.3f}; pitch amplitude {pitch:.2f} degrees; "
          f"drift {drift:+.4f} m ({drift / (t1 - t0):+.4f} m/s)")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
        ax[0].plot(g["time"], g[a.gauge] - level, label=f"incident wave ({a.gauge})", color="0.5")
        ax[0].plot(d["time"], d["z"] - d["z"][m].mean(), label=f"heave (response {heave / wave:.2f})")
        ax[0].set_ylabel("elevation [m]"); ax[0].legend(loc="upper left")
        ax[1].plot(d["time"], np.degrees(d["pitch"]), label="pitch")
        ax[1].set_ylabel("angle [degrees]"); ax[1].set_xlabel("t [s]"); ax[1].legend(loc="upper left")
        for x in ax:
            x.axvspan(t0, t1, color="0.9")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
        print(f"plot: {a.plot}")


def heave(a):
    from scipy.optimize import curve_fit
    d = np.genfromtxt(a.csv, delimiter=",", names=True)
    T = 2 * np.pi * np.sqrt((a.mass + a.added_mass) / (a.rho * a.g * a.width))
    m = d["time"] <= a.periods * T
    t, z = d["time"][m], d["z"][m]
    check(t[-1] >= 0.95 * a.periods * T, f"the record reaches {a.periods:g} periods of theory ({t[-1]:.3f} s of {a.periods * T:.3f} s)")
    f = lambda t, ze, A, k, w, ph: ze + A * np.exp(-k * t) * np.cos(w * t + ph)
    p, _ = curve_fit(f, t, z, p0=[z[-1], z[0] - z[-1], 1.0, 2 * np.pi / T, 0.0])
    ze, A, k, w, ph = p
    rms = np.sqrt(np.mean((f(t, *p) - z) ** 2))
    got = 2 * np.pi / abs(w)
    print(f"theory: 2 pi sqrt((M + MA)/(rho g B)) = {T:.4f} s (without added mass {T * np.sqrt(a.mass / (a.mass + a.added_mass)):.4f} s)")
    print(f"fit over [0, {t[-1]:.3f}] s: z_eq {ze:.5f} m, release offset {z[0] - ze:+.5f} m, decay rate {k:.3f} 1/s "
          f"(damping ratio {k / np.hypot(w, k):.3f}), period {got:.4f} s, rms misfit {rms:.1e} m")
    check(abs(got - T) <= a.tol * T, f"period within {100 * a.tol:g} % of theory ({100 * (got - T) / T:+.1f} %)")
    late = z[t >= 0.75 * t[-1]]
    swing = np.abs(late - ze).max()
    check(k > 0 and swing <= 0.5 * abs(z[0] - ze), f"decays: rate {k:.3f} 1/s, swing over the last quarter {swing:.2e} m against the release offset {abs(z[0] - ze):.2e} m")


def rest(a):
    d = np.genfromtxt(a.csv, delimiter=",", names=True)
    bottom = d["z"] - a.height / 2
    speed = np.sqrt(d["vx"] ** 2 + d["vy"] ** 2 + d["vz"] ** 2)
    print(f"{len(d)} rows to t = {d['time'][-1]:.3g} s: bottom from {bottom[0]:.4f} m to {bottom[-1]:.4f} m (lowest {bottom.min():.4f}), "
          f"fastest {speed.max():.3f} m/s, at the end {speed[-1]:.4f} m/s")
    check(bottom.min() >= a.floor, f"never through the floor: lowest bottom {bottom.min() - a.floor:+.4f} m from its face")
    check(speed[-1] < 0.02 and bottom[-1] - a.floor <= 2 * a.dp, f"at rest on it: {speed[-1]:.4f} m/s, {(bottom[-1] - a.floor) / a.dp:.2f} dp above")


def contact(a):
    g1, g2 = (int(s) for s in a.groups.split(","))
    closest = []
    for path in sorted(glob.glob(os.path.join(a.dir, "particles_*.h5"))):
        with h5py.File(path, "r") as h:
            group, x = h["group"][:].ravel(), h["position"][:]
        p, q = x[group == g1], x[group == g2]
        d2 = ((p[:, None, :] - q[None, :, :]) ** 2).sum(axis=2)
        closest.append(np.sqrt(d2.min()) / a.dp)
    closest = np.array(closest)
    print(f"{len(closest)} snapshots: the closest particles of groups {g1} and {g2}, in dp: " + " ".join(f"{c:.2f}" for c in closest))
    check(closest.min() >= a.min, f"no body through the other: closest {closest.min():.2f} dp >= {a.min:g}")
    check(closest[-1] < 1.5, f"they touch at the end: {closest[-1]:.2f} dp < 1.5")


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
s = sub.add_parser("buoyancy")
s.add_argument("csv"); s.add_argument("gauge")
s.add_argument("--width", type=float, required=True); s.add_argument("--bottom", type=float, required=True)
s.add_argument("--window", required=True); s.add_argument("--tol", type=float, default=0.01)
s.add_argument("--rho", type=float, default=1000); s.add_argument("--g", type=float, default=9.81)
s = sub.add_parser("momentum")
s.add_argument("dir"); s.add_argument("--body", required=True); s.add_argument("--mass", type=float, required=True)
s.add_argument("--tol", type=float, default=1e-9)
s = sub.add_parser("roll")
s.add_argument("csv"); s.add_argument("--expect", choices=["upright", "capsize"], required=True)
s = sub.add_parser("response")
s.add_argument("csv"); s.add_argument("gauge_csv")
s.add_argument("--period", type=float, required=True); s.add_argument("--window", required=True)
s.add_argument("--gauge", default="h_04"); s.add_argument("--plot")
s = sub.add_parser("heave")
s.add_argument("csv"); s.add_argument("--mass", type=float, required=True); s.add_argument("--added-mass", type=float, required=True)
s.add_argument("--width", type=float, required=True); s.add_argument("--periods", type=float, default=1.25)
s.add_argument("--tol", type=float, default=0.1); s.add_argument("--rho", type=float, default=1000); s.add_argument("--g", type=float, default=9.81)
s = sub.add_parser("rest")
s.add_argument("csv"); s.add_argument("--height", type=float, required=True); s.add_argument("--floor", type=float, required=True)
s.add_argument("--dp", type=float, required=True)
s = sub.add_parser("contact")
s.add_argument("dir"); s.add_argument("--groups", required=True); s.add_argument("--dp", type=float, required=True)
s.add_argument("--min", type=float, default=0.5)
a = ap.parse_args()
{"contact": contact, "heave": heave, "rest": rest, "spin": spin, "draft": draft, "buoyancy": buoyancy, "momentum": momentum, "roll": roll, "response": response}[a.mode](a)
print("FAILED: " + "; ".join(failed) if failed else "all checks passed")
sys.exit(1 if failed else 0)
