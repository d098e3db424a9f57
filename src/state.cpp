// The particle state (state.h): the swarm's fields from one list, and the owned particles' arrays.
#include "sph/state.h"
#include <algorithm>
#include <cstdint>

#define SPH_FIELD_INFO(member, name, bs, ctype, ptype, flags) {name, SPH_FIELD_SWARM_NAME(name, flags), bs, ptype, flags},
const ParticleFieldInfo ParticleFieldList[SPH_FIELD_COUNT] = {SPH_PARTICLE_FIELDS(SPH_FIELD_INFO)};
#undef SPH_FIELD_INFO
const StatePart StateParts[STATE_PARTS] = {{FIELD_NAME_x, STATE_PART_X, FIELD_SNAPSHOT | FIELD_CHECKPOINT}, {"velocity", STATE_PART_V, FIELD_SNAPSHOT | FIELD_CHECKPOINT}, {"density", STATE_PART_RHO, FIELD_SNAPSHOT | FIELD_CHECKPOINT}, {"pressure", STATE_PART_RHO, FIELD_SNAPSHOT | FIELD_EOS}};

// The sort permutes the fields one component at a time through its keys, which are no longer
// needed then: every component must fit in a key.
#define SPH_FIELD_FITS(member, name, bs, ctype, ptype, flags) static_assert(sizeof(ctype) <= sizeof(PetscInt64), "a component of field " name " is wider than a sort key");
SPH_PARTICLE_FIELDS(SPH_FIELD_FITS)
#undef SPH_FIELD_FITS

static const char USES_KEY[] = "sph_field_uses";
enum { USES_DIM2 = 1 << 16 }; // with the uses in the swarm's container: the 2D layout

static bool FieldUsed(PetscInt k, int uses)
{
  const int need = ParticleFieldList[k].flags & FIELD_FOR_ALL;
  return !need || (need & uses);
}

