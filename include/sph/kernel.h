#pragma once
// Smoothing kernels W(r, h) in 3D or 2D and their gradients: the cubic spline and Wendland C2
// (support 2h) and the quintic spline (support 3h). k->support is the radius beyond which
// W = 0; the cell grid and the halo are built from it.
#include <petscsys.h>
#include <cmath>
#include "sph/compat.h"

typedef enum { KERNEL_CUBIC = 0, KERNEL_WENDLAND = 1, KERNEL_QUINTIC = 2 } KernelType;
extern const char *const KernelTypes[];

typedef struct {
  KernelType type;
  PetscInt   dim;   // 3, or 2: the normalisation and the lattice (in the x-z plane) of the functions below
  PetscReal  h, inv_h, support, support2;
  PetscReal  sigma; // 3D normalisation: cubic 1/(pi h^3), Wendland C2 21/(16 pi h^3), quintic 1/(120 pi h^3);
                    // 2D: cubic 10/(7 pi h^2), Wendland C2 7/(4 pi h^2), quintic 7/(478 pi h^2)
  PetscReal  cF;    // sigma / h^2, the factor of KernelF
} Kernel;

PetscErrorCode KernelSetUp(Kernel *k, KernelType type, PetscReal h, PetscInt dim);

// M = -1/d sum_b dp^d x_b . grad W(x_b) over the sites x_b != 0 of the cubic (2D: square, in the
// x-z plane) lattice of spacing dp [19]: the SPH gradient of a linear field on that lattice is M
// times the exact one (Wendland C2 at h = 1.4 dp: 0.9914 in 3D). Scaling grad W by 1/M makes it exact.
PetscReal KernelLatticeGradientMoment(const Kernel *k, PetscReal dp);

// Linear stability [2] (docs/model.md) of the cubic particle lattice of spacing dp under a uniform pressure p > 0,
// with density by continuity (docs/model.md, "Lattice stability"). Displacing the particles by
// e cos(q . x) changes the pressure force on each by -(2 m p / rho^2) M(q) e, with
//   M(q) = sum_b (1 - cos(q . x_b)) grad grad W(x_b)   over the lattice sites x_b in reach;
// the compressional part of a mode, along g(q) = sum_b sin(q . x_b) grad W(x_b), is held by the
// speed of sound, the rest only by M. *stiffness: the least eigenvalue of M on the plane
// normal to g (all of M where g = 0), over q in the Brillouin zone [1/m^5]; negative means that
// some mode grows, at the rate sqrt(2 (p / rho) dp^3 |stiffness|) [1/s]; q[3]: where, in units
// (2D: the square lattice and modes in the x-z plane, [1/m^4], dp^2 in the rate)
// of pi/dp. E.g. the cubic spline at h = 1.2 dp is unstable (columns sliding past each other,
// q = (1, 0, 0)), Wendland C2 at h = 1.4 dp is not.
// qmin: only the modes with |q| >= qmin pi/dp (0: all; PHYSICS_LATTICE_QMIN for the verdict sph prints).
PetscErrorCode KernelLatticeStiffness(const Kernel *k, PetscReal dp, PetscReal qmin, PetscReal *stiffness, PetscReal q[3]);
// M(q) [1/m^5] and g(q) [1/m^4] above at one wave vector q [1/m].
PetscErrorCode KernelLatticeMatrix(const Kernel *k, PetscReal dp, const PetscReal q[3], PetscReal M[3][3], PetscReal g[3]);

