#!/usr/bin/env python3
"""Checkpoint/restart tests: a run split by a restart (or killed, or stopped by SIGTERM) must
end in exactly the state of the same run done in one go.

  test_restart.py equal   --np 2 --np-restart 3 [--np-straight 1] -- <mpiexec> <sph> <case options...>
  test_restart.py kill    --np 2 -- ...   (SIGKILL while writing a checkpoint, restart from latest)
  test_restart.py sigterm --np 2 -- ...   (SIGTERM: checkpoint and exit 0 within seconds)
  test_restart.py same    --np 2 --replace=OLD=NEW [--replace=...] -- ...   (no restart: the run
                          with each argument OLD replaced by the arguments NEW (split at spaces),
                          e.g. another options file, ends in exactly the state of the run as given)

The case options must make a run of -ts_max_steps N deterministic; the script adds
-ts_max_steps, -sph_output_dir and the checkpoint options.
"""
import argparse
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("mode", choices=["equal", "kill", "sigterm", "same"])
ap.add_argument("--np", type=int, default=2)
ap.add_argument("--np-restart", type=int, default=None)
ap.add_argument("--np-straight", type=int, default=None, help="ranks of the straight run (default --np)")
ap.add_argument("--steps", type=int, default=200)
ap.add_argument("--dir", default="restart_test")
ap.add_argument("--replace", action="append", default=[], metavar="OLD=NEW", help="same: the argument OLD of the case is NEW (split at spaces) in the second run; repeatable; give it as --replace=OLD=NEW, as OLD may start with '-'")
argv = sys.argv[1:]
if "--" not in argv:
    ap.error("give the command after --")
a = ap.parse_args(argv[: argv.index("--")])
cmd = argv[argv.index("--") + 1 :]
mpiexec, sph, case = cmd[0], cmd[1], cmd[2:]
failed = []


def check(ok, what):
    print(f"{what}  {'ok' if ok else 'FAIL'}", flush=True)
    if not ok:
        failed.append(what)


def run(np_, outdir, *extra, expect=0, case=case):
    args = [mpiexec, "-n", str(np_), sph, *case, "-sph_output_dir", outdir, *extra]
    print("+", " ".join(args), flush=True)
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    tail = "\n".join(p.stdout.splitlines()[-8:])
    print(tail, flush=True)
    if expect is not None and (p.returncode == 0) != (expect == 0):
        check(False, f"exit status {p.returncode} of {' '.join(extra)}")
    return p


def last_snapshot(d):
    files = sorted(glob.glob(os.path.join(d, "particles_*.h5")))
    return files


def state(path):
    with h5py.File(path, "r") as f:
        ids = f["id"][:].astype(np.int64)
        o = np.argsort(ids)
        return ids[o], {k: f[k][:][o] for k in ("position", "velocity", "density")}, float(f.attrs["time"][0] if np.ndim(f.attrs["time"]) else f.attrs["time"])


def compare(ref_dir, test_dir, label):
    ref, test = last_snapshot(ref_dir), last_snapshot(test_dir)
    check(len(ref) == len(test), f"{label}: snapshots {len(test)} = {len(ref)} of the straight run (no gaps, no duplicates)")
    if not ref or not test:
        return
    ia, sa, ta = state(ref[-1])
    ib, sb, tb = state(test[-1])
    check(np.array_equal(ia, ib), f"{label}: same particles ({len(ib)})")
    if np.array_equal(ia, ib):
        worst = max(float(np.max(np.abs(sa[k] - sb[k]))) for k in sa)
        check(worst == 0.0 and ta == tb, f"{label}: final state at t = {tb:.9g} s equal to the straight run's at t = {ta:.9g} s (max |difference| {worst:.3e}: bitwise)")
    times = lambda d: re.findall(r'Time Value="([^"]+)"', open(os.path.join(d, "particles.xdmf")).read())
    check(times(ref_dir) == times(test_dir), f"{label}: the XDMF lists the same {len(times(ref_dir))} snapshot times")
    for path in sorted(glob.glob(os.path.join(ref_dir, "*.csv"))):  # those the case writes
        csv = os.path.basename(path)
        fa, fb = open(path).read(), open(os.path.join(test_dir, csv)).read() if os.path.exists(os.path.join(test_dir, csv)) else ""
        check(fa == fb, f"{label}: {csv} identical ({len(fb.splitlines())} lines)")


base = os.path.abspath(a.dir)
shutil.rmtree(base, ignore_errors=True)
straight, split = os.path.join(base, "straight"), os.path.join(base, "split")
n, half = a.steps, a.steps // 2
run(a.np_straight or a.np, straight, "-ts_max_steps", str(n))

if a.mode == "same":
    swap = dict(r.split("=", 1) for r in a.replace)
    for old in swap:
        check(case.count(old) == 1, f"the case has the argument {old} once")
    run(a.np, split, "-ts_max_steps", str(n), case=[w for c in case for w in (swap[c].split() if c in swap else [c])])
    compare(straight, split, "; ".join(f"{new} instead of {old}" for old, new in swap.items()))
elif a.mode == "equal":
    run(a.np, split, "-ts_max_steps", str(half))
    check(os.path.exists(os.path.join(split, "checkpoint_000000.h5")), "a checkpoint at the end of the first half")
    run(a.np_restart or a.np, split, "-ts_max_steps", str(n), "-sph_restart", "latest")
    compare(straight, split, f"{a.np} ranks, restart on {a.np_restart or a.np}, against {a.np_straight or a.np} straight")
elif a.mode == "kill":
    # Checkpoints every few steps; the run dies (SIGKILL) in the middle of writing number 3.
    every = ["-sph_checkpoint_interval", "0.002", "-sph_checkpoint_keep", "2"]
    p = run(a.np, split, "-ts_max_steps", str(n), *every, "-sph_checkpoint_crash", "3", expect=1)
    tmp = glob.glob(os.path.join(split, "checkpoint_000003.h5.tmp"))
    check(bool(tmp) and not os.path.exists(os.path.join(split, "checkpoint_000003.h5")), "killed while writing checkpoint 3: only its temporary file exists")
    run(a.np, split, "-ts_max_steps", str(n), *every, "-sph_restart", "latest")
    compare(straight, split, "after SIGKILL")
else:
    args = [mpiexec, "-n", str(a.np), sph, *case, "-sph_output_dir", split, "-ts_max_steps", "1000000", "-ts_max_time", "10"]
    print("+", " ".join(args), flush=True)
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(4)
    # What a batch system does: SIGTERM to every process of the job.
    # (the sph processes, not mpiexec, whose command line is alike)
    subprocess.run(["pkill", "-TERM", "-f", f"^[^ ]*/sph .*-sph_output_dir {split}( |$)"])
    t0 = time.time()
    try:
        out, _ = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
    took = time.time() - t0
    print("\n".join(out.splitlines()[-6:]))
    check(p.returncode == 0, f"exit status {p.returncode} after SIGTERM")
    check(took < 10, f"stopped {took:.1f} s after SIGTERM")
    check("stopped at step" in out and bool(glob.glob(os.path.join(split, "checkpoint_*.h5"))), "a checkpoint was written and the stop reported")

print(f"{'FAILED: ' + '; '.join(failed) if failed else 'all checks passed'}")
sys.exit(1 if failed else 0)
