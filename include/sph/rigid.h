#pragma once
// Rigid-body kinematics: the rigid motion of a body (its centre of mass, orientation, velocity
// and angular velocity, and their rates), the best-fit rotation of a set of points (Horn 1987),
// and the unit quaternions that orientations are written as (docs/model.md, floating bodies).
#include <petscsys.h>
#include "sph/compat.h"

// The motion of a rigid body [21]: the point x0 of the body at t = 0 is at
//   x = X + R (x0 - X0),  v = V + w x r,  a = A + alpha x r + w x (w x r),  r = R (x0 - X0).
typedef struct {
  PetscReal X0[3];    // centre of mass at t = 0 [m]
  PetscReal X[3];     // centre of mass now [m]
  PetscReal q[4];     // orientation: unit quaternion (w, x, y, z) from t = 0, w >= 0
  PetscReal R[9];     // the same rotation as a matrix, row-major
  PetscReal V[3];     // velocity of the centre of mass [m/s]
  PetscReal w[3];     // angular velocity [rad/s]
  PetscReal A[3];     // acceleration of the centre of mass [m/s^2]
  PetscReal alpha[3]; // angular acceleration [rad/s^2]
} RigidMotion;

static inline void RigidCross(const PetscReal a[3], const PetscReal b[3], PetscReal c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static inline void RigidMatVec(const PetscReal M[9], const PetscReal x[3], PetscReal y[3])
{
  for (PetscInt i = 0; i < 3; i++) y[i] = M[3 * i] * x[0] + M[3 * i + 1] * x[1] + M[3 * i + 2] * x[2];
}

// Position, velocity and acceleration of the body point that was at x0 at t = 0.
static inline void RigidEvaluate(const RigidMotion *rm, const PetscReal x0[3], PetscReal x[3], PetscReal v[3], PetscReal a[3])
{
  const PetscReal d[3] = {x0[0] - rm->X0[0], x0[1] - rm->X0[1], x0[2] - rm->X0[2]};
  PetscReal       r[3], wr[3], wwr[3], ar[3];
  RigidMatVec(rm->R, d, r);
  RigidCross(rm->w, r, wr);
  RigidCross(rm->w, wr, wwr);
  RigidCross(rm->alpha, r, ar);
  for (PetscInt k = 0; k < 3; k++) {
    x[k] = rm->X[k] + r[k];
    v[k] = rm->V[k] + wr[k];
    a[k] = rm->A[k] + ar[k] + wwr[k];
  }
}

// The rotation matrix of the unit quaternion q (w, x, y, z).
void RigidQuaternionToMatrix(const PetscReal q[4], PetscReal R[9]);
// Roll, pitch and yaw [rad] of R = Rz(yaw) Ry(pitch) Rx(roll) (rotations about the fixed x, y,
// z axes in that order).
void RigidRollPitchYaw(const PetscReal R[9], PetscReal rpy[3]);
// The unit quaternion (w >= 0) of the rotation R that minimises sum_i |y_i - R x_i|^2 for
// centred point sets with S = sum_i x_i y_i^T (row-major): the eigenvector of the largest
// eigenvalue of Horn's 4 x 4 matrix, by Jacobi rotations. In 2D (points in the x-z plane)
// the rotation is about y.
void RigidFitRotation(const PetscReal S[9], PetscInt dim, PetscReal q[4]);
// Solves M x = b for the symmetric 3 x 3 matrix M restricted to the components with free[k]
// true (the others of x are 0). Returns PETSC_FALSE if that block is singular.
PetscBool RigidSolve3(const PetscReal M[9], const PetscReal b[3], const PetscBool free[3], PetscReal x[3]);
