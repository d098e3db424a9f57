#pragma once
// A time scheme with one right-hand-side evaluation per step, registered with PETSc TS as
// -ts_type sphverlet: the Verlet scheme of DualSPHysics (docs/model.md, "Time integration"),
// for the SPH state of halo.h (x, v, rho per particle; the RHS gives dx/dt, dv/dt, drho/dt).
//
//   x'  = x + dt u + dt^2/2 a                     (u = dx/dt with XSPH, a = dv/dt)
//   v'  = v_prev + (dt_prev + dt) a,  rho' = rho_prev + (dt_prev + dt) drho/dt
//
// and every -sph_verlet_steps steps, and at the first step, v' = v + dt a, rho' = rho + dt drho/dt.
// The scheme remembers v and rho of the previous step: the caller carries that history through
// a reordering of the unknowns (TSSPHVerletGetHistory / TSSPHVerletSetHistory).
#include <petscts.h>

#define TSSPHVERLET "sphverlet"
#define SPH_VERLET_STEPS 40 // default of -sph_verlet_steps: DualSPHysics' VerletSteps

PetscErrorCode TSRegisterSPHVerlet(void);
// A first-order step every n steps (n >= 1; 1: symplectic-Euler-like steps only).
PetscErrorCode TSSPHVerletSetSteps(TS ts, PetscInt n);
// The previous step's state, in the solution's layout (only v and rho are used), made at the
// solution's size if there is none; *valid: it holds the previous step; *dt_prev: that step's
// dt. *prev is left NULL when ts is not of type sphverlet.
PetscErrorCode TSSPHVerletGetHistory(TS ts, Vec *prev, PetscBool *valid, PetscReal *dt_prev);
// After *prev was filled (valid) or to forget it (the next step is then first order).
PetscErrorCode TSSPHVerletSetHistory(TS ts, PetscBool valid, PetscReal dt_prev);
