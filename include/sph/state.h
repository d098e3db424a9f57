#pragma once
// The particle state: the particle kinds and their rules, the list of particle fields, the
// DMSwarm that stores them, the layout of the TS state vector (which is the swarm's state
// field), and the owned particles' data in swarm order.
#include <petscdmswarm.h>
#include "sph/physics.h"

// KIND_INLET: an inlet's buffer particle, moved by the inlet's velocity law; KIND_OUTLET: an
// outlet's buffer particle, at the constant velocity it had when it entered (inout.h);
// KIND_FLOATING: a particle of a floating body, moved by the body's rigid motion (bodies.h).
enum ParticleKind { KIND_FLUID = 0, KIND_WALL = 1, KIND_MOVING = 2, KIND_INLET = 3, KIND_OUTLET = 4, KIND_FLOATING = 5 };

// A ParticleKind in one byte, for the RHS's cell-ordered arrays.
typedef unsigned char KindCode;

// The kind rules, in one place.
static inline bool KindIsFluid(PetscInt k) { return k == KIND_FLUID; }
// A wall, fixed, moving or floating: its density holds the fluid back (boundary.h).
static inline bool KindIsWall(PetscInt k) { return k == KIND_WALL || k == KIND_MOVING || k == KIND_FLOATING; }
static inline bool KindIsFixedWall(PetscInt k) { return k == KIND_WALL; }
// Integrated as fluid: the fluid and an outlet's buffer, which flows on as fluid.
static inline bool KindFlows(PetscInt k) { return k == KIND_FLUID || k == KIND_OUTLET; }
// Moved by a prescribed law (motion.h): moving walls and inlet buffers.
static inline bool KindFollowsLaw(PetscInt k) { return k == KIND_MOVING || k == KIND_INLET; }
// On the fluid's side of a wall: the particles an mDBC ghost node's fit reads.
static inline bool KindFluidSide(PetscInt k) { return k == KIND_FLUID || k == KIND_INLET || k == KIND_OUTLET; }

// Where a field is written: in every snapshot, in checkpoints; optional: a checkpoint without
// it is read as zeros. FIELD_FOR_*: the field exists only in a run that uses what it serves
// (ParticlesCreate's uses); elsewhere its member of ParticleFields is NULL, and it costs nothing.
// FIELD_SWARM_PID: DMSwarm's own id field (DMSwarmField_pid), which the swarm registers and
// migrates itself; its dataset keeps the list's name.
enum { FIELD_SNAPSHOT = 1, FIELD_CHECKPOINT = 2, FIELD_OPTIONAL = 4, FIELD_FOR_MOTION = 8, FIELD_FOR_MDBC = 16, FIELD_FOR_VERLET = 32, FIELD_EOS = 64, FIELD_SWARM_PID = 128 };
enum { FIELD_FOR_ALL = FIELD_FOR_MOTION | FIELD_FOR_MDBC | FIELD_FOR_VERLET };

// One particle's block in the TS state vector: its position and velocity, dim components each
// (x, y, z; in 2D x, z: -sph_dim 2 stores no y), then its density. The block's position starts
// at 0, its velocity at v, its density at rho; dof values in all.
typedef struct {
  PetscInt dim, dof, v, rho;
} StateLayout;
static inline StateLayout StateLayoutOf(PetscInt dim) { return StateLayout{dim, 2 * dim + 1, dim, 2 * dim}; }

// A vector of dim components (2D: x, z) as x, y, z (y = 0 in 2D), and back (y dropped).
template <class T>
static inline void StateVecGet(PetscInt dim, const T *a, T x[3])
{
  x[0] = a[0];
  x[1] = dim == 3 ? a[1] : 0;
  x[2] = a[dim - 1];
}
template <class T>
static inline void StateVecSet(PetscInt dim, T *a, const T x[3])
{
  a[0] = x[0];
  if (dim == 3) a[1] = x[1];
  a[dim - 1] = x[2];
}
// The component that holds axis d (0 x, 1 y, 2 z) in a vector of dim components; -1 for y in 2D.
static inline PetscInt StateAxis(PetscInt dim, PetscInt d) { return dim == 3 ? d : (d == 1 ? -1 : d / 2); }

