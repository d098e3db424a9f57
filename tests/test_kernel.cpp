// Kernels (cubic spline, Wendland C2, quintic spline), in 3D and 2D: normalisation on a lattice
// and in the continuum, the gradient against finite differences, compact support, W >= 0.
#include "sph/kernel.h"

static PetscInt fails = 0;

static PetscErrorCode Report(PetscBool ok, const char *what)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  %-80s %s\n", what, ok ? "ok" : "FAIL"));
  fails += !ok;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Sum of W(|x_lattice - o|) dp^d over a cubic lattice of spacing dp (2D: square, in the x-z plane).
static PetscReal LatticeSum(const Kernel *k, PetscReal dp, const PetscReal o[3])
{
  const PetscInt n = (PetscInt)std::ceil(k->support / dp) + 1, ny = k->dim == 3 ? n : 0;
  PetscReal      sum = 0;
  for (PetscInt i = -n; i <= n; i++)
    for (PetscInt j = -ny; j <= ny; j++)
      for (PetscInt l = -n; l <= n; l++) {
        const PetscReal x = i * dp - o[0], y = j * dp - o[1], z = l * dp - o[2];
        sum += KernelW(k, std::sqrt(x * x + y * y + z * z));
      }
  return sum * std::pow(dp, k->dim);
}

