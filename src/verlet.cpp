// The Verlet scheme of verlet.h as a PETSc TS type, and the particles' history it needs.
#include <petsc/private/tsimpl.h>
#include "sph/verlet.h"
#include <petscviewerhdf5.h>

// The layout of the solution's blocks, from its block size (StateFromSwarm).
static PetscErrorCode SolutionLayout(Vec U, StateLayout *lay)
{
  PetscInt bs;

  PetscFunctionBeginUser;
  PetscCall(VecGetBlockSize(U, &bs));
  PetscCheck(bs == StateLayoutOf(2).dof || bs == StateLayoutOf(3).dof, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "sphverlet: the solution's block size %" PetscInt_FMT " is not a particle's state (x, v, rho)", bs);
  *lay = StateLayoutOf((bs - 1) / 2);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The history vector (v and rho, the history's block of the layout's dim + 1) for the
// solution's particles, without an array of its own: the caller places the swarm's field on it
// (VerletHistoryFromSwarm).
static PetscErrorCode HistoryCreate(TS ts, Vec *prev)
{
  PetscInt    n;
  StateLayout lay = {};

  PetscFunctionBeginUser;
  PetscCall(SolutionLayout(ts->vec_sol, &lay));
  PetscCall(VecGetLocalSize(ts->vec_sol, &n));
  PetscCall(VecCreateMPIWithArray(PetscObjectComm((PetscObject)ts), 1, FieldBs(FIELD_BS_HISTORY, lay) * (n / lay.dof), PETSC_DETERMINE, NULL, prev));
  PetscFunctionReturn(PETSC_SUCCESS);
}

typedef struct {
  Vec       F;       // the RHS at the current state
  Vec       prev;    // v and rho of the previous step, a history block per particle
  PetscBool valid;   // prev holds the previous step
  PetscReal dt_prev; // the previous step's dt
  PetscInt  nsteps;  // a first-order step every nsteps steps
} TS_SPHVerlet;

static PetscErrorCode TSStep_SPHVerlet(TS ts)
{
  TS_SPHVerlet   *vl = (TS_SPHVerlet *)ts->data;
  const PetscReal dt = ts->time_step;
  const PetscReal *f;
  PetscReal       *u, *p;
  PetscInt         n;
  StateLayout      lay = {};

  PetscFunctionBeginUser;
  PetscCall(SolutionLayout(ts->vec_sol, &lay));
  PetscCall(TSPreStage(ts, ts->ptime));
  PetscCall(TSComputeRHSFunction(ts, ts->ptime, ts->vec_sol, vl->F));
  // The first-order step starts the scheme and, repeated, damps the odd-even mode of the
  // three-level velocity update.
  const PetscBool first = (PetscBool)(!vl->valid || ts->steps % vl->nsteps == 0);
  // Over the span [t - dt_prev, t + dt], centred on t to O(dt^2) for a smoothly varying dt;
  // 2 dt (DualSPHysics) would be first order wherever dt changes.
  const PetscReal span = first ? dt : vl->dt_prev + dt;
  PetscCall(VecGetLocalSize(ts->vec_sol, &n));
  PetscCall(VecGetArray(ts->vec_sol, &u));
  PetscCall(VecGetArrayRead(vl->F, &f));
  PetscCall(VecGetArray(vl->prev, &p));
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < n / lay.dof; i++) {
    const PetscInt b = lay.dof * i, nh = lay.dof - lay.v; // v and rho
    for (PetscInt d = 0; d < lay.dim; d++) u[b + d] += dt * (f[b + d] + 0.5 * dt * f[b + lay.v + d]);
    for (PetscInt d = 0; d < nh; d++) {
      PetscReal      *h   = &p[nh * i + d];
      const PetscReal now = u[b + lay.v + d];
      u[b + lay.v + d]    = (first ? now : *h) + span * f[b + lay.v + d];
      *h                  = now;
    }
  }
  PetscCall(VecRestoreArray(vl->prev, &p));
  PetscCall(VecRestoreArrayRead(vl->F, &f));
  PetscCall(VecRestoreArray(ts->vec_sol, &u));
  vl->valid   = PETSC_TRUE;
  vl->dt_prev = dt;
  PetscCall(TSPostStage(ts, ts->ptime, 0, &ts->vec_sol));
  ts->ptime += dt;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSetUp_SPHVerlet(TS ts)
{
  TS_SPHVerlet *vl = (TS_SPHVerlet *)ts->data;

  PetscFunctionBeginUser;
  PetscCall(TSCheckImplicitTerm(ts));
  PetscCall(VecDuplicate(ts->vec_sol, &vl->F));
  if (!vl->prev) PetscCall(HistoryCreate(ts, &vl->prev)); // TSSPHVerletGetHistory may have made it
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSReset_SPHVerlet(TS ts)
{
  TS_SPHVerlet *vl = (TS_SPHVerlet *)ts->data;

  PetscFunctionBeginUser;
  PetscCall(VecDestroy(&vl->F));
  PetscCall(VecDestroy(&vl->prev));
  vl->valid = PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSPHVerletSetSteps_SPHVerlet(TS ts, PetscInt n)
{
  PetscFunctionBeginUser;
  PetscCheck(n >= 1, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_OUTOFRANGE, "sphverlet: a first-order step every %" PetscInt_FMT " steps: must be at least 1", n);
  ((TS_SPHVerlet *)ts->data)->nsteps = n;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSPHVerletGetHistory_SPHVerlet(TS ts, Vec *prev, PetscBool *valid, PetscReal *dt_prev)
{
  TS_SPHVerlet *vl = (TS_SPHVerlet *)ts->data;

  PetscFunctionBeginUser;
  if (!vl->prev && ts->vec_sol) PetscCall(HistoryCreate(ts, &vl->prev)); // none before the TS has a solution
  *prev    = vl->prev;
  *valid   = vl->valid;
  *dt_prev = vl->dt_prev;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSPHVerletSetHistory_SPHVerlet(TS ts, PetscBool valid, PetscReal dt_prev)
{
  TS_SPHVerlet *vl = (TS_SPHVerlet *)ts->data;

  PetscFunctionBeginUser;
  vl->valid   = valid;
  vl->dt_prev = dt_prev;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSDestroy_SPHVerlet(TS ts)
{
  PetscFunctionBeginUser;
  PetscCall(TSReset_SPHVerlet(ts));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHVerletSetSteps_C", NULL));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHVerletGetHistory_C", NULL));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHVerletSetHistory_C", NULL));
  PetscCall(PetscFree(ts->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSView_SPHVerlet(TS ts, PetscViewer viewer)
{
  PetscBool ascii;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &ascii));
  if (ascii) PetscCall(PetscViewerASCIIPrintf(viewer, "  Verlet, a first-order step every %" PetscInt_FMT " steps\n", ((TS_SPHVerlet *)ts->data)->nsteps));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSCreate_SPHVerlet(TS ts)
{
  TS_SPHVerlet *vl;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&vl));
  vl->nsteps               = SPH_VERLET_STEPS;
  ts->data                 = (void *)vl;
  ts->ops->setup           = TSSetUp_SPHVerlet;
  ts->ops->step            = TSStep_SPHVerlet;
  ts->ops->reset           = TSReset_SPHVerlet;
  ts->ops->destroy         = TSDestroy_SPHVerlet;
  ts->ops->view            = TSView_SPHVerlet;
  ts->default_adapt_type   = TSADAPTNONE;
  ts->usessnes             = PETSC_FALSE;
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHVerletSetSteps_C", TSSPHVerletSetSteps_SPHVerlet));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHVerletGetHistory_C", TSSPHVerletGetHistory_SPHVerlet));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHVerletSetHistory_C", TSSPHVerletSetHistory_SPHVerlet));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode TSRegisterSPHVerlet(void)
{
  PetscFunctionBeginUser;
  PetscCall(TSRegister(TSSPHVERLET, TSCreate_SPHVerlet));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode TSSPHVerletSetSteps(TS ts, PetscInt n)
{
  PetscFunctionBeginUser;
  PetscTryMethod(ts, "TSSPHVerletSetSteps_C", (TS, PetscInt), (ts, n));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode TSSPHVerletGetHistory(TS ts, Vec *prev, PetscBool *valid, PetscReal *dt_prev)
{
  PetscFunctionBeginUser;
  *prev  = NULL;
  *valid = PETSC_FALSE;
  PetscTryMethod(ts, "TSSPHVerletGetHistory_C", (TS, Vec *, PetscBool *, PetscReal *), (ts, prev, valid, dt_prev));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode TSSPHVerletSetHistory(TS ts, PetscBool valid, PetscReal dt_prev)
{
  PetscFunctionBeginUser;
  PetscTryMethod(ts, "TSSPHVerletSetHistory_C", (TS, PetscBool, PetscReal), (ts, valid, dt_prev));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode VerletHistoryFromTS(TS ts, VerletHistory *h)
{
  Vec prev, U;

  PetscFunctionBeginUser;
  PetscCall(TSGetSolution(ts, &U));
  if (!U) PetscFunctionReturn(PETSC_SUCCESS); // the TS has not started: h holds what a checkpoint gave
  PetscCall(TSSPHVerletGetHistory(ts, &prev, &h->valid, &h->dt));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode VerletHistoryFromSwarm(TS ts, DM sw, const VerletHistory *h)
{
  ParticleFields f;
  Vec            prev;
  PetscBool      valid;
  PetscReal      dt_prev;

  PetscFunctionBeginUser;
  PetscCall(TSSPHVerletGetHistory(ts, &prev, &valid, &dt_prev));
  if (!prev) PetscFunctionReturn(PETSC_SUCCESS); // not the Verlet scheme
  // The field stays where it is until the swarm next changes size or order (the next rebuild,
  // which places it anew).
  PetscCall(ParticlesGetFields(sw, &f));
  PetscCheck(f.prev, PETSC_COMM_SELF, PETSC_ERR_PLIB, "sphverlet: the swarm has no field %s", FIELD_NAME_prev);
  PetscCall(VecResetArray(prev));
  PetscCall(VecPlaceArray(prev, f.prev));
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscCall(TSSPHVerletSetHistory(ts, h->valid, h->dt));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode VerletHistoryStart(const VerletHistory *h, DM sw, PetscInt64 gid0)
{
  ParticleFields f;

  PetscFunctionBeginUser;
  if (!h->valid) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; f.prev && i < f.n; i++) // no field: a Verlet checkpoint continued by another scheme
    if (f.gid[i] >= gid0) {
      for (PetscInt d = 0, nh = f.lay.dof - f.lay.v; d < nh; d++) f.prev[nh * i + d] = f.u[f.lay.dof * i + f.lay.v + d]; // v and rho
    }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode VerletHistoryCheckpointWrite(const VerletHistory *h, PetscViewer viewer)
{
  const PetscInt valid = h->valid;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "history", PETSC_INT, &valid));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode VerletHistoryCheckpointRead(VerletHistory *h, PetscReal dt, PetscViewer viewer)
{
  const PetscInt none = 0; // a checkpoint without it has no history
  PetscInt       valid;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", "history", PETSC_INT, &none, &valid));
  h->valid = (PetscBool)(valid != 0);
  h->dt    = dt;
  PetscFunctionReturn(PETSC_SUCCESS);
}
