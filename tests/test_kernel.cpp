// Kernel: normalisation on a lattice and in the continuum, gradient odd and equal to finite differences.
#include "sph/kernel.h"

int main(int argc, char **argv)
{
  Kernel    k;
  PetscInt  fails = 0;
  const PetscReal dp = 0.01, h = 1.2 * dp;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(KernelSetUp(&k, KERNEL_CUBIC, h));
  // Lattice sum of W dp^3 around a site and around a point off the lattice.
  const PetscReal offsets[2][3] = {{0, 0, 0}, {0.31 * dp, 0.17 * dp, 0.73 * dp}};
  for (const auto &o : offsets) {
    PetscReal sum = 0;
    for (PetscInt i = -4; i <= 4; i++)
      for (PetscInt j = -4; j <= 4; j++)
        for (PetscInt l = -4; l <= 4; l++) {
          const PetscReal x = i * dp - o[0], y = j * dp - o[1], z = l * dp - o[2];
          sum += KernelW(&k, std::sqrt(x * x + y * y + z * z)) * dp * dp * dp;
        }
    const PetscBool ok = (PetscBool)(std::fabs(sum - 1) < 0.01);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lattice sum of W dp^3 at offset (%g, %g, %g) dp, h = 1.2 dp: %.6f  %s\n", (double)(o[0] / dp), (double)(o[1] / dp), (double)(o[2] / dp), (double)sum, ok ? "ok" : "FAIL"));
    fails += !ok;
  }
  // Continuum: 4 pi int_0^2h W r^2 dr = 1 (Simpson, 2000 intervals).
  {
    const PetscInt  n = 2000;
    const PetscReal a = k.support / n;
    PetscReal       s = 0;
    for (PetscInt i = 0; i <= n; i++) {
      const PetscReal r = i * a, wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      s += wgt * KernelW(&k, r) * r * r;
    }
    s *= 4 * PETSC_PI * a / 3;
    const PetscBool ok = (PetscBool)(std::fabs(s - 1) < 1e-10);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "integral of W over space: %.12f  %s\n", (double)s, ok ? "ok" : "FAIL"));
    fails += !ok;
  }
  // Gradient: grad W(x) = F(r) x is odd; its radial part matches central differences of W.
  {
    PetscReal maxerr = 0, maxodd = 0;
    for (PetscInt i = 1; i < 400; i++) {
      const PetscReal r = i * k.support / 400, e = 1e-6 * h;
      const PetscReal fd = (KernelW(&k, r + e) - KernelW(&k, r - e)) / (2 * e);
      const PetscReal an = KernelF(&k, r) * r;
      maxerr             = PetscMax(maxerr, std::fabs(fd - an) / (k.sigma / h));
      const PetscReal x[3] = {0.3 * r, -0.5 * r, std::sqrt(1 - 0.34) * r};
      for (PetscInt d = 0; d < 3; d++) maxodd = PetscMax(maxodd, std::fabs(KernelF(&k, r) * x[d] + KernelF(&k, r) * (-x[d])) / (std::fabs(KernelF(&k, r) * r) + 1e-300));
    }
    const PetscBool ok = (PetscBool)(maxerr < 1e-6 && maxodd < 1e-14);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "gradient: max |dW/dr - finite difference| / (sigma/h) = %.3e, max |gradW(x) + gradW(-x)|/|gradW| = %.3e  %s\n", (double)maxerr, (double)maxodd, ok ? "ok" : "FAIL"));
    fails += !ok;
    const PetscBool zero = (PetscBool)(KernelW(&k, k.support) == 0 && KernelF(&k, k.support) == 0 && KernelW(&k, 1.999999 * h) > 0);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "compact support 2h: %s\n", zero ? "ok" : "FAIL"));
    fails += !zero;
  }
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
