#pragma once
// Watching a run: after every step, one reduction checks the state (non-finite values,
// density out of band, particles faster than allowed, dt collapsing), measures how far the
// particles moved since the last rebuild, and decides collectively whether a progress line
// is due (by rank 0's clock) or a stop was requested (signal).
#include <petsctime.h>
#include "sph/compat.h"

typedef struct {
  PetscReal      max_density_change; // -sph_max_density_change: |rho/rho0 - 1| allowed
  PetscReal      max_speed;          // -sph_max_speed: in units of c0
  PetscReal      min_dt_factor;      // -sph_min_dt: a CFL step below this fraction of the first one is a collapse
  PetscReal      dt_first;
  PetscReal      interval;           // -sph_monitor: seconds of wall time between progress lines (0: none)
  PetscLogDouble w_start, w_last;    // wall clock at the start and at the last line
  PetscReal      t_start;
  PetscInt       step_start;
} Monitor;

typedef struct {
  PetscReal displacement; // largest displacement since the last rebuild [m]
  PetscBool progress_due; // a progress line should be printed now
  PetscBool stop;         // a stop was requested (e.g. SIGTERM): checkpoint and leave
  PetscBool checkpoint;   // the wall-clock checkpoint interval has passed (by rank 0's clock)
} StepStatus;

PetscErrorCode MonitorSetFromOptions(MPI_Comm comm, Monitor *mon);