// Block sizes that depend on the layout, in the field list below: the state block, the
// Verlet history (v and rho), and a vector (dim components; the files hold 3, y = 0 in 2D).
enum { FIELD_BS_STATE = -1, FIELD_BS_HISTORY = -2, FIELD_BS_VECTOR = -3 };
static inline PetscInt FieldBs(PetscInt bs, const StateLayout &lay) { return bs == FIELD_BS_STATE ? lay.dof : (bs == FIELD_BS_HISTORY ? lay.dim + 1 : (bs == FIELD_BS_VECTOR ? lay.dim : bs)); }

// The particle fields, one line each: member of ParticleFields, field and dataset name,
// components (or FIELD_BS_*), C type, PETSc type, where it is written. Snapshots list the state's parts
// (StateParts) first, then these in this order. The state field is the TS's solution vector
// itself (StateFromSwarm): the swarm holds one copy of it.
#define SPH_PARTICLE_FIELDS(F) \
  F(u, "state", FIELD_BS_STATE, PetscReal, PETSC_REAL, 0) /* position, velocity, density: StateLayout */ \
  F(m, "mass", 1, PetscReal, PETSC_REAL, FIELD_SNAPSHOT | FIELD_CHECKPOINT) \
  F(kind, "kind", 1, PetscInt, PETSC_INT, FIELD_SNAPSHOT | FIELD_CHECKPOINT) /* ParticleKind */ \
  F(group, "group", 1, PetscInt, PETSC_INT, FIELD_SNAPSHOT | FIELD_CHECKPOINT) /* the object that made it */ \
  F(gid, "id", 1, PetscInt64, PETSC_INT64, FIELD_SNAPSHOT | FIELD_CHECKPOINT | FIELD_SWARM_PID) /* global id, never changes */ \
  F(x0, "initial_position", FIELD_BS_VECTOR, PetscReal, PETSC_REAL, FIELD_CHECKPOINT | FIELD_FOR_MOTION) /* at t = 0 (laws, floating bodies) */ \
  F(ghost, "ghost_offset", FIELD_BS_VECTOR, PetscReal, PETSC_REAL, FIELD_CHECKPOINT | FIELD_OPTIONAL | FIELD_FOR_MDBC) /* walls: to the mDBC ghost node at t = 0 */ \
  F(prev, "previous_state", FIELD_BS_HISTORY, PetscReal, PETSC_REAL, FIELD_CHECKPOINT | FIELD_OPTIONAL | FIELD_FOR_VERLET) /* v and rho one step back (verlet.h) */

// Field names, for the modules that address one field.
#define SPH_FIELD_NAME(member, name, bs, ctype, ptype, flags) static const char *const FIELD_NAME_##member = name;
SPH_PARTICLE_FIELDS(SPH_FIELD_NAME)
#undef SPH_FIELD_NAME

// A field's description, for the modules that loop over them (output, checkpoints).
typedef struct {
  const char   *name;  // of the dataset
  const char   *field; // of the swarm field
  PetscInt      bs;    // or FIELD_BS_* (FieldBs)
  PetscDataType type;
  int           flags;
} ParticleFieldInfo;
// The state's parts, written as datasets of their own: position, velocity, density, and the
// pressure (FIELD_EOS: made from the density by the EOS as it is written; snapshots only). The
// files hold 3 components of a vector in 2D as well, with y = 0, so that a reader need not know
// the dimension.
enum { STATE_PART_X, STATE_PART_V, STATE_PART_RHO };
typedef struct {
  const char *name;
  PetscInt    part; // STATE_PART_*
  int         flags;
} StatePart;
static inline PetscInt StatePartOffset(const StatePart &p, const StateLayout &lay) { return p.part == STATE_PART_X ? 0 : (p.part == STATE_PART_V ? lay.v : lay.rho); }
// Components in the files.
static inline PetscInt StatePartFileBs(const StatePart &p) { return p.part == STATE_PART_RHO ? 1 : 3; }
enum { STATE_PARTS = 4 };
extern const StatePart StateParts[STATE_PARTS];
static const char *const FIELD_NAME_x = "position";

