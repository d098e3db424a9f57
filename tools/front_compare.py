#!/usr/bin/env python3
"""Compare a simulated dam-break surge front with the n^2 = 2 experiments.

The solver writes a CSV with the header ``step,time,front`` (time in s, front
in m measured from the wall the column rests against). For a column of width
a and height 2a the nondimensional variables are

    T = t * sqrt(2 g / a),    Z = front / a.

For every dataset the experimental points with tmin <= T <= tmax are taken,
the simulated Z is interpolated linearly at those T, and the RMS and maximum
of |Z_sim - Z_exp| are reported.

Exit status: 0 on success, 1 if --max-rms was given and no dataset named by
--against is within it, 2 on an error (unreadable input, a dataset that the
simulation does not cover, ...).
"""

import argparse
import json
import math
import os
import re
import sys
import tempfile
from pathlib import Path

try:
    import numpy as np
except ImportError:  # pragma: no cover - depends on the machine
    # A Python from pyenv or a virtualenv may shadow the Debian interpreter
    # that has python3-numpy; fall back to it once.
    _alt = "/usr/bin/python3"
    if (os.environ.get("FRONT_COMPARE_REEXEC") != "1" and os.path.exists(_alt)
            and os.path.realpath(sys.executable) != os.path.realpath(_alt)):
        os.environ["FRONT_COMPARE_REEXEC"] = "1"
        os.execv(_alt, [_alt, os.path.abspath(__file__)] + sys.argv[1:])
    sys.exit("front_compare.py needs numpy (Debian/Ubuntu: tools/install-deps, "
             "or apt-get install python3-numpy)")

DEFAULT_DATA = Path(__file__).resolve().parents[1] / "tests" / "data"

# key -> (file name, label, units). units "TZ": columns are already T, Z.
# units "si_1m": columns are t [s] and x [m] for a column 1 m wide, 2 m high.
DATASETS = {
    "mm_table2": ("ocellaris_mm_table2_front_n2_2.txt",
                  "Martin & Moyce 1952, Table 2", "TZ"),
    "mm_fig3_2.25in": ("pysph_mm_n2_2_a2.25in_fig3.txt",
                       "Martin & Moyce 1952, Fig. 3, a = 2.25 in", "TZ"),
    "mm_fig3_1.125in": ("pysph_mm_n2_2_a1.125in_fig3.txt",
                        "Martin & Moyce 1952, Fig. 3, a = 1.125 in", "TZ"),
    "ko": ("pysph_koshizuka_oka1996.txt",
           "Koshizuka & Oka 1996 (PySPH table)", "TZ"),
    "ko_dsph": ("dualsphysics_EXP_X-DamTipPosition_KoshizukaOka1996.txt",
                "Koshizuka & Oka 1996 (DualSPHysics table, 1 m column)", "si_1m"),
}

_SPLIT = re.compile(r"[,;\s]+")


class InputError(Exception):
    """A file that cannot be used."""


def _floats(tokens):
    try:
        vals = [float(tok) for tok in tokens]
    except ValueError:
        return None
    return vals


def load_table(path):
    """Read the first two numeric columns of a whitespace/comma separated file.

    Empty lines, lines starting with '#' and lines that are not all numbers
    (headers, citations) are skipped. Returns two float arrays.
    """
    xs, ys = [], []
    with open(path, "r", encoding="utf-8", errors="replace") as fh:
        for line in fh:
            line = line.strip().lstrip("\ufeff")
            if not line or line.startswith("#"):
                continue
            vals = _floats([t for t in _SPLIT.split(line) if t])
            if vals is None or len(vals) < 2:
                continue
            if not (math.isfinite(vals[0]) and math.isfinite(vals[1])):
                continue
            xs.append(vals[0])
            ys.append(vals[1])
    if not xs:
        raise InputError(f"{path}: no numeric rows")
    return np.array(xs), np.array(ys)


def load_sim(path):
    """Read the solver's front CSV; returns (time, front) sorted by time.

    The columns are found by name from the header (step,time,front); without a
    header the second and third columns are used. Repeated times (a restarted
    run) keep the last value.
    """
    it, ifr = 1, 2
    rows = []
    with open(path, "r", encoding="utf-8", errors="replace") as fh:
        for line in fh:
            line = line.strip().lstrip("\ufeff")
            if not line or line.startswith("#"):
                continue
            tokens = [t for t in _SPLIT.split(line) if t]
            vals = _floats(tokens)
            if vals is None:
                names = [t.lower() for t in tokens]
                if "time" in names and "front" in names:
                    it, ifr = names.index("time"), names.index("front")
                continue
            if len(vals) <= max(it, ifr):
                continue
            t, x = vals[it], vals[ifr]
            if math.isfinite(t) and math.isfinite(x):
                rows.append((t, x))
    if len(rows) < 2:
        raise InputError(f"{path}: fewer than two numeric rows with time and front")
    last = {}
    for t, x in rows:
        last[t] = x
    t = np.array(sorted(last))
    return t, np.array([last[k] for k in t])


