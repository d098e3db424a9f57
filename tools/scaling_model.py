#!/usr/bin/env python3
"""The scaling model of docs/performance.md: ghosts, halo bytes and messages per rank and step,
and the time per step they add to the computation, for N particles on P ranks.

  tools/scaling_model.py                                # the 1e9 particles on 1e4 cores prediction
  tools/scaling_model.py --particles 1e6 --ranks 2 --layout slabs
  tools/scaling_model.py --particles 1e9 --ranks 1250 --threads 8

Model (particles on a lattice of spacing dp, so n particles fill a volume n dp^3):
  box of a rank: a cube of side s = n^(1/3) dp (boxes) or a slab of the domain's cross-section
  ghosts G = particles within the halo width w = kernel support + skin of the box's inner faces
         = (s + 2w)^3 - s^3 (in dp^3) for an inner cube, 2 A w for an inner slab of section A
  per RHS evaluation: one message per neighbouring rank (2 for slabs, 26 for an inner cube),
         56 bytes per ghost (x, v, rho)
  per step: RHS evaluations (1 for sphverlet, 2 for RK2), 2 allreductions (time step, checks),
         and 1/k of a rebuild (migration and halo build, every k steps)
  time: compute (n t_p + G t_g) / threads per evaluation; halo m alpha + 56 G / (beta threads);
        reductions 2 log2(P) alpha; rebuild (not threaded) c n t_p / k
The defaults are the numbers measured on the development machine (docs/performance.md) and
typical ones for a cluster's network (alpha, beta: latency and bandwidth per rank).
"""
import argparse
import math

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--particles", type=float, default=1e9)
ap.add_argument("--ranks", type=int, default=10000)
ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per rank (cores = ranks x threads)")
ap.add_argument("--layout", choices=["boxes", "slabs"], default="boxes")
ap.add_argument("--section", type=float, default=None, help="slabs: the cross-section in dp^2 (default: a cube domain's)")
ap.add_argument("--hdp", type=float, default=3 ** 0.5, help="h / dp (sqrt(3): the obstacle case)")
ap.add_argument("--skin", type=float, default=0.4, help="-sph_skin, in units of h")
ap.add_argument("--support", type=float, default=2.0, help="kernel support in units of h (cubic spline: 2)")
ap.add_argument("--tp", type=float, default=2.6e-6, help="CPU seconds per particle and RHS evaluation on one core")
ap.add_argument("--tg", type=float, default=0.1e-6, help="CPU seconds per ghost and RHS evaluation (cell list, gather)")
ap.add_argument("--rhs", type=float, default=1, help="RHS evaluations per step")
ap.add_argument("--alpha", type=float, default=2e-6, help="message latency [s]")
ap.add_argument("--beta", type=float, default=0.5e9, help="halo bandwidth per core [bytes/s] (a rank of t threads gets t times this)")
ap.add_argument("--rebuild-every", type=float, default=15, help="steps between rebuilds (measured: 16 in the CI dam break, 33 early in the finer one)")
ap.add_argument("--rebuild-cost", type=float, default=0.5, help="a rebuild, in units of one RHS evaluation (measured: 0.5)")
a = ap.parse_args()

n = a.particles / a.ranks
w = (a.support + a.skin) * a.hdp  # halo width in dp
if a.layout == "boxes":
    s = n ** (1 / 3)
    ghosts = (s + 2 * w) ** 3 - s ** 3
    msgs = 26
    shape = f"cube of {s:.1f} dp"
else:
    section = a.section if a.section else a.particles ** (2 / 3)
    ghosts = 2 * section * w
    msgs = 2
    shape = f"slab {n / section:.2f} dp thick"
cores = a.ranks * a.threads
compute = a.rhs * (n * a.tp + ghosts * a.tg) / a.threads
halo = a.rhs * (msgs * a.alpha + 56 * ghosts / (a.beta * a.threads))
reduce = 2 * math.log2(max(a.ranks, 2)) * a.alpha
rebuild = a.rebuild_cost * n * a.tp / a.rebuild_every  # not threaded (the sort, the migration)
# The same work on one core, per core: the RHS and the rebuilds of these particles, no ghosts,
# no messages, the rebuild spread over the threads.
serial = (a.rhs + a.rebuild_cost / a.rebuild_every) * n * a.tp / a.threads
step = compute + halo + reduce + rebuild
print(f"{a.particles:.3g} particles on {a.ranks} ranks x {a.threads} threads = {cores} cores, {a.layout}: {n:.3g} particles per rank ({shape})")
print(f"halo width {w:.2f} dp: {ghosts:.3g} ghosts per rank ({100 * ghosts / n:.0f} % of its particles), {msgs} messages and {56 * ghosts / 1e6:.2f} MB per RHS evaluation")
print(f"time per step: compute {1e3 * compute:.1f} ms (of which ghosts {1e3 * a.rhs * ghosts * a.tg / a.threads:.2f}), halo {1e3 * halo:.2f} ms, reductions {1e3 * reduce:.3f} ms, rebuilds {1e3 * rebuild:.1f} ms")
print(f"parallel efficiency (before load imbalance) {100 * serial / step:.0f} %, {a.particles / step:.3g} particle-steps/s in all, {a.particles / step / cores:.3g} per core")
