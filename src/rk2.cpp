// The two-vector theta Runge-Kutta scheme of rk2.h.
#include <petsc/private/tsimpl.h>
#include "sph/rk2.h"

typedef struct {
  Vec       Y;     // F(V), then V*, then F(V*)
  PetscReal theta; // [15]
} TS_SPHRK2;

// With y = f on entry: y = u + a f and u += b f, entry by entry (the stage state and the
// solution's first share).
static PetscErrorCode StageUpdate(Vec U, Vec Y, PetscReal a, PetscReal b)
{
  PetscInt   n;
  PetscReal *u, *y;

  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(U, &n));
  PetscCall(VecGetArray(U, &u));
  PetscCall(VecGetArray(Y, &y));
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal f = y[i];
    y[i]              = u[i] + a * f;
    u[i] += b * f;
  }
  PetscCall(VecRestoreArray(Y, &y));
  PetscCall(VecRestoreArray(U, &u));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// F(Y) into Y: the RHS function is called in place, which TSComputeRHSFunction does not allow.
static PetscErrorCode RHSInPlace(TS ts, PetscReal t, Vec Y)
{
  TSRHSFunction rhs;
  void         *ctx;

  PetscFunctionBeginUser;
  PetscCall(TSGetRHSFunction(ts, NULL, &rhs, &ctx));
  PetscCheck(rhs, PetscObjectComm((PetscObject)ts), PETSC_ERR_USER, "-ts_type sphrk2 needs TSSetRHSFunction()");
  PetscCall(PetscLogEventBegin(TS_FunctionEval, ts, Y, Y, 0));
  PetscCall((*rhs)(ts, t, Y, Y, ctx));
  PetscCall(PetscLogEventEnd(TS_FunctionEval, ts, Y, Y, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSStep_SPHRK2(TS ts)
{
  TS_SPHRK2      *rk = (TS_SPHRK2 *)ts->data;
  const PetscReal dt = ts->time_step, t = ts->ptime, c = 1.0 / (2 * rk->theta);

  PetscFunctionBeginUser;
  PetscCall(TSPreStage(ts, t));
  PetscCall(TSPostStage(ts, t, 0, &ts->vec_sol));
  PetscCall(TSComputeRHSFunction(ts, t, ts->vec_sol, rk->Y));
  PetscCall(StageUpdate(ts->vec_sol, rk->Y, dt * c, dt * (1 - rk->theta)));
  PetscCall(TSPreStage(ts, t + c * dt));
  PetscCall(TSPostStage(ts, t + c * dt, 1, &rk->Y));
  PetscCall(RHSInPlace(ts, t + c * dt, rk->Y));
  PetscCall(VecAXPY(ts->vec_sol, dt * rk->theta, rk->Y));
  ts->ptime += dt;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSSetUp_SPHRK2(TS ts)
{
  TS_SPHRK2 *rk = (TS_SPHRK2 *)ts->data;

  PetscFunctionBeginUser;
  PetscCall(TSCheckImplicitTerm(ts));
  PetscCall(VecDuplicate(ts->vec_sol, &rk->Y));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TSReset_SPHRK2(TS ts)
{
  TS_SPHRK2 *rk = (TS_SPHRK2 *)ts->data;

  PetscFunctionBeginUser;
  PetscCall(VecDestroy(&rk->Y));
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