def dataset_tz(key, data_dir, g):
    fname, _, units = DATASETS[key]
    c1, c2 = load_table(Path(data_dir) / fname)
    if units == "si_1m":
        a_exp = 1.0
        return c1 * math.sqrt(2.0 * g / a_exp), c2 / a_exp
    return c1, c2


def compare(t_sim, z_sim, t_exp, z_exp, tmin, tmax):
    """Returns a dict with n, rms, max_abs_dz, or error."""
    sel = (t_exp >= tmin) & (t_exp <= tmax)
    te, ze = t_exp[sel], z_exp[sel]
    if te.size == 0:
        return {"error": f"no experimental points with {tmin:g} <= T <= {tmax:g}"}
    lo, hi = te.min(), te.max()
    tol = 1e-9 * max(1.0, abs(hi))
    if t_sim[0] > lo + tol or t_sim[-1] < hi - tol:
        return {"error": (f"simulation covers T in [{t_sim[0]:.3f}, {t_sim[-1]:.3f}], "
                          f"the points need [{lo:.3f}, {hi:.3f}]")}
    dz = np.interp(te, t_sim, z_sim) - ze
    return {"n": int(te.size), "rms": float(np.sqrt(np.mean(dz * dz))),
            "max_abs_dz": float(np.max(np.abs(dz))),
            "t_range": [float(lo), float(hi)]}


def make_plot(path, t_sim, z_sim, curves, results, tmin, tmax, a):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("warning: matplotlib is not available; --plot skipped", file=sys.stderr)
        return False
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    ax.axvspan(tmin, tmax, color="0.92", zorder=0, label=f"window {tmin:g} ≤ T ≤ {tmax:g}")
    ax.plot(t_sim, z_sim, "k-", lw=2, label=f"simulation (a = {a:g} m)")
    markers = "osD^vP"
    tmax_plot = max(tmax, float(t_sim[-1])) * 1.05
    zmax_plot = float(np.max(z_sim[t_sim <= tmax_plot]))
    for i, (key, (te, ze)) in enumerate(curves.items()):
        res = results[key]
        if "error" in res:
            lab = f"{key}: {DATASETS[key][1]} (error)"
        else:
            lab = f"{key}: {DATASETS[key][1]}, RMS {res['rms']:.3f}"
        ax.plot(te, ze, markers[i % len(markers)], ms=5, mfc="none", label=lab)
        vis = te <= tmax_plot
        if np.any(vis):
            zmax_plot = max(zmax_plot, float(np.max(ze[vis])))
    ax.set_xlim(0.0, tmax_plot)
    ax.set_ylim(0.0, zmax_plot * 1.05 + 0.1)
    ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_\mathrm{front}/a$")
    ax.set_title("Dam break, n² = 2: surge front")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def parse_args(argv):
    keys = ", ".join(DATASETS)
    p = argparse.ArgumentParser(
        description=(
            "Compare a simulated dam-break surge front (CSV 'step,time,front', time in s, "
            "front in m from the wall) with the n^2 = 2 experiments, using "
            "T = t*sqrt(2g/a) and Z = front/a."),
        epilog=(
            f"Dataset keys: {keys}. The n^2 = 1 TrixiParticles set and the Martin & Moyce "
            "residual-height table (Table 6) in the data folder are not used in this "
            "comparison. ko_dsph is tabulated in s and m for a column 1 m wide, so it is "
            "converted with a = 1 m. The simulation must span the experimental points "
            "inside the window. Exit status: 0 ok, 1 --max-rms not met, 2 error."))
    p.add_argument("csv", nargs="?", help="front CSV written by the solver")
    p.add_argument("--a", type=float, help="column width a in m (required)")
    p.add_argument("--g", type=float, default=9.81, help="gravity in m/s^2 (default 9.81)")
    p.add_argument("--data", type=Path, default=DEFAULT_DATA,
                   help=f"folder with the reference data (default {DEFAULT_DATA})")
    p.add_argument("--tmin", type=float, default=0.8, help="window start in T (default 0.8)")
    p.add_argument("--tmax", type=float, default=3.0, help="window end in T (default 3.0)")
    p.add_argument("--plot", metavar="OUT.png", help="draw Z against T to this image")
    p.add_argument("--max-rms", type=float, metavar="X",
                   help="exit 1 unless the RMS against at least one --against dataset is <= X")
    p.add_argument("--against", metavar="NAME[,NAME]",
                   help="dataset keys for --max-rms (default: all)")
    p.add_argument("--json", metavar="OUT.json", help="write the results as JSON")
    p.add_argument("--reference", metavar="REF.csv",
                   help="another run's front CSV (e.g. the 3D slab for a 2D run): the RMS of "
                        "Z - Z_ref on 45 times across the window is reported")
    p.add_argument("--max-diff", type=float, metavar="X",
                   help="with --reference: fail (exit 1) if that RMS exceeds X")
    p.add_argument("--self-test", action="store_true",
                   help="check the comparison on synthetic fronts and exit")
    args = p.parse_args(argv)
    if args.self_test:
        return args
    if args.csv is None:
        p.error("the csv argument is required")
    if args.a is None:
        p.error("--a is required")
    if not args.a > 0 or not args.g > 0:
        p.error("--a and --g must be positive")
    if not args.tmin < args.tmax:
        p.error("--tmin must be less than --tmax")
    args.against_keys = list(DATASETS)
    if args.against:
        args.against_keys = [k.strip() for k in args.against.split(",") if k.strip()]
        unknown = [k for k in args.against_keys if k not in DATASETS]
        if unknown or not args.against_keys:
            p.error(f"unknown dataset key(s) {', '.join(unknown)}; known: {keys}")
    return args


