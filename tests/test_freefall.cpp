// A cube of fluid in free fall (no walls): internal forces cancel, so its centre of mass must
// follow z0 - g t^2/2. Runs with -sph_dt dt and dt/2 under the TS chosen on the command line.
//   -test_exact: the scheme integrates constant acceleration exactly (two-stage RK): the error
//                must be at round-off level (below 1e-10 of the drop);
//   otherwise:   the fitted order log2(err(dt)/err(dt/2)) must be -test_order within 0.1.
#include "sph/sim.h"
#include "sph/log.h"

static PetscErrorCode CentreOfMassZ(Sim *sim, PetscReal *zc)
{
  const PetscReal *u;
  PetscReal        loc[2] = {0, 0}, glob[2];

  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(sim->U, &u));
  for (PetscInt i = 0; i < sim->nown; i++)
    if (sim->own_kind[i] == KIND_FLUID) {
      loc[0] += sim->own_m[i] * u[STATE_DOF * i + 2];
      loc[1] += sim->own_m[i];
    }
  PetscCall(VecRestoreArrayRead(sim->U, &u));
  PetscCall(MPIU_Allreduce(loc, glob, 2, MPIU_REAL, MPI_SUM, sim->comm));
  *zc = glob[0] / glob[1];
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscReal dt = 1e-4, order = 1, err[2], drop = 0;
  PetscBool exact = PETSC_FALSE;
  char      buf[64];

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(SphLogRegister());
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-test_dt", &dt, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-test_order", &order, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-test_exact", &exact, NULL));
  for (PetscInt k = 0; k < 2; k++) {
    Sim       sim;
    PetscReal z0, z1, t;
    PetscCall(PetscSNPrintf(buf, sizeof(buf), "%.17g", (double)(dt / (1 << k))));
    PetscCall(PetscOptionsSetValue(NULL, "-sph_dt", buf));
    PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
    PetscCall(CentreOfMassZ(&sim, &z0));
    PetscCall(SimRun(&sim));
    PetscCall(CentreOfMassZ(&sim, &z1));
    PetscCall(TSGetTime(sim.ts, &t));
    drop   = -0.5 * sim.ph.g[2] * t * t;
    err[k] = std::fabs(z1 - (z0 - drop));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dt = %s s: centre of mass fell %.12g m in %g s, exact %.12g m, error %.3e m\n", buf, (double)(z0 - z1), (double)t, (double)drop, (double)err[k]));
    PetscCall(SimDestroy(&sim));
  }
  PetscBool ok;
  if (exact) {
    ok = (PetscBool)(err[0] < 1e-10 * drop && err[1] < 1e-10 * drop);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "error relative to the drop: %.3e, %.3e (round-off level expected)  %s\n", (double)(err[0] / drop), (double)(err[1] / drop), ok ? "ok" : "FAIL"));
  } else {
    const PetscReal p = std::log2(err[0] / err[1]);
    ok                = (PetscBool)(std::fabs(p - order) < 0.1);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "fitted order %.4f (expected %g)  %s\n", (double)p, (double)order, ok ? "ok" : "FAIL"));
  }
  PetscCall(PetscFinalize());
  return ok ? 0 : 1;
}