PetscErrorCode ParticlesCreate(MPI_Comm comm, PetscInt dim, int uses, DM *sw)
{
  PetscContainer    c;
  const StateLayout lay = StateLayoutOf(dim);

  PetscFunctionBeginUser;
  PetscCheck(dim == 2 || dim == 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "ParticlesCreate: dimension %" PetscInt_FMT " is not 2 or 3", dim);
  PetscCall(DMCreate(comm, sw));
  PetscCall(DMSetType(*sw, DMSWARM));
  PetscCall(PetscObjectSetName((PetscObject)*sw, "particles"));
  PetscCall(DMSetDimension(*sw, 3));
  // BASIC, not PIC: migration is driven by the rank field that DomainMigrate computes.
  PetscCall(DMSwarmSetType(*sw, DMSWARM_BASIC));
  PetscCall(DMSwarmInitializeFieldRegister(*sw));
  for (PetscInt k = 0; k < SPH_FIELD_COUNT; k++)
    if (FieldUsed(k, uses) && !(ParticleFieldList[k].flags & FIELD_SWARM_PID)) PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, ParticleFieldList[k].name, FieldBs(ParticleFieldList[k].bs, lay), ParticleFieldList[k].type));
  PetscCall(DMSwarmFinalizeFieldRegister(*sw));
  PetscCall(DMSwarmSetLocalSizes(*sw, 0, 1024));
  for (PetscInt k = 0; k < SPH_FIELD_COUNT; k++) { // the swarm's own field must be what the list says
    const ParticleFieldInfo *fi = &ParticleFieldList[k];
    PetscInt                 bs;
    PetscDataType            type;
    void                    *data;
    if (!(fi->flags & FIELD_SWARM_PID)) continue;
    PetscCall(DMSwarmGetField(*sw, fi->field, &bs, &type, &data));
    PetscCall(DMSwarmRestoreField(*sw, fi->field, &bs, &type, &data));
    PetscCheck(bs == fi->bs && type == fi->type, comm, PETSC_ERR_SUP, "DMSwarm's field %s has %" PetscInt_FMT " components of type %s, field %s needs %" PetscInt_FMT " of type %s", fi->field, bs, PetscDataTypes[type], fi->name, fi->bs, PetscDataTypes[fi->type]);
  }
  // The swarm remembers which fields it has: the mask itself is the container's pointer.
  PetscCall(PetscContainerCreate(comm, &c));
  PetscCall(PetscContainerSetPointer(c, (void *)(intptr_t)(uses | (dim == 2 ? USES_DIM2 : 0))));
  PetscCall(PetscObjectCompose((PetscObject)*sw, USES_KEY, (PetscObject)c));
  PetscCall(PetscContainerDestroy(&c));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode ParticlesUses(DM sw, int *uses, StateLayout *lay = NULL)
{
  PetscContainer c;
  void          *p;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectQuery((PetscObject)sw, USES_KEY, (PetscObject *)&c));
  PetscCheck(c, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "the swarm was not made by ParticlesCreate");
  PetscCall(PetscContainerGetPointer(c, &p));
  *uses = (int)(intptr_t)p & ~USES_DIM2;
  if (lay) *lay = StateLayoutOf((int)(intptr_t)p & USES_DIM2 ? 2 : 3);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ParticlesHasField(DM sw, PetscInt k, PetscBool *has)
{
  int uses = 0;

  PetscFunctionBeginUser;
  PetscCall(ParticlesUses(sw, &uses));
  *has = (PetscBool)FieldUsed(k, uses);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The field's index in ParticleFieldList, from its member's name.
enum {
#define SPH_FIELD_INDEX(member, name, bs, ctype, ptype, flags) FIELD_INDEX_##member,
  SPH_PARTICLE_FIELDS(SPH_FIELD_INDEX)
#undef SPH_FIELD_INDEX
};

PetscErrorCode ParticlesLayout(DM sw, StateLayout *lay)
{
  int uses;

  PetscFunctionBeginUser;
  PetscCall(ParticlesUses(sw, &uses, lay));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ParticlesGetFields(DM sw, ParticleFields *f)
{
  int uses = 0;

  PetscFunctionBeginUser;
  PetscCall(ParticlesUses(sw, &uses, &f->lay));
  PetscCall(DMSwarmGetLocalSize(sw, &f->n));
#define SPH_FIELD_GET(member, name, bs, ctype, ptype, flags) \
  f->member = NULL; \
  if (FieldUsed(FIELD_INDEX_##member, uses)) PetscCall(DMSwarmGetField(sw, SPH_FIELD_SWARM_NAME(name, flags), NULL, NULL, (void **)&f->member));
  SPH_PARTICLE_FIELDS(SPH_FIELD_GET)
#undef SPH_FIELD_GET
  PetscCall(DMSwarmGetField(sw, DMSwarmField_rank, NULL, NULL, (void **)&f->rank));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ParticlesRestoreFields(DM sw, ParticleFields *f)
{
  PetscFunctionBeginUser;
#define SPH_FIELD_RESTORE(member, name, bs, ctype, ptype, flags) \
  if (f->member) PetscCall(DMSwarmRestoreField(sw, SPH_FIELD_SWARM_NAME(name, flags), NULL, NULL, (void **)&f->member));
  SPH_PARTICLE_FIELDS(SPH_FIELD_RESTORE)
#undef SPH_FIELD_RESTORE
  PetscCall(DMSwarmRestoreField(sw, DMSwarmField_rank, NULL, NULL, (void **)&f->rank));
  PetscFunctionReturn(PETSC_SUCCESS);
}

void ParticlesZero(ParticleFields *f, PetscInt i)
{
#define SPH_FIELD_ZERO(member, name, bs, ctype, ptype, flags) \
  if (f->member) \
    for (PetscInt c = 0, b = FieldBs(bs, f->lay); c < b; c++) f->member[b * i + c] = 0;
  SPH_PARTICLE_FIELDS(SPH_FIELD_ZERO)
#undef SPH_FIELD_ZERO
  f->rank[i] = 0;
}

PetscErrorCode StateCreate(MPI_Comm comm, PetscInt dim, int uses, State *st)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(st, sizeof(*st)));
  st->comm = comm;
  st->lay  = StateLayoutOf(dim);
  PetscCall(ParticlesCreate(comm, dim, uses, &st->sw));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode StateFree(State *st)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(st->xref));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode StateDestroy(State *st)
{
  PetscFunctionBeginUser;
  PetscCall(StateFree(st));
  PetscCall(VecDestroy(&st->U));
  PetscCall(DMDestroy(&st->sw));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode StateReserve(State *st)
{
  PetscInt n;

  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(st->sw, &n));
  if (!StateGrow(n, &st->cap)) PetscFunctionReturn(PETSC_SUCCESS);
  const PetscInt cap = st->cap;
  PetscCall(StateFree(st));
  PetscCall(PetscMalloc1(st->lay.dim * cap, &st->xref));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// a[i] = a_old[perm[i]] for an array of n records of bs items of type T, one component at a
// time through work (n items of T).
template <class T>
static void PermuteArray(T *a, PetscInt n, PetscInt bs, const PetscInt perm[], void *work)
{
  T *w = (T *)work;
  for (PetscInt c = 0; c < bs; c++) {
    for (PetscInt i = 0; i < n; i++) w[i] = a[perm[i] * bs + c];
    for (PetscInt i = 0; i < n; i++) a[i * bs + c] = w[i];
  }
}

PetscErrorCode StateSort(State *st, PetscInt64 keys[], PetscInt perm[])
{
  ParticleFields f;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetFields(st->sw, &f));
  for (PetscInt i = 0; i < f.n; i++) perm[i] = i;
  const PetscInt64 *gid = f.gid;
  std::sort(perm, perm + f.n, [&](PetscInt a, PetscInt b) { return keys[a] != keys[b] ? keys[a] < keys[b] : gid[a] < gid[b]; });
#define SPH_FIELD_PERMUTE(member, name, bs, ctype, ptype, flags) \
  if (f.member) PermuteArray(f.member, f.n, FieldBs(bs, f.lay), perm, keys);
  SPH_PARTICLE_FIELDS(SPH_FIELD_PERMUTE)
#undef SPH_FIELD_PERMUTE
  PermuteArray(f.rank, f.n, 1, perm, keys); // the keys are spent from here on
  PetscCall(ParticlesRestoreFields(st->sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode StateFromSwarm(State *st, PetscBool *resized)
{
  ParticleFields f;
  PetscInt       n, nold = -1;
  PetscBool      same;

  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(st->sw, &n));
  PetscCheck(n <= st->cap, PETSC_COMM_SELF, PETSC_ERR_PLIB, "StateFromSwarm: %" PetscInt_FMT " particles, room for %" PetscInt_FMT " (StateReserve first)", n, st->cap);
  if (st->U) PetscCall(VecGetLocalSize(st->U, &nold));
  same = (PetscBool)(nold == st->lay.dof * n);
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &same, 1, MPIU_BOOL, MPI_LAND, st->comm));
  PetscCall(ParticlesGetFields(st->sw, &f));
  // U is the swarm's state field: placed anew on it, since a migration may have moved it.
  if (!same) {
    PetscCall(VecDestroy(&st->U));
    PetscCall(VecCreateMPIWithArray(st->comm, st->lay.dof, st->lay.dof * n, PETSC_DETERMINE, f.u, &st->U));
    PetscCall(PetscObjectSetName((PetscObject)st->U, "state"));
    st->placed = PETSC_FALSE;
  } else {
    if (st->placed) PetscCall(VecResetArray(st->U));
    PetscCall(VecPlaceArray(st->U, f.u));
    st->placed = PETSC_TRUE;
  }
  for (PetscInt i = 0; i < n; i++)
    for (PetscInt d = 0; d < st->lay.dim; d++) st->xref[st->lay.dim * i + d] = (float)f.u[st->lay.dof * i + d];
  st->gid   = f.gid;
  st->kind  = f.kind;
  st->group = f.group;
  st->m     = f.m;
  st->x0    = f.x0;
  PetscCall(ParticlesRestoreFields(st->sw, &f));
  st->n    = n;
  *resized = (PetscBool)!same;
  PetscFunctionReturn(PETSC_SUCCESS);
}