def main(argv=None, quiet=False):
    args = parse_args(argv)
    if args.self_test:
        return self_test(args.data)
    out = (lambda *a, **k: None) if quiet else print

    def err(msg):
        if not quiet:
            print(f"error: {msg}", file=sys.stderr)

    try:
        t, x = load_sim(args.csv)
    except (OSError, InputError) as exc:
        err(exc)
        return 2
    t_sim = t * math.sqrt(2.0 * args.g / args.a)
    z_sim = x / args.a

    results, curves = {}, {}
    for key in DATASETS:
        try:
            te, ze = dataset_tz(key, args.data, args.g)
        except (OSError, InputError) as exc:
            results[key] = {"error": str(exc)}
            continue
        curves[key] = (te, ze)
        results[key] = compare(t_sim, z_sim, te, ze, args.tmin, args.tmax)

    out(f"front: {args.csv}  a = {args.a:g} m  g = {args.g:g} m/s^2  "
        f"simulation T in [{t_sim[0]:.3f}, {t_sim[-1]:.3f}]  window {args.tmin:g} <= T <= {args.tmax:g}")
    out(f"{'dataset':<16} {'points':>6} {'RMS(Z)':>8} {'max|dZ|':>8}  file")
    for key, res in results.items():
        if "error" in res:
            out(f"{key:<16} {'-':>6} {'-':>8} {'-':>8}  error: {res['error']}")
        else:
            out(f"{key:<16} {res['n']:>6d} {res['rms']:>8.4f} {res['max_abs_dz']:>8.4f}  "
                f"{DATASETS[key][0]}")

    status = 0
    errors = [k for k, r in results.items() if "error" in r]
    if errors:
        err(f"no comparison for {', '.join(errors)}")
        status = 2

    check = None
    if args.max_rms is not None:
        ok = [k for k in args.against_keys
              if "rms" in results[k] and results[k]["rms"] <= args.max_rms]
        check = {"max_rms": args.max_rms, "against": args.against_keys,
                 "passed": bool(ok), "within": ok}
        if ok:
            out(f"check: RMS <= {args.max_rms:g} against {', '.join(ok)}: PASS")
        else:
            out(f"check: RMS <= {args.max_rms:g} against none of "
                f"{', '.join(args.against_keys)}: FAIL")
            if status == 0:
                status = 1

    reference = None
    if args.reference:
        try:
            tr, xr = load_sim(args.reference)
        except (OSError, InputError) as exc:
            err(exc)
            return 2
        t_ref, z_ref = tr * math.sqrt(2.0 * args.g / args.a), xr / args.a
        grid = np.linspace(args.tmin, args.tmax, 45)
        if min(t_sim[-1], t_ref[-1]) < args.tmax or max(t_sim[0], t_ref[0]) > args.tmin:
            err(f"the two runs must cover the window {args.tmin:g} <= T <= {args.tmax:g}")
            return 2
        dz = np.interp(grid, t_sim, z_sim) - np.interp(grid, t_ref, z_ref)
        rms = float(np.sqrt(np.mean(dz * dz)))
        reference = {"csv": str(args.reference), "rms": rms, "max_abs_dz": float(np.max(np.abs(dz)))}
        verdict = ""
        if args.max_diff is not None:
            reference["passed"] = rms <= args.max_diff
            verdict = f" (at most {args.max_diff:g}): {'PASS' if rms <= args.max_diff else 'FAIL'}"
            if rms > args.max_diff and status == 0:
                status = 1
        out(f"reference {args.reference}: RMS of Z - Z_ref {rms:.4f}, max {reference['max_abs_dz']:.4f}{verdict}")

    if args.plot:
        make_plot(args.plot, t_sim, z_sim, curves, results, args.tmin, args.tmax, args.a)
    if args.json:
        doc = {"csv": str(args.csv), "a": args.a, "g": args.g,
               "tmin": args.tmin, "tmax": args.tmax,
               "simulation_T_range": [float(t_sim[0]), float(t_sim[-1])],
               "datasets": {k: dict(file=DATASETS[k][0], label=DATASETS[k][1], **r)
                            for k, r in results.items()},
               "check": check, "reference": reference, "exit_status": status}
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=2)
            fh.write("\n")
    return status


