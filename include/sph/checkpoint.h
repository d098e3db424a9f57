#pragma once
// Checkpoints: the complete state of a run in <output dir>/checkpoint_NNNNNN.h5, written to a
// temporary name and renamed, so the newest checkpoint is always whole; and restarts from
// one, on any number of ranks.
#include <petsctime.h>
#include "sph/compat.h"

typedef struct {
  PetscReal      interval;   // -sph_checkpoint_interval: physical time between checkpoints [s] (0: none)
  PetscReal      walltime;   // -sph_checkpoint_walltime: wall time between checkpoints [s] (0: none)
  PetscBool      final;      // -sph_checkpoint_final: one at the end of the run
  PetscInt       keep;       // -sph_checkpoint_keep: how many to keep
  PetscInt       crash;      // -sph_checkpoint_crash N: testing only, die (SIGKILL) while writing number N
  char           restart[PETSC_MAX_PATH_LEN]; // -sph_restart FILE | latest
  char           dir[PETSC_MAX_PATH_LEN];
  PetscReal      next;       // next checkpoint time
  PetscLogDouble w_last;     // wall clock of the last checkpoint
  PetscInt       count;      // number of the next checkpoint
} Checkpoint;

// What a restart restores besides the particles.
typedef struct {
  PetscReal time, dt, amax, cmax, mumax, dt_first, out_next, probe_next;
  PetscInt  step, out_count, removed, count; // out_count: snapshots written before the checkpoint
  PetscInt  history;                          // the particles' FIELD_PREV holds the Verlet scheme's previous step
  PetscReal *snap_times;                      // their times and particle counts
  PetscInt  *snap_npoints;
} RestartInfo;
