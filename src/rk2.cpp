// The three-vector theta Runge-Kutta scheme of rk2.h.
#include <petsc/private/tsimpl.h>
#include "sph/rk2.h"

typedef struct {
  Vec       Y;     // the second stage's state V*
  Vec       F;     // the RHS of the stage being taken
  PetscReal theta; // [15]
} TS_SPHRK2;

// y = u + a f and u += b f, entry by entry: the stage state and the solution's first share.
static PetscErrorCode StageUpdate(Vec U, Vec Y, Vec F, PetscReal a, PetscReal b)
{
  PetscInt         n;
  PetscReal       *u, *y;
  const PetscReal *f;

  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(U, &n));
  PetscCall(VecGetArray(U, &u));
  PetscCall(VecGetArrayWrite(Y, &y));
  PetscCall(VecGetArrayRead(F, &f));
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < n; i++) {
    y[i] = u[i] + a * f[i];
    u[i] += b * f[i];
  }
  PetscCall(VecRestoreArrayRead(F, &f));
  PetscCall(VecRestoreArrayWrite(Y, &y));
  PetscCall(VecRestoreArray(U, &u));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSStep_SPHRK2(TS ts)
{
  TS_SPHRK2      *rk = (TS_SPHRK2 *)ts->data;
  const PetscReal dt = ts->time_step, t = ts->ptime, c = 1.0 / (2 * rk->theta);

  PetscFunctionBeginUser;
  PetscCall(TSPreStage(ts, t));
  PetscCall(TSComputeRHSFunction(ts, t, ts->vec_sol, rk->F));
  PetscCall(TSPostStage(ts, t, 0, &ts->vec_sol));
  PetscCall(StageUpdate(ts->vec_sol, rk->Y, rk->F, dt * c, dt * (1 - rk->theta)));
  PetscCall(TSPreStage(ts, t + c * dt));
  PetscCall(TSComputeRHSFunction(ts, t + c * dt, rk->Y, rk->F));
  PetscCall(TSPostStage(ts, t + c * dt, 1, &rk->Y));
  PetscCall(VecAXPY(ts->vec_sol, dt * rk->theta, rk->F));
  ts->ptime += dt;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSetUp_SPHRK2(TS ts)
{
  TS_SPHRK2 *rk = (TS_SPHRK2 *)ts->data;

  PetscFunctionBeginUser;
  PetscCall(TSCheckImplicitTerm(ts));
  PetscCall(VecDuplicate(ts->vec_sol, &rk->Y));
  PetscCall(VecDuplicate(ts->vec_sol, &rk->F));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSReset_SPHRK2(TS ts)
{
  TS_SPHRK2 *rk = (TS_SPHRK2 *)ts->data;

  PetscFunctionBeginUser;
  PetscCall(VecDestroy(&rk->Y));
  PetscCall(VecDestroy(&rk->F));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSPHRK2SetTheta_SPHRK2(TS ts, PetscReal theta)
{
  PetscFunctionBeginUser;
  ((TS_SPHRK2 *)ts->data)->theta = theta;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSDestroy_SPHRK2(TS ts)
{
  PetscFunctionBeginUser;
  PetscCall(TSReset_SPHRK2(ts));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHRK2SetTheta_C", NULL));
  PetscCall(PetscFree(ts->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSView_SPHRK2(TS ts, PetscViewer viewer)
{
  PetscBool ascii;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &ascii));
  if (ascii) PetscCall(PetscViewerASCIIPrintf(viewer, "  two-stage Runge-Kutta, theta = %g\n", (double)((TS_SPHRK2 *)ts->data)->theta));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSCreate_SPHRK2(TS ts)
{
  TS_SPHRK2 *rk;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&rk));
  rk->theta              = 0.5;
  ts->data               = (void *)rk;
  ts->ops->setup         = TSSetUp_SPHRK2;
  ts->ops->step          = TSStep_SPHRK2;
  ts->ops->reset         = TSReset_SPHRK2;
  ts->ops->destroy       = TSDestroy_SPHRK2;
  ts->ops->view          = TSView_SPHRK2;
  ts->default_adapt_type = TSADAPTNONE;
  ts->usessnes           = PETSC_FALSE;
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSSPHRK2SetTheta_C", TSSPHRK2SetTheta_SPHRK2));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode TSRegisterSPHRK2(void)
{
  PetscFunctionBeginUser;
  PetscCall(TSRegister(TSSPHRK2, TSCreate_SPHRK2));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode TSSPHRK2SetTheta(TS ts, PetscReal theta)
{
  PetscFunctionBeginUser;
  PetscTryMethod(ts, "TSSPHRK2SetTheta_C", (TS, PetscReal), (ts, theta));
  PetscFunctionReturn(PETSC_SUCCESS);
}
