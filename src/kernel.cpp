#include "sph/kernel.h"

const char *const KernelTypes[] = {"cubic", "wendland", "quintic", "KernelType", "KERNEL_", NULL};

PetscErrorCode KernelSetUp(Kernel *k, KernelType type, PetscReal h, PetscInt dim)
{
  PetscFunctionBeginUser;
  PetscCheck(h > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "smoothing length h = %g must be positive", (double)h);
  PetscCheck(dim == 2 || dim == 3, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "kernel dimension %" PetscInt_FMT " must be 2 or 3", dim);
  k->type  = type;
  k->dim   = dim;
  k->h     = h;
  k->inv_h = 1.0 / h;
  switch (type) {
  case KERNEL_CUBIC:
    k->support = 2.0 * h;
    k->sigma   = dim == 3 ? 1.0 / (PETSC_PI * h * h * h) : 10.0 / (7.0 * PETSC_PI * h * h);
    break;
  case KERNEL_WENDLAND:
    k->support = 2.0 * h;
    k->sigma   = dim == 3 ? 21.0 / (16.0 * PETSC_PI * h * h * h) : 7.0 / (4.0 * PETSC_PI * h * h);
    break;
  case KERNEL_QUINTIC:
    k->support = 3.0 * h;
    k->sigma   = dim == 3 ? 1.0 / (120.0 * PETSC_PI * h * h * h) : 7.0 / (478.0 * PETSC_PI * h * h);
    break;
  default:
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "unknown kernel type %d", (int)type);
  }
  k->support2 = k->support * k->support;
  k->cF       = k->sigma * k->inv_h * k->inv_h;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscReal KernelLatticeGradientMoment(const Kernel *k, PetscReal dp)
{
  const PetscInt n = (PetscInt)std::ceil(k->support / dp), ny = k->dim == 3 ? n : 0;
  PetscReal      M = 0;
  for (PetscInt i = -n; i <= n; i++)
    for (PetscInt j = -ny; j <= ny; j++)
      for (PetscInt l = -n; l <= n; l++) {
        const PetscReal r2 = dp * dp * (PetscReal)(i * i + j * j + l * l);
        if (r2 > 0 && r2 < k->support2) M -= KernelF(k, std::sqrt(r2)) * r2;
      }
  return M * std::pow(dp, k->dim) / k->dim;
}

// d^2 W / dr^2 = d/dr (r F) = F + r F', F' by a central difference: the kernels are C2, so
// it is continuous; the error is O(e^2), O(e) at a knot where the third derivative jumps.
static PetscReal KernelW2(const Kernel *k, PetscReal r)
{
  const PetscReal e = 1e-4 * k->h;
  return KernelF(k, r) + r * (KernelF(k, r + e) - KernelF(k, r - e)) / (2 * e);
}

// Least eigenvalue of the symmetric 3x3 matrix A (trigonometric closed form).
static PetscReal SymMin3(const PetscReal A[3][3])
{
  const PetscReal p1 = A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[1][2] * A[1][2];
  const PetscReal tr = (A[0][0] + A[1][1] + A[2][2]) / 3;
  const PetscReal p2 = (A[0][0] - tr) * (A[0][0] - tr) + (A[1][1] - tr) * (A[1][1] - tr) + (A[2][2] - tr) * (A[2][2] - tr) + 2 * p1;
  if (p2 <= 0) return tr;
  const PetscReal pp = std::sqrt(p2 / 6);
  PetscReal       B[3][3];
  for (PetscInt i = 0; i < 3; i++)
    for (PetscInt j = 0; j < 3; j++) B[i][j] = (A[i][j] - (i == j ? tr : 0)) / pp;
  const PetscReal detB = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) + B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
  const PetscReal phi  = std::acos(PetscMin(1.0, PetscMax(-1.0, detB / 2))) / 3;
  return tr + 2 * pp * std::cos(phi + 2 * PETSC_PI / 3);
}

// Least eigenvalue of the x-z block of A (2D).
static PetscReal SymMinXZ(const PetscReal A[3][3])
{
  const PetscReal a = A[0][0], b = A[0][2], c = A[2][2];
  return 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
}

// Least eigenvalue of A on the plane normal to the unit vector n.
static PetscReal SymMinNormalTo(const PetscReal A[3][3], const PetscReal n[3])
{
  const PetscInt  m    = std::fabs(n[0]) < 0.6 ? 0 : (std::fabs(n[1]) < 0.6 ? 1 : 2); // an axis not along n
  PetscReal       u[3] = {0, 0, 0}, v[3];
  u[m]                 = 1;
  const PetscReal un   = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  for (PetscInt d = 0; d < 3; d++) u[d] -= un * n[d];
  const PetscReal ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (PetscInt d = 0; d < 3; d++) u[d] /= ul;
  v[0] = n[1] * u[2] - n[2] * u[1];
  v[1] = n[2] * u[0] - n[0] * u[2];
  v[2] = n[0] * u[1] - n[1] * u[0];
  PetscReal a = 0, b = 0, c = 0;
  for (PetscInt i = 0; i < 3; i++)
    for (PetscInt j = 0; j < 3; j++) {
      a += u[i] * A[i][j] * u[j];
      b += u[i] * A[i][j] * v[j];
      c += v[i] * A[i][j] * v[j];
    }
  return 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
}

