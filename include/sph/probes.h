#pragma once
// Measurements written to CSV as the run goes. For now: the surge front of a dam break,
// the largest x of fluid within a band above the floor, measured from the wall.
#include "sph/geometry.h"

typedef struct {
  PetscBool front;      // -sph_front
  PetscReal wall_x;     // -sph_front_wall: x of the wall the column rests against [m]
  PetscReal floor_z;    // -sph_front_floor: z of the floor [m]
  PetscReal band;       // -sph_front_band: height above the floor that counts as "at the floor" [m]
  PetscReal half_dp;    // a particle's front edge is dp/2 ahead of its centre
  PetscReal interval;   // -sph_probe_interval [s]
  PetscReal next;
  PetscReal last_front; // last value written [m]
  char      file[PETSC_MAX_PATH_LEN]; // <output dir>/front.csv
  FILE     *fp;         // rank 0 only, open from ProbesOpen on
} Probes;

PetscErrorCode ProbesSetFromOptions(MPI_Comm comm, const Geometry *geo, const char *dir, Probes *pr);
// Opens the CSV when the run starts (not before: bad input must not touch an earlier run's
// files); restart_step >= 0 keeps the rows before that step.
PetscErrorCode ProbesOpen(Probes *pr, MPI_Comm comm, PetscInt restart_step);
// Samples the probes if their time has come. u: owned state (STATE_DOF per particle), kind.
PetscErrorCode ProbesSample(Probes *pr, MPI_Comm comm, PetscInt n, const PetscReal u[], const PetscInt kind[], PetscInt step, PetscReal t, PetscBool force);
PetscErrorCode ProbesDestroy(Probes *pr);