// A field's name in the swarm.
#define SPH_FIELD_SWARM_NAME(name, flags) (((flags) & FIELD_SWARM_PID) ? DMSwarmField_pid : (name))

#define SPH_FIELD_ONE(member, name, bs, ctype, ptype, flags) +1
enum { SPH_FIELD_COUNT = 0 SPH_PARTICLE_FIELDS(SPH_FIELD_ONE) };
#undef SPH_FIELD_ONE
extern const ParticleFieldInfo ParticleFieldList[SPH_FIELD_COUNT];

// Raw access to every field of the local particles, checked out together.
typedef struct {
  PetscInt    n;
  StateLayout lay; // of u (and of prev)
#define SPH_FIELD_MEMBER(member, name, bs, ctype, ptype, flags) ctype *member;
  SPH_PARTICLE_FIELDS(SPH_FIELD_MEMBER)
#undef SPH_FIELD_MEMBER
  PetscInt *rank; // the swarm's own: the rank a migration sends the particle to
} ParticleFields;

// dim: 2 or 3 (the state's layout); uses: the FIELD_FOR_* a run needs (FIELD_FOR_ALL: every field).
PetscErrorCode ParticlesCreate(MPI_Comm comm, PetscInt dim, int uses, DM *sw);
// Whether field k of ParticleFieldList exists in this swarm.
PetscErrorCode ParticlesHasField(DM sw, PetscInt k, PetscBool *has);
PetscErrorCode ParticlesGetFields(DM sw, ParticleFields *f);
// The layout of the swarm's state field.
PetscErrorCode ParticlesLayout(DM sw, StateLayout *lay);
PetscErrorCode ParticlesRestoreFields(DM sw, ParticleFields *f);
// Every field of particle i set to zero: a creator sets what it knows, and a new field starts at 0.
void ParticlesZero(ParticleFields *f, PetscInt i);


// Room for n entries in arrays of capacity *cap, which grow rarely (when a rank holds more
// particles than ever before): true if they must be reallocated, *cap then the new capacity.
static inline bool StateGrow(PetscInt n, PetscInt *cap)
{
  if (n <= *cap) return false;
  *cap = (PetscInt)(1.2 * n) + 16;
  return true;
}

typedef struct {
  MPI_Comm    comm;
  StateLayout lay;  // of U's blocks
  DM          sw;   // every field of the list above, the particles this rank owns
  Vec         U;    // their TS state, lay.dof per particle, in swarm order: the swarm's state field
  PetscBool   placed; // U's array placed on the field by VecPlaceArray (reset before the next)
  PetscInt    n;    // owned particles
  PetscInt    cap;  // allocated entries of the arrays below
  // The owned particles' data that the steps do not change, in swarm order: the swarm's own
  // arrays, which stay in place until the swarm next changes size or order (the next rebuild,
  // which sets them again). x0: position at t = 0, lay.dim each, NULL in a run without motion.
  const PetscInt64 *gid;
  const PetscInt   *kind, *group;
  const PetscReal  *m, *x0;
  // Position at the last rebuild, lay.dim each: for the displacement since, against the skin, and the
  // periodic image near it. Single precision is enough for both (its 6e-8 |x| against a skin
  // of a fraction of h) and saves 12 bytes per particle.
  float      *xref;
} State;

PetscErrorCode StateCreate(MPI_Comm comm, PetscInt dim, int uses, State *st);
PetscErrorCode StateDestroy(State *st);
// Room in the arrays below for the swarm's local size (after a migration).
PetscErrorCode StateReserve(State *st);
// Reorders the swarm's particles by keys (filled by the caller, one per local particle), ties by
// global id; perm: room for as many. The keys are overwritten: they serve as the permutation's
// buffer.
PetscErrorCode StateSort(State *st, PetscInt64 keys[], PetscInt perm[]);
// Swarm -> owned arrays, and U placed on the swarm's state field; U is remade (collectively)
// when some rank's count changed: *resized then says so.
PetscErrorCode StateFromSwarm(State *st, PetscBool *resized);
