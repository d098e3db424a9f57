#!/usr/bin/env python3
"""The progress line: while a run of some 10 to 30 seconds goes on, a line every -sph_monitor seconds
with step, t / t_end, dt, particles, particle-steps/s and an estimated time to finish. Checks
that the lines come at about that interval, that steps and times grow, that the throughput agrees
with the end-of-run summary (within a factor 2) and that, past a quarter of the run, elapsed + ETA
predicts the run's wall time within 30%.

  test_progress.py -- <mpiexec> -n 1 <sph> [options]
"""
import re
import subprocess
import sys

cmd = sys.argv[sys.argv.index("--") + 1:]
p = subprocess.run(cmd + ["-sph_monitor", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
line = re.compile(r"^step (\d+)  t = (\S+) / (\S+) s \((\S+)%\)  dt = (\S+) s  (\d+) particles  (\S+) particle-steps/s  elapsed (\S+) s  ETA (\S+) s$", re.M)
rows = [tuple(float(v) for v in m.groups()) for m in line.finditer(p.stdout)]
done = re.search(r"^done: .* in ([\d.]+) s wall, .* ([\d.e+]+) particle-steps/s", p.stdout, re.M)
failed, checked = [], []


def check(ok, what):
    print(f"{what}  {'ok' if ok else 'FAIL'}")
    checked.append(what)
    if not ok:
        failed.append(what)


check(p.returncode == 0 and done is not None, f"the run finished (exit {p.returncode})")
if done:
    wall, rate = float(done[1]), float(done[2])
    check(len(rows) >= max(3, int(wall / 2) - 2), f"{len(rows)} progress lines in {wall:.1f} s at one per 2 s")
    el = [r[7] for r in rows]
    gaps = [b - a for a, b in zip(el, el[1:])]
    check(all(1.9 <= g <= 4 for g in gaps), f"lines {min(gaps, default=0):.2f} to {max(gaps, default=0):.2f} s apart")
    check(all(b[0] > a[0] and b[1] > a[1] for a, b in zip(rows, rows[1:])), "steps and times increase")
    check(all(0.5 * rate <= r[6] <= 2 * rate for r in rows), f"throughput {min(r[6] for r in rows):.3g} to {max(r[6] for r in rows):.3g}, summary {rate:.3g} particle-steps/s")
    late = [r for r in rows if r[3] >= 25]
    errs = [abs(r[7] + r[8] - wall) / wall for r in late]
    check(bool(late) and max(errs) < 0.3, f"elapsed + ETA vs the real {wall:.1f} s: worst {100 * max(errs, default=1):.0f}% over {len(late)} lines")
print(f"{len(checked) - len(failed)} passed, {len(failed)} failed")
sys.exit(1 if failed else 0)
