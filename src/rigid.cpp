// Rigid-body kinematics (rigid.h).
#include "sph/rigid.h"
#include <cmath>

void RigidQuaternionToMatrix(const PetscReal q[4], PetscReal R[9])
{
  const PetscReal w = q[0], x = q[1], y = q[2], z = q[3];
  R[0] = 1 - 2 * (y * y + z * z);
  R[1] = 2 * (x * y - w * z);
  R[2] = 2 * (x * z + w * y);
  R[3] = 2 * (x * y + w * z);
  R[4] = 1 - 2 * (x * x + z * z);
  R[5] = 2 * (y * z - w * x);
  R[6] = 2 * (x * z - w * y);
  R[7] = 2 * (y * z + w * x);
  R[8] = 1 - 2 * (x * x + y * y);
}

void RigidRollPitchYaw(const PetscReal R[9], PetscReal rpy[3])
{
  const PetscReal s = PetscMax(-1.0, PetscMin(1.0, -R[6]));
  rpy[0]            = std::atan2(R[7], R[8]);
  rpy[1]            = std::asin(s);
  rpy[2]            = std::atan2(R[3], R[0]);
}

// The eigenvector of the largest eigenvalue of the symmetric 4 x 4 matrix N (destroyed), by
// cyclic Jacobi rotations: a fixed sequence of operations, so the same on every rank.
static void LargestEigenvector4(PetscReal N[4][4], PetscReal v[4])
{
  PetscReal Q[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (PetscInt sweep = 0; sweep < 50; sweep++) {
    PetscReal off = 0, scale = 0;
    for (PetscInt i = 0; i < 4; i++)
      for (PetscInt j = 0; j < 4; j++) (i == j ? scale : off) += N[i][j] * N[i][j];
    if (off <= 1e-30 * scale || off == 0) break;
    for (PetscInt p = 0; p < 3; p++)
      for (PetscInt r = p + 1; r < 4; r++) {
        if (N[p][r] == 0) continue;
        const PetscReal theta = 0.5 * (N[r][r] - N[p][p]) / N[p][r];
        const PetscReal t     = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const PetscReal c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (PetscInt k = 0; k < 4; k++) { // N <- N J (columns p, r)
          const PetscReal a = N[k][p], b = N[k][r];
          N[k][p]           = c * a - s * b;
          N[k][r]           = s * a + c * b;
        }
        for (PetscInt k = 0; k < 4; k++) { // N <- J^T N (rows p, r)
          const PetscReal a = N[p][k], b = N[r][k];
          N[p][k]           = c * a - s * b;
          N[r][k]           = s * a + c * b;
        }
        for (PetscInt k = 0; k < 4; k++) {
          const PetscReal a = Q[k][p], b = Q[k][r];
          Q[k][p]           = c * a - s * b;
          Q[k][r]           = s * a + c * b;
        }
      }
  }
  PetscInt best = 0;
  for (PetscInt i = 1; i < 4; i++)
    if (N[i][i] > N[best][best]) best = i;
  for (PetscInt k = 0; k < 4; k++) v[k] = Q[k][best];
}

void RigidFitRotation(const PetscReal S[9], PetscInt dim, PetscReal q[4])
{
  const PetscReal Sxx = S[0], Sxy = S[1], Sxz = S[2], Syx = S[3], Syy = S[4], Syz = S[5], Szx = S[6], Szy = S[7], Szz = S[8];
  if (dim == 2) { // about y: maximise cos(th) (Sxx + Szz) + sin(th) (Szx - Sxz)
    const PetscReal th = std::atan2(Szx - Sxz, Sxx + Szz);
    q[0] = std::cos(0.5 * th), q[1] = 0, q[2] = std::sin(0.5 * th), q[3] = 0;
    return;
  }
  PetscReal N[4][4] = {
    {Sxx + Syy + Szz, Syz - Szy,        Szx - Sxz,        Sxy - Syx       },
    {Syz - Szy,       Sxx - Syy - Szz,  Sxy + Syx,        Szx + Sxz       },
    {Szx - Sxz,       Sxy + Syx,        -Sxx + Syy - Szz, Syz + Szy       },
    {Sxy - Syx,       Szx + Sxz,        Syz + Szy,        -Sxx - Syy + Szz}
  };
  LargestEigenvector4(N, q);
  const PetscReal n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), sg = q[0] < 0 ? -1 : 1;
  for (PetscInt k = 0; k < 4; k++) q[k] *= sg / n;
}

PetscBool RigidSolve3(const PetscReal M[9], const PetscReal b[3], const PetscBool free[3], PetscReal x[3])
{
  PetscInt  idx[3], n = 0;
  PetscReal A[3][4];
  for (PetscInt k = 0; k < 3; k++) {
    x[k] = 0;
    if (free[k]) idx[n++] = k;
  }
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt j = 0; j < n; j++) A[i][j] = M[3 * idx[i] + idx[j]];
    A[i][n] = b[idx[i]];
  }
  for (PetscInt c = 0; c < n; c++) { // Gauss-Jordan with partial pivoting
    PetscInt p = c;
    for (PetscInt i = c + 1; i < n; i++)
      if (std::fabs(A[i][c]) > std::fabs(A[p][c])) p = i;
    if (!(std::fabs(A[p][c]) > 0)) return PETSC_FALSE;
    for (PetscInt j = 0; j <= n; j++) std::swap(A[c][j], A[p][j]);
    for (PetscInt i = 0; i < n; i++) {
      if (i == c) continue;
      const PetscReal f = A[i][c] / A[c][c];
      for (PetscInt j = c; j <= n; j++) A[i][j] -= f * A[c][j];
    }
  }
  for (PetscInt i = 0; i < n; i++) x[idx[i]] = A[i][n] / A[i][i];
  return PETSC_TRUE;
}
