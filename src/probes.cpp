#include "sph/probes.h"
#include "sph/halo.h"
#include "sph/log.h"

PetscErrorCode ProbesSetFromOptions(MPI_Comm comm, const Geometry *geo, const char *dir, Probes *pr)
{
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(pr, sizeof(*pr)));
  pr->front    = geo->tank;
  pr->wall_x   = geo->tank ? geo->tank_box[0] : geo->bbox[0];
  pr->floor_z  = geo->tank ? geo->tank_box[2] : geo->bbox[2];
  pr->band     = 3 * geo->dp;
  pr->half_dp  = 0.5 * geo->dp;
  pr->interval = 1e-3;
  PetscOptionsBegin(comm, NULL, "Probe options", NULL);
  PetscCall(PetscOptionsBool("-sph_front", "Write the surge front to <output dir>/front.csv (default: on when there is a tank)", NULL, pr->front, &pr->front, NULL));
  PetscCall(PetscOptionsReal("-sph_front_wall", "x of the wall the front is measured from [m] (default: the tank's xmin)", NULL, pr->wall_x, &pr->wall_x, NULL));
  PetscCall(PetscOptionsReal("-sph_front_floor", "z of the floor [m] (default: the tank's zmin)", NULL, pr->floor_z, &pr->floor_z, NULL));
  PetscCall(PetscOptionsReal("-sph_front_band", "Fluid below floor + band counts for the front [m] (default: 3 dp)", NULL, pr->band, &pr->band, NULL));
  PetscCall(PetscOptionsReal("-sph_probe_interval", "Time between probe samples [s]", NULL, pr->interval, &pr->interval, NULL));
  PetscOptionsEnd();
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (pr->front && rank == 0) {
    char name[PETSC_MAX_PATH_LEN];
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s/front.csv", dir));
    PetscCall(PetscFOpen(PETSC_COMM_SELF, name, "w", &pr->fp));
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, pr->fp, "step,time,front\n"));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ProbesSample(Probes *pr, MPI_Comm comm, PetscInt n, const PetscReal u[], const PetscInt kind[], PetscInt step, PetscReal t, PetscBool force)
{
  PetscFunctionBeginUser;
  if (!pr->front || (!force && t < pr->next - 1e-12)) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscLogEventBegin(SPH_Probes, 0, 0, 0, 0));
  PetscReal xmax = PETSC_MIN_REAL, gmax;
  for (PetscInt i = 0; i < n; i++)
    if (kind[i] == KIND_FLUID && u[STATE_DOF * i + 2] < pr->floor_z + pr->band) xmax = PetscMax(xmax, u[STATE_DOF * i]);
  PetscCall(MPIU_Allreduce(&xmax, &gmax, 1, MPIU_REAL, MPI_MAX, comm));
  pr->last_front = gmax + pr->half_dp - pr->wall_x;
  if (pr->fp) {
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, pr->fp, "%" PetscInt_FMT ",%.10g,%.10g\n", step, (double)t, (double)pr->last_front));
    if (fflush(pr->fp)) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot write the front probe file");
  }
  while (pr->next <= t + 1e-12) pr->next += pr->interval > 0 ? pr->interval : PETSC_MAX_REAL;
  PetscCall(PetscLogEventEnd(SPH_Probes, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ProbesDestroy(Probes *pr)
{
  PetscFunctionBeginUser;
  if (pr->fp) PetscCall(PetscFClose(PETSC_COMM_SELF, pr->fp));
  pr->fp = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}
