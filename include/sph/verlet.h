#pragma once
// A time scheme with one right-hand-side evaluation per step, registered with PETSc TS as
// -ts_type sphverlet: the Verlet scheme of DualSPHysics (docs/model.md [16], "Time integration"),
// for the SPH state of state.h (x, v, rho per particle; the RHS gives dx/dt, dv/dt, drho/dt).
//
//   x'  = x + dt u + dt^2/2 a                     (u = dx/dt with XSPH, a = dv/dt)
//   v'  = v_prev + (dt_prev + dt) a,  rho' = rho_prev + (dt_prev + dt) drho/dt
//
// and every -sph_verlet_steps steps, and at the first step, v' = v + dt a, rho' = rho + dt drho/dt.
// The scheme remembers v and rho of the previous step: the caller carries that history through
// a reordering of the unknowns (TSSPHVerletGetHistory / TSSPHVerletSetHistory).
#include <petscts.h>
#include <petscviewer.h>
#include "sph/state.h"

#define TSSPHVERLET "sphverlet"
#define SPH_VERLET_STEPS 40 // default of -sph_verlet_steps: DualSPHysics' VerletSteps

PetscErrorCode TSRegisterSPHVerlet(void);
// A first-order step every n steps (n >= 1; 1: symplectic-Euler-like steps only).
PetscErrorCode TSSPHVerletSetSteps(TS ts, PetscInt n);
// The previous step's v and rho, 4 per particle in the solution's order, made at the
// solution's size if there is none, without an array (VerletHistoryFromSwarm places one); *valid: it holds the previous step; *dt_prev: that step's
// dt. *prev is left NULL when ts is not of type sphverlet.
PetscErrorCode TSSPHVerletGetHistory(TS ts, Vec *prev, PetscBool *valid, PetscReal *dt_prev);
// After *prev was filled (valid) or to forget it (the next step is then first order).
PetscErrorCode TSSPHVerletSetHistory(TS ts, PetscBool valid, PetscReal dt_prev);

// The history of the particles, kept through the rebuilds that migrate and sort them: the TS's
// history vector is the swarm field previous_state, placed on it after each rebuild; before one
// (and before a checkpoint) the TS's validity and dt go into h.
typedef struct {
  PetscBool valid; // previous_state holds the previous step
  PetscReal dt;    // of this dt
} VerletHistory;

// TS -> h (nothing before the TS has a solution, as while setting up or restarting: h stands).
PetscErrorCode VerletHistoryFromTS(TS ts, VerletHistory *h);
// Swarm -> TS: the field placed on the TS's history vector, h's validity and dt (nothing when
// ts is not of type sphverlet).
PetscErrorCode VerletHistoryFromSwarm(TS ts, DM sw, const VerletHistory *h);
// The particles of id >= gid0 were made between steps (an inlet's new buffer particles): their
// history is their present v and rho, so that their next step starts from them.
PetscErrorCode VerletHistoryStart(const VerletHistory *h, DM sw, PetscInt64 gid0);
// A checkpoint's part (checkpoint.h): whether the history is valid; its dt is the checkpoint's.
PetscErrorCode VerletHistoryCheckpointWrite(const VerletHistory *h, PetscViewer viewer);
PetscErrorCode VerletHistoryCheckpointRead(VerletHistory *h, PetscReal dt, PetscViewer viewer);
