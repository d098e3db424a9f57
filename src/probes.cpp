#include "sph/probes.h"
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include "sph/halo.h"
#include "sph/log.h"

PetscErrorCode ProbesSetFromOptions(MPI_Comm comm, const Geometry *geo, const char *dir, Probes *pr)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(pr, sizeof(*pr)));
  pr->front    = (PetscBool)(geo->nwall > 0);
  pr->wall_x   = geo->fluid_bbox[0];
  pr->floor_z  = geo->fluid_bbox[2];
  pr->band     = 3 * geo->dp;
  pr->half_dp  = 0.5 * geo->dp;
  pr->interval = 1e-3;
  PetscOptionsBegin(comm, NULL, "Probe options", NULL);
  PetscCall(PetscOptionsBool("-sph_front", "Write the surge front to <output dir>/front.csv (default: on when there are walls)", NULL, pr->front, &pr->front, NULL));
  PetscCall(PetscOptionsReal("-sph_front_wall", "x of the wall the front is measured from [m] (default: the fluid's xmin)", NULL, pr->wall_x, &pr->wall_x, NULL));
  PetscCall(PetscOptionsReal("-sph_front_floor", "z of the floor [m] (default: the fluid's zmin)", NULL, pr->floor_z, &pr->floor_z, NULL));
  PetscCall(PetscOptionsReal("-sph_front_band", "Fluid below floor + band counts for the front [m] (default: 3 dp)", NULL, pr->band, &pr->band, NULL));
  PetscCall(PetscOptionsReal("-sph_probe_interval", "Time between probe samples [s]", NULL, pr->interval, &pr->interval, NULL));
  PetscOptionsEnd();
  PetscCall(PetscSNPrintf(pr->file, sizeof(pr->file), "%s/front.csv", dir));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ProbesOpen(Probes *pr, MPI_Comm comm, PetscInt restart_step)
{
  PetscMPIInt rank;
  int         err = 0;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (pr->front && rank == 0) {
    // A restart keeps the rows before its step (a killed run may have written more) and appends.
    std::string kept = "step,time,front\n", line;
    if (restart_step >= 0) {
      std::ifstream in(pr->file);
      std::getline(in, line);
      while (std::getline(in, line))
        if (std::atoll(line.c_str()) < restart_step) kept += line + "\n";
    }
    pr->fp = std::fopen(pr->file, "w");
    if (!pr->fp || std::fputs(kept.c_str(), pr->fp) < 0 || std::fflush(pr->fp)) err = errno;
  }
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
  PetscCheck(!err, comm, PETSC_ERR_FILE_OPEN, "cannot write %s: %s", pr->file, std::strerror(err));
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
  if (pr->fp) std::fclose(pr->fp);
  pr->fp = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}
