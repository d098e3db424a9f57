#pragma once
// Weakly compressible SPH: Tait equation of state, continuity, momentum with Monaghan's
// artificial viscosity, XSPH. The physics of one particle pair is PairInteraction below.
#include <petscviewer.h>
#include "sph/kernel.h"

typedef struct {
  PetscReal rho0;      // reference density [kg/m^3]
  PetscReal c0;        // reference speed of sound [m/s]
  PetscReal gamma;     // Tait exponent
  PetscReal B;         // Tait stiffness rho0 c0^2 / gamma [Pa]
  PetscReal g[3];      // body acceleration [m/s^2]
  PetscReal alpha;     // artificial viscosity, linear term
  PetscReal beta;      // artificial viscosity, quadratic term
  PetscReal eps_xsph;  // XSPH coefficient (0 disables)
  PetscReal eta2;      // 0.01 h^2, keeps mu_ij finite at r -> 0
  Kernel    kernel;
} Physics;

// Reads -sph_rho0, -sph_c0, -sph_gamma, -sph_gravity, -sph_alpha, -sph_beta, -sph_xsph.
// c0 defaults to 10 sqrt(|g| Hmax) (Hmax: the tallest fluid column) when not given.
PetscErrorCode PhysicsSetFromOptions(Physics *ph, PetscReal h, PetscReal Hmax);
PetscErrorCode PhysicsView(const Physics *ph, PetscViewer viewer);

// (rho/rho0)^gamma; gamma = 7 (water, the default) by multiplications, as pow() would cost
// as much as a particle's whole neighbour loop.
static inline PetscReal PhysicsDensityRatioPow(const Physics *ph, PetscReal rho)
{
  const PetscReal x = rho / ph->rho0;
  if (ph->gamma == 7.0) {
    const PetscReal x2 = x * x;
    return x2 * x2 * x2 * x;
  }
  return std::pow(x, ph->gamma);
}
static inline PetscReal PhysicsPressure(const Physics *ph, PetscReal rho)
{
  return ph->B * (PhysicsDensityRatioPow(ph, rho) - 1.0);
}
// Inverse of the EOS: the density that gives pressure p.
static inline PetscReal PhysicsDensity(const Physics *ph, PetscReal p)
{
  return ph->rho0 * std::pow(1.0 + p / ph->B, 1.0 / ph->gamma);
}
// Pressure and speed of sound c = c0 (rho/rho0)^((gamma-1)/2) together, sharing the power.
static inline void PhysicsEOS(const Physics *ph, PetscReal rho, PetscReal *p, PetscReal *c)
{
  const PetscReal xg = PhysicsDensityRatioPow(ph, rho);
  *p                 = ph->B * (xg - 1.0);
  *c                 = ph->c0 * std::sqrt(xg * ph->rho0 / rho);
}

// What one neighbour j adds to particle i.
typedef struct {
  PetscReal drho;   // d rho_i / dt
  PetscReal acc[3]; // d v_i / dt (without the body force)
  PetscReal xsph[3];// XSPH velocity correction
  PetscReal mu_max; // max |mu_ij|, for the time step
} PairSum;

// One pair: dx = x_i - x_j, r = |dx| < 2h, dv = v_i - v_j, i and j's density, pressure,
// speed of sound; m_j its mass; xsph_on: both are fluid (XSPH smooths fluid only).
static inline void PairInteraction(const Physics *ph, const PetscReal dx[3], PetscReal r, const PetscReal dv[3],
                                   PetscReal rho_i, PetscReal rho_j, PetscReal p_i, PetscReal p_j,
                                   PetscReal c_i, PetscReal c_j, PetscReal m_j, PetscBool xsph_on, PairSum *s)
{
  const PetscReal F     = KernelF(&ph->kernel, r); // grad_i W = F dx
  const PetscReal vdotr = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
  // Continuity: d rho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij
  s->drho += m_j * vdotr * F;
  // Momentum: pressure + Monaghan's artificial viscosity (only for approaching pairs)
  PetscReal pi_ij = 0.0;
  if (vdotr < 0.0) {
    const PetscReal mu   = ph->kernel.h * vdotr / (r * r + ph->eta2);
    const PetscReal rhob = 0.5 * (rho_i + rho_j), cb = 0.5 * (c_i + c_j);
    pi_ij                = (-ph->alpha * cb * mu + ph->beta * mu * mu) / rhob;
    if (-mu > s->mu_max) s->mu_max = -mu;
  }
  const PetscReal coef = -m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j) + pi_ij) * F;
  s->acc[0] += coef * dx[0];
  s->acc[1] += coef * dx[1];
  s->acc[2] += coef * dx[2];
  if (xsph_on) { // XSPH: v_i += eps sum_j m_j/rho_ij (v_j - v_i) W_ij
    const PetscReal w = m_j / (0.5 * (rho_i + rho_j)) * KernelW(&ph->kernel, r);
    s->xsph[0] -= w * dv[0];
    s->xsph[1] -= w * dv[1];
    s->xsph[2] -= w * dv[2];
  }
}