// W(r), q = r/h:
//   cubic (Monaghan & Lattanzio 1985), q < 2:  sigma (1 - 3/2 q^2 + 3/4 q^3) for q < 1, sigma/4 (2 - q)^3 for 1 <= q < 2
//   Wendland C2 (Wendland 1995), q < 2:        sigma (1 - q/2)^4 (2q + 1)
//   quintic spline (Morris et al. 1997), q < 3: sigma ((3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5), terms only where positive
// Each piece is computed and the right one selected (no branches), so that loops over
// neighbours vectorise; KernelWOf<type> and KernelFOf<type> fix the type at compile time.
template <KernelType T>
static inline PetscReal KernelWOf(const Kernel *k, PetscReal r)
{
  const PetscReal q = r * k->inv_h;
  if constexpr (T == KERNEL_WENDLAND) {
    const PetscReal t = 1.0 - 0.5 * q, t2 = t * t, w = k->sigma * t2 * t2 * (2.0 * q + 1.0);
    return q >= 2.0 ? 0.0 : w;
  } else if constexpr (T == KERNEL_QUINTIC) {
    const PetscReal a = 3.0 - q, a2 = a * a, b = 2.0 - q, b2 = b * b, c = 1.0 - q, c2 = c * c;
    const PetscReal w3 = a2 * a2 * a, w2 = w3 - 6.0 * b2 * b2 * b, w1 = w2 + 15.0 * c2 * c2 * c;
    const PetscReal w = k->sigma * (q < 1.0 ? w1 : q < 2.0 ? w2 : w3); // then the select: no conditional load
    return q >= 3.0 ? 0.0 : w;
  } else {
    const PetscReal t = 2.0 - q;
    const PetscReal in = k->sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q), out = k->sigma * 0.25 * t * t * t;
    return q >= 2.0 ? 0.0 : q < 1.0 ? in : out;
  }
}

// (dW/dr)/r, so that grad_i W_ij = KernelF(r) * (x_i - x_j). Finite (and negative) at r = 0 for
// all three kernels, so (x_ij . grad_i W_ij)/r_ij^2 = KernelF(r_ij) needs no regularisation.
template <KernelType T>
static inline PetscReal KernelFOf(const Kernel *k, PetscReal r)
{
  const PetscReal q = r * k->inv_h;
  if constexpr (T == KERNEL_WENDLAND) { // dW/dq = -5 q (1 - q/2)^3 sigma
    const PetscReal t = 1.0 - 0.5 * q, f = -5.0 * k->cF * t * t * t;
    return q >= 2.0 ? 0.0 : f;
  } else if constexpr (T == KERNEL_QUINTIC) { // dW/dq = -5 sigma ((3 - q)^4 - 6 (2 - q)^4 + 15 (1 - q)^4)
    const PetscReal in = k->cF * (-120.0 + q * q * (120.0 - 50.0 * q)); // q < 1: the bracket is 24 q - 24 q^3 + 10 q^4
    const PetscReal a = 3.0 - q, a2 = a * a, b = 2.0 - q, b2 = b * b;
    const PetscReal d3 = a2 * a2, d2 = d3 - 6.0 * b2 * b2;
    const PetscReal out = -5.0 * k->cF * (q < 2.0 ? d2 : d3) / q;
    return q >= 3.0 ? 0.0 : q < 1.0 ? in : out;
  } else {
    const PetscReal c = k->cF, t = 2.0 - q;
    const PetscReal in = c * (-3.0 + 2.25 * q), out = -c * 0.75 * t * t / q;
    return q >= 2.0 ? 0.0 : q < 1.0 ? in : out;
  }
}

static inline PetscReal KernelW(const Kernel *k, PetscReal r)
{
  switch (k->type) {
  case KERNEL_WENDLAND: return KernelWOf<KERNEL_WENDLAND>(k, r);
  case KERNEL_QUINTIC: return KernelWOf<KERNEL_QUINTIC>(k, r);
  default: return KernelWOf<KERNEL_CUBIC>(k, r);
  }
}

static inline PetscReal KernelF(const Kernel *k, PetscReal r)
{
  switch (k->type) {
  case KERNEL_WENDLAND: return KernelFOf<KERNEL_WENDLAND>(k, r);
  case KERNEL_QUINTIC: return KernelFOf<KERNEL_QUINTIC>(k, r);
  default: return KernelFOf<KERNEL_CUBIC>(k, r);
  }
}