// The lattice sites in reach of a site, each as x (3), F = W'/r and (W'' - F)/r^2: *site is
// allocated, *n sites.
static PetscErrorCode LatticeSites(const Kernel *k, PetscReal dp, PetscInt *n, PetscReal **site)
{
  const PetscInt R = (PetscInt)std::ceil(k->support / dp), Ry = k->dim == 3 ? R : 0;

  PetscFunctionBeginUser;
  PetscCheck(dp > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "lattice spacing dp = %g must be positive", (double)dp);
  PetscCall(PetscMalloc1(5 * (2 * R + 1) * (2 * Ry + 1) * (2 * R + 1), site));
  *n = 0;
  for (PetscInt i = -R; i <= R; i++)
    for (PetscInt j = -Ry; j <= Ry; j++)
      for (PetscInt l = -R; l <= R; l++) {
        const PetscReal r = dp * std::sqrt((PetscReal)(i * i + j * j + l * l));
        if (r == 0 || r >= k->support) continue;
        PetscReal *s = &(*site)[5 * (*n)++];
        s[0]         = i * dp;
        s[1]         = j * dp;
        s[2]         = l * dp;
        s[3]         = KernelF(k, r);
        s[4]         = (KernelW2(k, r) - s[3]) / (r * r);
      }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// M(q) and g(q) of KernelLatticeStiffness from the sites.
static void LatticeMatrixOfSites(PetscInt n, const PetscReal *site, const PetscReal q[3], PetscReal M[3][3], PetscReal g[3])
{
  for (PetscInt d = 0; d < 3; d++) {
    g[d] = 0;
    for (PetscInt e = 0; e < 3; e++) M[d][e] = 0;
  }
  for (PetscInt t = 0; t < n; t++) {
    const PetscReal *s = &site[5 * t], qx = q[0] * s[0] + q[1] * s[1] + q[2] * s[2];
    const PetscReal  cw = 1 - std::cos(qx), sw = std::sin(qx);
    // grad grad W = W'' n n^T + (W'/r)(I - n n^T) = (W'' - F) x x^T / r^2 + F I; grad W = F x
    for (PetscInt d = 0; d < 3; d++) {
      g[d] += sw * s[3] * s[d];
      for (PetscInt e = 0; e < 3; e++) M[d][e] += cw * (s[4] * s[d] * s[e] + (d == e ? s[3] : 0));
    }
  }
}

PetscErrorCode KernelLatticeMatrix(const Kernel *k, PetscReal dp, const PetscReal q[3], PetscReal M[3][3], PetscReal g[3])
{
  PetscInt   n;
  PetscReal *site;

  PetscFunctionBeginUser;
  PetscCall(LatticeSites(k, dp, &n, &site));
  LatticeMatrixOfSites(n, site, q, M, g);
  PetscCall(PetscFree(site));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode KernelLatticeStiffness(const Kernel *k, PetscReal dp, PetscReal qmin, PetscReal *stiffness, PetscReal q[3])
{
  const PetscInt N = 24; // q on a grid of pi/(N dp): the lattice's symmetry leaves q1 >= q2 >= q3 >= 0 (2D: q1 >= q3 >= 0, q2 = 0)
  PetscInt       n;
  PetscReal     *site, best = PETSC_MAX_REAL;

  PetscFunctionBeginUser;
  PetscCall(LatticeSites(k, dp, &n, &site));
  for (PetscInt a = 1; a <= N; a++)
    for (PetscInt b = 0; b <= (k->dim == 3 ? a : 0); b++)
      for (PetscInt c = 0; c <= (k->dim == 3 ? b : a); c++) {
        const PetscReal qq[3] = {PETSC_PI * a / (N * dp), PETSC_PI * b / (N * dp), PETSC_PI * c / (N * dp)};
        PetscReal       M[3][3], g[3], ev;
        if ((PetscReal)(a * a + b * b + c * c) < qmin * qmin * N * N) continue;
        LatticeMatrixOfSites(n, site, qq, M, g);
        const PetscReal gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        const PetscReal Ml = std::fabs(M[0][0]) + std::fabs(M[1][1]) + std::fabs(M[2][2]);
        if (gl > 1e-8 * Ml * dp) { // the compressional direction g/|g| is held by the speed of sound: the plane normal to it is not
          const PetscReal nv[3] = {g[0] / gl, g[1] / gl, g[2] / gl};
          if (k->dim == 3) ev = SymMinNormalTo(M, nv);
          else { // in the x-z plane, the direction normal to g
            const PetscReal t[3] = {-nv[2], 0, nv[0]};
            ev                   = 0;
            for (PetscInt i = 0; i < 3; i++)
              for (PetscInt j = 0; j < 3; j++) ev += t[i] * M[i][j] * t[j];
          }
        } else ev = k->dim == 3 ? SymMin3(M) : SymMinXZ(M);
        if (ev < best) {
          best = ev;
          for (PetscInt d = 0; d < 3; d++) q[d] = qq[d] * dp / PETSC_PI;
        }
      }
  PetscCall(PetscFree(site));
  *stiffness = best;
  PetscFunctionReturn(PETSC_SUCCESS);
}
