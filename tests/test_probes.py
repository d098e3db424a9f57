#!/usr/bin/env python3
"""The probes' CSVs (gauge_height.csv, gauge_pressure.csv, energy.csv): their first row against
the initial state's theory, and a run split by a restart writing exactly the rows of the run
done in one go.

  test_probes.py --dir DIR -- <mpiexec> -n 2 <sph> -options_file cases/still_water.opts ...

The case must be the still-water tank (water at rest, hydrostatic density, depth --depth, the
pressure and height gauges and -sph_energy on). The script adds -ts_max_steps, the probe
interval and -sph_output_dir.

At t = 0 (theory: water at rest in hydrostatic equilibrium):
  - every pressure gauge reads rho0 g (H - z) within 1 % of rho0 g H (the particles' densities
    are hydrostatic; the gauge interpolates them);
  - every height gauge reads H within dp/10;
  - energy.csv: kinetic energy 0, fluid mass M = sum over the layers of their count times
    rho(depth) dp^3 (the hydrostatic density [13] of docs/model.md, mass [20]), potential energy
    M g z_com, centre of mass that of the layers' masses (a little below H/2).
Restart: the run to --steps steps, and the same run stopped at half of them, checkpointed and
restarted, give identical CSVs (the rows the first part wrote after its checkpoint are
replaced, none duplicated).
"""
import argparse
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--dir", default="probes_test")
ap.add_argument("--steps", type=int, default=40)
ap.add_argument("--depth", type=float, default=0.1, help="water depth H [m]")
ap.add_argument("--dp", type=float, default=0.01, help="particle spacing [m]")
ap.add_argument("--rho0", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--c0", type=float, help="speed of sound [m/s] (default 10 sqrt(g H), sph's)")
ap.add_argument("--gamma", type=float, default=7.0)
argv = sys.argv[1:]
if "--" not in argv:
    ap.error("give the command after --")
a = ap.parse_args(argv[: argv.index("--")])
cmd = argv[argv.index("--") + 1 :]
FILES = ["gauge_height.csv", "gauge_pressure.csv", "energy.csv"]
failed = []


def check(ok, what):
    print(f"  {what}  {'ok' if ok else 'FAIL'}")
    if not ok:
        failed.append(what)


def run(extra, label):
    p = subprocess.run(cmd + extra, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        print(p.stdout)
        sys.exit(f"test_probes: the {label} run failed with status {p.returncode}")


def rows(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines[0].split(","), [[float(v) for v in l.split(",")] for l in lines[1:]]


shutil.rmtree(a.dir, ignore_errors=True)
straight, split = os.path.join(a.dir, "straight"), os.path.join(a.dir, "split")
common = ["-sph_probe_interval", "1e-5"]  # below dt: a row after every step
run(common + ["-ts_max_steps", str(a.steps), "-sph_output_dir", straight], "straight")
run(common + ["-ts_max_steps", str(a.steps // 2), "-sph_output_dir", split], "first half")
run(common + ["-ts_max_steps", str(a.steps), "-sph_output_dir", split, "-sph_restart", "latest"], "restarted")

print(f"test_probes: t = 0 against hydrostatics (H = {a.depth:g} m, dp = {a.dp:g} m)")
H, g, rho0 = a.depth, a.g, a.rho0
names, r = rows(os.path.join(straight, "gauge_pressure.csv"))
for n, p in zip(names[2:], r[0][2:]):
    z = float(n.split("_")[3])
    ex = rho0 * g * (H - z)
    check(abs(p - ex) <= 0.01 * rho0 * g * H, f"{n}: p = {p:.3f} Pa, rho0 g (H - z) = {ex:.3f} Pa, difference {(p - ex) / (rho0 * g * H) * 100:+.3f} % of rho0 g H (at most 1 %)")
names, r = rows(os.path.join(straight, "gauge_height.csv"))
for n, h in zip(names[2:], r[0][2:]):
    check(abs(h - H) <= 0.1 * a.dp, f"{n}: surface at {h:.6f} m, H = {H:g} m, difference {(h - H) / a.dp:+.4f} dp (at most 0.1 dp)")
names, r = rows(os.path.join(straight, "energy.csv"))
e = dict(zip(names, r[0]))
# The layers z = (k + 1/2) dp, k = 0 .. H/dp - 1, equally populated, density [13], mass [20].
nz = round(H / a.dp)
per_layer = e["fluid_particles"] / nz
c0 = a.c0 or 10 * (g * H) ** 0.5
B = rho0 * c0**2 / a.gamma
z = [(k + 0.5) * a.dp for k in range(nz)]
m = [per_layer * rho0 * (1 + rho0 * g * (H - zk) / B) ** (1 / a.gamma) * a.dp**3 for zk in z]
M, zc = sum(m), sum(mk * zk for mk, zk in zip(m, z)) / sum(m)
check(e["kinetic"] == 0, f"kinetic energy {e['kinetic']:g} J (at rest: 0)")
# (the CSV holds 10 significant digits)
check(abs(e["fluid_mass"] - M) <= 1e-9 * M, f"fluid mass {e['fluid_mass']:.12g} kg, the layers' hydrostatic masses {M:.12g} kg ({int(e['fluid_particles'])} rho0 dp^3 = {e['fluid_particles'] * rho0 * a.dp**3:.12g} kg)")
check(abs(e["potential"] - M * g * e["com_z"]) <= 1e-9 * abs(e["potential"]), f"potential energy {e['potential']:.10g} J, M g z_com = {M * g * e['com_z']:.10g} J")
check(abs(e["com_z"] - zc) <= 1e-9 * H, f"centre of mass z = {e['com_z']:.12g} m, the layers' {zc:.12g} m (H/2 = {0.5 * H:g} m)")

print(f"test_probes: {a.steps} steps straight against {a.steps // 2} + {a.steps - a.steps // 2} with a restart")
for f in FILES:
    fa, fb = open(os.path.join(straight, f)).read(), open(os.path.join(split, f)).read()
    n = len(fb.splitlines()) - 1
    check(fa == fb, f"{f} identical ({n} rows, {a.steps + 1} expected)")
    check(n == a.steps + 1, f"{f}: one row per step and t = 0 ({n})")

print("test_probes: " + ("ok" if not failed else f"{len(failed)} FAILED"))
sys.exit(1 if failed else 0)
