// mDBC's corrected interpolation (boundary.h) against exact values, for each kernel:
//  1. first-order consistency: a linear density rho = a + b.x on fluid particles of a cube of
//     fluid (an irregular lattice: sites moved by up to 0.2 dp), is reproduced at wall particles
//     below a face, an edge and a corner of the cube (ghost nodes with one-, two- and
//     three-sided supports, offsets normal and diagonal) to round-off;
//  2. the Shepard fallback: with 3 fluid particles in reach of the ghost node the 4x4 system is
//     singular and the density is sum m W / sum V W, computed here by brute force;
//  3. with no fluid particle in reach, rho0.
// Prints the largest errors; exits non-zero if one is above its tolerance.
#include "sph/boundary.h"
#include <random>
#include <vector>

struct Cloud {
  std::vector<PetscReal>  x, rho, m;
  std::vector<PetscInt>   kind;
  std::vector<PetscInt64> gid;
  void Add(const PetscReal p[3], PetscReal r, PetscReal mass, PetscInt k)
  {
    x.insert(x.end(), p, p + 3);
    rho.push_back(r);
    m.push_back(mass);
    kind.push_back(k);
    gid.push_back((PetscInt64)gid.size());
  }
};

// The cloud binned; its rho, m and kind in the cell list's order.
static PetscErrorCode Bin(const Cloud &c, const Domain *dom, CellList *cl, std::vector<PetscReal> &rho, std::vector<PetscReal> &m, std::vector<PetscInt> &kind)
{
  PetscFunctionBeginUser;
  const PetscInt n = (PetscInt)c.m.size();
  PetscCall(CellListBuild(cl, dom, n, c.x.data(), c.gid.data(), 0, NULL, NULL, 3));
  rho.resize(n);
  m.resize(n);
  kind.resize(n);
  for (PetscInt s = 0; s < n; s++) {
    rho[s]  = c.rho[cl->order[s]];
    m[s]    = c.m[cl->order[s]];
    kind[s] = c.kind[cl->order[s]];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  const PetscReal dp = 0.01, lo[3] = {-0.05, -0.05, -0.05}, hi[3] = {0.15, 0.15, 0.15};
  const PetscReal a = 1000, b[3] = {30, -20, 50}, m0 = 1000 * dp * dp * dp; // b [kg/m^4]: 0.5 kg/m^3 across a support
  PetscReal       worst_lin = 0, worst_shep = 0, worst_none = 0;
  PetscInt        bad = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  Domain dom;
  PetscCall(DomainSetFromOptions(PETSC_COMM_WORLD, &dom));
  PetscCall(DomainCreate(PETSC_COMM_WORLD, lo, hi, 3 * dp, &dom));
  for (PetscInt kt = 0; kt < 3; kt++) {
    Physics ph;
    PetscCall(PetscMemzero(&ph, sizeof(ph)));
    ph.rho0 = a;
    PetscCall(KernelSetUp(&ph.kernel, (KernelType)kt, (kt == KERNEL_QUINTIC ? 1.0 : 1.2) * dp));
    CellList cl;
    PetscCall(CellListCreate(&dom, 1, 1, &cl));
    std::vector<PetscReal> rho, m;
    std::vector<PetscInt>  kind;

    // 1. Fluid in [0, 8 dp]^3, sites moved at random; walls below it are not fluid and must not count.
    Cloud                                  c;
    std::mt19937_64                        gen(42 + kt);
    std::uniform_real_distribution<double> U(-0.2, 0.2);
    for (PetscInt k = -3; k < 8; k++)
      for (PetscInt j = -3; j < 8; j++)
        for (PetscInt i = -3; i < 8; i++) {
          PetscReal      p[3]  = {(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp};
          const PetscBool fluid = (PetscBool)(i >= 0 && j >= 0 && k >= 0);
          if (fluid)
            for (PetscInt d = 0; d < 3; d++) p[d] += U(gen) * dp;
          c.Add(p, fluid ? a + b[0] * p[0] + b[1] * p[1] + b[2] * p[2] : 2 * a, m0, fluid ? KIND_FLUID : KIND_WALL);
        }
    PetscCall(Bin(c, &dom, &cl, rho, m, kind));
    // Walls under the middle of the bottom face, under an edge, at the corner, 1 and 2 layers deep.
    const PetscReal walls[][3] = {{4.5, 4.5, -0.5}, {4.5, 4.5, -1.5}, {-0.5, 4.5, -0.5}, {-1.5, 4.5, -0.5}, {-0.5, -0.5, -0.5}, {-1.5, -0.5, -1.5}};
    for (const auto &w : walls) {
      PetscReal xb[3], off[3], rb;
      for (PetscInt d = 0; d < 3; d++) {
        xb[d]  = w[d] * dp;
        off[d] = w[d] < 0 ? -2 * xb[d] : 0; // the mirror image across the cube's faces
      }
      const BoundaryFit fit = BoundaryExtrapolate(&ph, &cl, &dom, rho.data(), m.data(), kind.data(), xb, off, &rb);
      const PetscReal   err = std::fabs(rb - (a + b[0] * xb[0] + b[1] * xb[1] + b[2] * xb[2])) / a;
      worst_lin             = PetscMax(worst_lin, err);
      if (fit != BOUNDARY_FIT_LINEAR || err > 1e-12) {
        bad++;
        PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s: wall at (%g, %g, %g) dp: fit %d, relative error %.3e\n", KernelTypes[kt], (double)w[0], (double)w[1], (double)w[2], (int)fit, (double)err));
      }
    }

    // 2. Three fluid particles near the ghost node: Shepard, against the sums by hand.
    Cloud           c3;
    const PetscReal xb[3] = {0.05, 0.05, -0.5 * dp}, off[3] = {0, 0, dp}, xg[3] = {0.05, 0.05, 0.5 * dp};
    const PetscReal f3[3][3] = {{0.05, 0.05, 0.5 * dp}, {0.05 + dp, 0.05, 0.5 * dp}, {0.05, 0.05 + dp, 1.5 * dp}}, r3[3] = {1001, 1003, 998};
    PetscReal       sm = 0, sv = 0;
    for (PetscInt q = 0; q < 3; q++) {
      c3.Add(f3[q], r3[q], m0, KIND_FLUID);
      const PetscReal r = std::sqrt(PetscSqr(xg[0] - f3[q][0]) + PetscSqr(xg[1] - f3[q][1]) + PetscSqr(xg[2] - f3[q][2])), W = KernelW(&ph.kernel, r);
      sm += m0 * W;
      sv += m0 / r3[q] * W;
    }
    PetscCall(Bin(c3, &dom, &cl, rho, m, kind));
    PetscReal         rs;
    const BoundaryFit fs  = BoundaryExtrapolate(&ph, &cl, &dom, rho.data(), m.data(), kind.data(), xb, off, &rs);
    const PetscReal   es  = std::fabs(rs - sm / sv) / a;
    worst_shep            = PetscMax(worst_shep, es);
    if (fs != BOUNDARY_FIT_SHEPARD || es > 1e-14) {
      bad++;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s: 3 neighbours: fit %d, density %.12g, Shepard %.12g\n", KernelTypes[kt], (int)fs, (double)rs, (double)(sm / sv)));
    }

    // 3. The only fluid particle beyond the support: rho0.
    Cloud           c0;
    const PetscReal far[3] = {0.05, 0.05, 0.5 * dp + 1.01 * ph.kernel.support};
    c0.Add(far, 1005, m0, KIND_FLUID);
    PetscCall(Bin(c0, &dom, &cl, rho, m, kind));
    PetscReal         rn;
    const BoundaryFit fn = BoundaryExtrapolate(&ph, &cl, &dom, rho.data(), m.data(), kind.data(), xb, off, &rn);
    worst_none           = PetscMax(worst_none, std::fabs(rn - a));
    if (fn != BOUNDARY_FIT_NONE || rn != a) {
      bad++;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s: no fluid in reach: fit %d, density %g\n", KernelTypes[kt], (int)fn, (double)rn));
    }
    PetscCall(CellListDestroy(&cl));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "linear density at face, edge and corner walls: largest relative error %.3e (at most 1e-12); Shepard fallback: %.3e (at most 1e-14); no fluid: |rho - rho0| = %g; %s\n", (double)worst_lin, (double)worst_shep, (double)worst_none, bad ? "FAIL" : "ok"));
  PetscCall(DomainDestroy(&dom));
  PetscCall(PetscFinalize());
  return bad ? 1 : 0;
}