// hdp_work: the h/dp the kernel is meant to be used at; hdp_1pc: from this h/dp on the lattice
// sums must be within 1%; below it, at h = 1.2 dp, within tol_1_2.
static PetscErrorCode TestKernel(KernelType type, PetscInt dim, PetscReal hdp_work, PetscReal hdp_1pc, PetscReal tol_1_2)
{
  const PetscReal dp = 0.01;
  Kernel          k;
  char            msg[256];

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s in %" PetscInt_FMT "D:\n", KernelTypes[type], dim));
  // Lattice sums of W dp^d around a site and around a point off the lattice, for several h/dp.
  const PetscReal offsets[2][3] = {{0, 0, 0}, {0.31 * dp, dim == 3 ? 0.17 * dp : 0, 0.73 * dp}};
  const PetscReal hdps[]        = {1.0, 1.2, 1.5, 2.0};
  for (PetscReal hdp : hdps) {
    PetscCall(KernelSetUp(&k, type, hdp * dp, dim));
    for (const auto &o : offsets) {
      const PetscReal sum = LatticeSum(&k, dp, o);
      const PetscReal tol = hdp >= hdp_1pc ? 0.01 : (hdp == 1.2 ? tol_1_2 : -1);
      PetscCall(PetscSNPrintf(msg, sizeof(msg), "lattice sum of W dp^d, h = %.1f dp, at offset (%.2f, %.2f, %.2f) dp: %.6f (%+.3f%%)%s", (double)hdp, (double)(o[0] / dp), (double)(o[1] / dp), (double)(o[2] / dp), (double)sum, (double)(100 * (sum - 1)), tol > 0 ? "" : " [not checked]"));
      if (tol > 0) PetscCall(Report((PetscBool)(std::fabs(sum - 1) < tol), msg));
      else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  %s\n", msg));
    }
  }
  PetscCall(KernelSetUp(&k, type, hdp_work * dp, dim));
  const PetscReal h = k.h;
  // Continuum: 4 pi int_0^support W r^2 dr = 1 (2D: 2 pi int W r dr) (Simpson, 2400 intervals:
  // the polynomial pieces of all three kernels start and end on nodes).
  {
    const PetscInt  n = 2400;
    const PetscReal a = k.support / n;
    PetscReal       s = 0;
    for (PetscInt i = 0; i <= n; i++) {
      const PetscReal r = i * a, wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      s += wgt * KernelW(&k, r) * (dim == 3 ? r * r : r);
    }
    s *= (dim == 3 ? 4 : 2) * PETSC_PI * a / 3;
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "integral of W over space (h = %.1f dp): 1 %+.3e", (double)hdp_work, (double)(s - 1)));
    PetscCall(Report((PetscBool)(std::fabs(s - 1) < 1e-10), msg));
  }
  // Gradient: dW/dr = F(r) r against central differences of W, relative to max |dW/dr|; and
  // grad W(x) = F(|x|) x against central differences of W(|x|) along each axis at points in 3D.
  {
    PetscReal maxerr = 0, maxd = 0, maxerr3 = 0, maxg3 = 0;
    for (PetscInt i = 1; i < 401; i++) {
      const PetscReal r = i * k.support / 401, e = 1e-5 * h;
      const PetscReal fd = (KernelW(&k, r + e) - KernelW(&k, r - e)) / (2 * e);
      const PetscReal an = KernelF(&k, r) * r;
      maxerr             = PetscMax(maxerr, std::fabs(fd - an));
      maxd               = PetscMax(maxd, std::fabs(an));
      const PetscReal x[3] = {0.3 * r, dim == 3 ? -0.5 * r : 0, std::sqrt(dim == 3 ? 1 - 0.34 : 1 - 0.09) * r};
      for (PetscInt d = 0; d < 3; d++) {
        PetscReal xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
        xp[d] += e;
        xm[d] -= e;
        const PetscReal g = (KernelW(&k, std::sqrt(xp[0] * xp[0] + xp[1] * xp[1] + xp[2] * xp[2])) - KernelW(&k, std::sqrt(xm[0] * xm[0] + xm[1] * xm[1] + xm[2] * xm[2]))) / (2 * e);
        maxerr3 = PetscMax(maxerr3, std::fabs(g - KernelF(&k, r) * x[d]));
        maxg3   = PetscMax(maxg3, std::fabs(KernelF(&k, r) * x[d]));
      }
    }
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "dW/dr against finite differences: max error / max |dW/dr| = %.2e", (double)(maxerr / maxd)));
    PetscCall(Report((PetscBool)(maxerr / maxd < 1e-6), msg));
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "grad W = F(r) x against finite differences in space: max error / max |grad W| = %.2e", (double)(maxerr3 / maxg3)));
    PetscCall(Report((PetscBool)(maxerr3 / maxg3 < 1e-6), msg));
    // F near r = 0: finite, negative and continuous (the quintic's F is a polynomial there).
    const PetscReal F0 = KernelF(&k, 0), F1 = KernelF(&k, 1e-6 * h);
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "F(0) = (dW/dr)/r at r = 0 finite and negative: F(0) h^5 = %.6f, |F(1e-6 h)/F(0) - 1| = %.1e", (double)(F0 * h * h * h * h * h), (double)std::fabs(F1 / F0 - 1)));
    PetscCall(Report((PetscBool)(std::isfinite(F0) && F0 < 0 && std::fabs(F1 / F0 - 1) < 1e-5), msg));
  }
  // Compact support, W >= 0 and non-increasing, F <= 0.
  {
    PetscBool       ok   = PETSC_TRUE;
    const PetscInt  n    = 20000;
    PetscReal       prev = PETSC_MAX_REAL;
    for (PetscInt i = 0; i <= n; i++) {
      const PetscReal r = 1.5 * k.support * i / n, w = KernelW(&k, r), f = KernelF(&k, r);
      if (!(w >= 0) || w > prev || !(f <= 0)) ok = PETSC_FALSE;
      if (r >= k.support && (w != 0 || f != 0)) ok = PETSC_FALSE;
      prev = w;
    }
    PetscCall(Report(ok, "W >= 0 and non-increasing, F <= 0 on [0, 1.5 support]"));
    const PetscReal rin = k.support * (1 - 1e-6);
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "compact support %.0f h: W, F = 0 at and beyond it, W > 0 and F < 0 just inside", (double)(k.support / h)));
    PetscCall(Report((PetscBool)(KernelW(&k, k.support) == 0 && KernelF(&k, k.support) == 0 && KernelW(&k, rin) > 0 && KernelF(&k, rin) < 0), msg));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  // Working h/dp: 1.2 for the cubic spline and Wendland C2, 1.0 for the quintic spline. Wendland
  // C2's lattice sum at h = 1.2 dp is 1.7% high (it needs more neighbours), so there it is held
  // to 2%; within 1% from h = 1.5 dp on.
  PetscCall(TestKernel(KERNEL_CUBIC, 3, 1.2, 1.0, 0.01));
  PetscCall(TestKernel(KERNEL_WENDLAND, 3, 1.2, 1.5, 0.02));
  PetscCall(TestKernel(KERNEL_QUINTIC, 3, 1.0, 1.0, 0.01));
  PetscCall(TestKernel(KERNEL_CUBIC, 2, 1.2, 1.0, 0.01));
  PetscCall(TestKernel(KERNEL_WENDLAND, 2, 1.2, 1.5, 0.02));
  PetscCall(TestKernel(KERNEL_QUINTIC, 2, 1.0, 1.0, 0.01));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", fails ? "FAILED" : "all kernel checks passed"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