def self_test(data_dir=DEFAULT_DATA):
    """Synthetic fronts equal to each dataset (RMS 0) and shifted by 0.1 (RMS 0.1)."""
    a, g = 0.05715, 9.81
    scale = math.sqrt(2.0 * g / a)
    failures, count = 0, 0

    def report(ok, what):
        nonlocal failures, count
        count += 1
        failures += 0 if ok else 1
        print(f"{'PASS' if ok else 'FAIL'}: {what}")

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)

        # Parsing: comments, headers, citation lines, commas, tabs, CRLF.
        messy = tmp / "messy.txt"
        messy.write_text("Some Author. A title, Vol 1, pp. 1-2, 1999.\r\n# comment\r\n"
                         "time\tx\r\n\r\n0.5\t1.0\r\n1.5, 2.0\r\n  2.5 ; 3.0  \r\n",
                         encoding="utf-8")
        c1, c2 = load_table(messy)
        report(c1.tolist() == [0.5, 1.5, 2.5] and c2.tolist() == [1.0, 2.0, 3.0],
               "table parser skips comments/headers, accepts tabs, commas, CRLF")
        for key in DATASETS:
            te, ze = dataset_tz(key, data_dir, g)
            report(te.size >= 5 and np.all(np.diff(te) > 0),
                   f"{key}: {te.size} rows read, T increasing")

        for key in DATASETS:
            te, ze = dataset_tz(key, data_dir, g)
            # The synthetic front passes through the dataset's own points and is
            # extended at both ends so that it covers every dataset's window.
            ts, zs = list(te), list(ze)
            if ts[0] > 0.0:
                ts.insert(0, 0.0)
                zs.insert(0, 1.0)
            ts.append(ts[-1] + 5.0)
            zs.append(zs[-1])
            for shift, expect in ((0.0, 0.0), (0.1, 0.1)):
                csv = tmp / f"{key}_{shift}.csv"
                with open(csv, "w", encoding="utf-8") as fh:
                    fh.write("step,time,front\n")
                    for i, (T, Z) in enumerate(zip(ts, zs)):
                        fh.write(f"{i},{T / scale!r},{(Z + shift) * a!r}\n")
                js = tmp / f"{key}_{shift}.json"
                rc = main([str(csv), "--a", str(a), "--g", str(g), "--json", str(js),
                           "--data", str(data_dir),
                           "--max-rms", "0.05", "--against", key], quiet=True)
                res = json.loads(js.read_text())["datasets"][key]
                ok = ("rms" in res and abs(res["rms"] - expect) < 1e-9
                      and abs(res["max_abs_dz"] - expect) < 1e-9)
                got = f"{res['rms']:.3g}" if "rms" in res else res.get("error")
                report(ok, f"{key}: front Z+{shift:g} gives RMS {got} (expected {expect:g})")
                want_rc = 0 if shift == 0.0 else 1
                report(rc == want_rc, f"{key}: Z+{shift:g} with --max-rms 0.05 exits {rc} "
                                      f"(expected {want_rc})")

        # --against several keys: passes if any one is within --max-rms.
        rc = main([str(tmp / "ko_0.0.csv"), "--a", str(a), "--max-rms", "0.05",
                   "--against", "mm_table2,ko", "--data", str(data_dir)], quiet=True)
        report(rc == 0, f"--against mm_table2,ko passes on ko's own front (exit {rc})")

        # A front that stops before the window ends must be an error (exit 2).
        te, ze = dataset_tz("mm_table2", data_dir, g)
        short = tmp / "short.csv"
        with open(short, "w", encoding="utf-8") as fh:
            fh.write("step,time,front\n")
            for i, (T, Z) in enumerate(zip(te, ze)):
                if T < 2.0:
                    fh.write(f"{i} {T / scale} {Z * a}\n")
        rc = main([str(short), "--a", str(a), "--data", str(data_dir)], quiet=True)
        report(rc == 2, f"a simulation ending at T < 2 gives exit status {rc} (expected 2)")

    print(f"self-test: {count - failures} passed, {failures} failed")
    print("self-test: " + ("PASS" if failures == 0 else "FAIL"))
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
