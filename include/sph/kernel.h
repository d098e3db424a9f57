#pragma once
// Smoothing kernels W(r, h) and their gradients. Support radius 2h.
#include <petscsys.h>
#include <cmath>
#include "sph/compat.h"

typedef enum { KERNEL_CUBIC = 0 } KernelType;
extern const char *const KernelTypes[];

typedef struct {
  KernelType type;
  PetscReal  h, inv_h, support, support2;
  PetscReal  sigma; // 3D normalisation: 1/(pi h^3) for the cubic spline
} Kernel;

PetscErrorCode KernelSetUp(Kernel *k, KernelType type, PetscReal h);

// Cubic spline (Monaghan & Lattanzio 1985), q = r/h in [0, 2).
static inline PetscReal KernelW(const Kernel *k, PetscReal r)
{
  const PetscReal q = r * k->inv_h;
  if (q >= 2.0) return 0.0;
  if (q < 1.0) return k->sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  const PetscReal t = 2.0 - q;
  return k->sigma * 0.25 * t * t * t;
}

// (dW/dr)/r, so that grad_i W_ij = KernelF(r) * (x_i - x_j). Finite at r = 0.
static inline PetscReal KernelF(const Kernel *k, PetscReal r)
{
  const PetscReal q = r * k->inv_h;
  const PetscReal c = k->sigma * k->inv_h * k->inv_h;
  if (q >= 2.0) return 0.0;
  if (q < 1.0) return c * (-3.0 + 2.25 * q);
  const PetscReal t = 2.0 - q;
  return -c * 0.75 * t * t / q;
}
