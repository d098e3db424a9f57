#!/usr/bin/env python3
"""Dam-break sweeps: the surge front against the artificial viscosity alpha and against the
smoothing length h/dp, with the cost of each run.

  tools/dambreak_sweep.py                          # alpha 0.05,0.1,0.2 and h/dp 1.0,1.2,1.5 at CI size
  tools/dambreak_sweep.py --case cases/dam_break.opts --np 2 --out output/sweep --plot docs/img/dambreak_sweep.png
  tools/dambreak_sweep.py --alphas 0.05,0.1 --hfacs ''   # only an alpha sweep

Each run is `mpiexec -n NP build/sph -options_file CASE -sph_alpha A` (or `-sph_hfac F`, the
other parameter at the case's value) into OUT/alpha_A or OUT/hfac_F, without snapshots. For
each run the table gives the wall time, the steps, the particle-steps per second, the front
Z = x/a at T = t sqrt(2g/a) = --T, and the RMS of Z against Martin & Moyce (1952, Table 2) and
Koshizuka & Oka (1996) over 0.8 <= T <= 3 (tools/front_compare.py). The alpha sweep's fronts
at --T must fall as alpha grows (more viscosity, a slower surge): the exit status is 1 if not.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True
try:
    import numpy as np  # noqa: F401  (front_compare needs it)
except ImportError:
    _alt = "/usr/bin/python3"
    if os.environ.get("SPH_SWEEP_REEXEC") != "1" and os.path.exists(_alt):
        os.environ["SPH_SWEEP_REEXEC"] = "1"
        os.execv(_alt, [_alt, os.path.abspath(__file__)] + sys.argv[1:])
    sys.exit("dambreak_sweep.py needs numpy")
import front_compare  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--case", default=os.path.join(ROOT, "cases", "dam_break_ci.opts"))
ap.add_argument("--sph", default=os.path.join(ROOT, "build", "sph"))
ap.add_argument("--mpiexec", default="mpiexec")
ap.add_argument("--np", type=int, default=2)
ap.add_argument("--alphas", default="0.05,0.1,0.2")
ap.add_argument("--hfacs", default="1.0,1.2,1.5")
ap.add_argument("--a", type=float, default=0.05715, help="column width [m] (default the case's, 0.05715)")
ap.add_argument("--T", type=float, default=2.5, help="T at which the fronts are compared (default 2.5)")
ap.add_argument("--out", default=os.path.join(ROOT, "output", "dambreak_sweep"))
ap.add_argument("--plot", help="PNG of the fronts of both sweeps")
ap.add_argument("--reuse", action="store_true", help="do not run again where OUT/<run>/front.csv exists")
ap.add_argument("extra", nargs="*", help="more sph options, after --")
a = ap.parse_args()
g = 9.81
env = dict(os.environ)
env.setdefault("OMP_NUM_THREADS", "1")
if os.geteuid() == 0:
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
env["OMPI_MCA_rmaps_base_oversubscribe"] = "1"


def run(name, opts):
    d = os.path.join(a.out, name)
    log = os.path.join(d, "sph.log")
    if not (a.reuse and os.path.exists(os.path.join(d, "front.csv")) and os.path.exists(log)):
        os.makedirs(d, exist_ok=True)
        cmd = [a.mpiexec, "-n", str(a.np), a.sph, "-options_file", a.case, "-sph_output_interval", "-1",
               "-sph_checkpoint_final", "false", "-sph_monitor", "0", "-sph_output_dir", d] + opts + a.extra
        print("running:", " ".join(cmd), flush=True)
        w0 = time.time()
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        wall = time.time() - w0
        with open(log, "w") as f:
            f.write(p.stdout + f"\nwall {wall:.2f}\n")
        if p.returncode != 0:
            print(p.stdout)
            sys.exit(f"{name}: sph failed with status {p.returncode}")
    text = open(log).read()
    m = re.search(r"done: (\d+) steps .* in ([0-9.]+) s wall, (\d+) particles, .* ([0-9.e+]+) particle-steps/s", text)
    steps, wall, npart, rate = (int(m.group(1)), float(m.group(2)), int(m.group(3)), float(m.group(4))) if m else (0, float("nan"), 0, float("nan"))
    t, x = front_compare.load_sim(os.path.join(d, "front.csv"))
    T, Z = t * math.sqrt(2 * g / a.a), x / a.a
    rms = {}
    for key in ("mm_table2", "ko"):
        te, ze = front_compare.dataset_tz(key, front_compare.DEFAULT_DATA, g)
        rms[key] = front_compare.compare(T, Z, te, ze, 0.8, 3.0).get("rms", float("nan"))
    return dict(name=name, dir=d, steps=steps, wall=wall, particles=npart, rate=rate, T=T, Z=Z,
                z=float(np.interp(a.T, T, Z)), rms=rms)


sweeps = []
if a.alphas:
    sweeps.append(("alpha", "-sph_alpha", [float(v) for v in a.alphas.split(",")]))
if a.hfacs:
    sweeps.append(("h/dp", "-sph_hfac", [float(v) for v in a.hfacs.split(",")]))
results = {}
for label, opt, values in sweeps:
    results[label] = [(v, run(f"{opt[5:]}_{v:g}", [opt, repr(v)])) for v in values]

status = 0
print(f"\ncase {a.case}, {a.np} ranks; front Z = x/a at T = {a.T:g}; RMS of Z over 0.8 <= T <= 3")
print(f"{'sweep':<6} {'value':>6} {'particles':>9} {'steps':>6} {'wall [s]':>9} {'p-steps/s':>10} {'Z(T)':>7} {'RMS MM':>7} {'RMS KO':>7}")
for label, rows in results.items():
    for v, r in rows:
        print(f"{label:<6} {v:>6g} {r['particles']:>9d} {r['steps']:>6d} {r['wall']:>9.1f} {r['rate']:>10.3g} {r['z']:>7.4f} {r['rms']['mm_table2']:>7.4f} {r['rms']['ko']:>7.4f}")
if "alpha" in results:
    zs = [r["z"] for _, r in sorted(results["alpha"])]
    mono = all(z1 > z2 for z1, z2 in zip(zs, zs[1:]))
    print(f"alpha sweep: front at T = {a.T:g} falls as alpha grows: {' > '.join(f'{z:.4f}' for z in zs)}  {'ok' if mono else 'FAIL'}")
    status = 0 if mono else 1

if a.plot:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(results), figsize=(5.2 * len(results), 4.0), squeeze=False)
    for ax, (label, rows) in zip(axes[0], results.items()):
        for v, r in rows:
            ax.plot(r["T"], r["Z"], label=f"{label} = {v:g}: {r['wall']:.0f} s, {r['steps']} steps")
        for key, mk in (("mm_table2", "o"), ("ko", "s")):
            te, ze = front_compare.dataset_tz(key, front_compare.DEFAULT_DATA, g)
            ax.plot(te, ze, mk, color="k", mfc="none", ms=4, label=front_compare.DATASETS[key][1])
        ax.axvline(a.T, color="0.6", ls=":")
        ax.set_xlim(0, max(r["T"][-1] for _, r in rows) * 1.02)
        ax.set_ylim(1, max(r["Z"].max() for _, r in rows) * 1.05)
        ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
        ax.set_ylabel(r"$Z = x_{front}/a$")
        ax.set_title(f"dam break: front against {label} ({a.np} ranks)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
    fig.savefig(a.plot, dpi=80)
    print(f"plot: {a.plot}")
sys.exit(status)
