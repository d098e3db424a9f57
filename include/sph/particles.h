#pragma once
// The particle store: one DMSwarm (type BASIC) with one field per variable.
#include <petscdmswarm.h>
#include "sph/compat.h"

// KIND_INLET: an inlet's buffer particle, moved by the inlet's velocity law; KIND_OUTLET: an
// outlet's buffer particle, at the constant velocity it had when it entered (inout.h).
enum ParticleKind { KIND_FLUID = 0, KIND_WALL = 1, KIND_MOVING = 2, KIND_INLET = 3, KIND_OUTLET = 4 };

// Field names in the swarm (also the dataset names in the HDF5 output).
#define FIELD_X     "position" // 3 reals
#define FIELD_V     "velocity" // 3 reals
#define FIELD_RHO   "density"
#define FIELD_P     "pressure"
#define FIELD_M     "mass"
#define FIELD_KIND  "kind"     // PetscInt: ParticleKind
#define FIELD_GROUP "group"    // PetscInt: the object the particle was made by
#define FIELD_GID   "id"       // PetscInt64: global id, never changes
#define FIELD_X0    "initial_position" // 3 reals: where the particle was at t = 0 (prescribed motion)
#define FIELD_GHOST "ghost_offset"     // 3 reals: walls, from the particle to its mDBC ghost node at t = 0 (boundary.h)
#define FIELD_PREV  "previous_state"   // 4 reals: v and rho one step back, for -ts_type sphverlet (verlet.h)

// Raw access to every field of the local particles, checked out together.
typedef struct {
  PetscInt    n;
  PetscReal  *x, *v, *rho, *p, *m, *x0, *ghost, *prev;
  PetscInt   *kind, *group, *rank;
  PetscInt64 *gid;
} ParticleFields;

PetscErrorCode ParticlesCreate(MPI_Comm comm, DM *sw);
PetscErrorCode ParticlesGetFields(DM sw, ParticleFields *f);
PetscErrorCode ParticlesRestoreFields(DM sw, ParticleFields *f);
// Reorders the local particles: new particle i is old particle perm[i]. work must hold
// 4*n reals; iwork n PetscInt64. Used to keep particles in cell order.
PetscErrorCode ParticlesPermute(DM sw, const PetscInt perm[], PetscReal work[], PetscInt64 iwork[]);
