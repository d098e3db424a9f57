#include "sph/particles.h"
#include <cstring>

PetscErrorCode ParticlesCreate(MPI_Comm comm, DM *sw)
{
  PetscFunctionBeginUser;
  PetscCall(DMCreate(comm, sw));
  PetscCall(DMSetType(*sw, DMSWARM));
  PetscCall(PetscObjectSetName((PetscObject)*sw, "particles"));
  PetscCall(DMSetDimension(*sw, 3));
  // BASIC, not PIC: migration is driven by the rank field we compute (see DESIGN.md).
  PetscCall(DMSwarmSetType(*sw, DMSWARM_BASIC));
  PetscCall(DMSwarmInitializeFieldRegister(*sw));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_X, 3, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_V, 3, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_RHO, 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_P, 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_M, 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_KIND, 1, PETSC_INT));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_GROUP, 1, PETSC_INT));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_GID, 1, PETSC_INT64));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_X0, 3, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_GHOST, 3, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, FIELD_PREV, 4, PETSC_REAL));
  PetscCall(DMSwarmFinalizeFieldRegister(*sw));
  PetscCall(DMSwarmSetLocalSizes(*sw, 0, 1024));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ParticlesGetFields(DM sw, ParticleFields *f)
{
  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(sw, &f->n));
  PetscCall(DMSwarmGetField(sw, FIELD_X, NULL, NULL, (void **)&f->x));
  PetscCall(DMSwarmGetField(sw, FIELD_V, NULL, NULL, (void **)&f->v));
  PetscCall(DMSwarmGetField(sw, FIELD_RHO, NULL, NULL, (void **)&f->rho));
  PetscCall(DMSwarmGetField(sw, FIELD_P, NULL, NULL, (void **)&f->p));
  PetscCall(DMSwarmGetField(sw, FIELD_M, NULL, NULL, (void **)&f->m));
  PetscCall(DMSwarmGetField(sw, FIELD_KIND, NULL, NULL, (void **)&f->kind));
  PetscCall(DMSwarmGetField(sw, FIELD_GROUP, NULL, NULL, (void **)&f->group));
  PetscCall(DMSwarmGetField(sw, FIELD_GID, NULL, NULL, (void **)&f->gid));
  PetscCall(DMSwarmGetField(sw, FIELD_X0, NULL, NULL, (void **)&f->x0));
  PetscCall(DMSwarmGetField(sw, FIELD_GHOST, NULL, NULL, (void **)&f->ghost));
  PetscCall(DMSwarmGetField(sw, FIELD_PREV, NULL, NULL, (void **)&f->prev));
  PetscCall(DMSwarmGetField(sw, DMSwarmField_rank, NULL, NULL, (void **)&f->rank));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ParticlesRestoreFields(DM sw, ParticleFields *f)
{
  PetscFunctionBeginUser;
  PetscCall(DMSwarmRestoreField(sw, FIELD_X, NULL, NULL, (void **)&f->x));
  PetscCall(DMSwarmRestoreField(sw, FIELD_V, NULL, NULL, (void **)&f->v));
  PetscCall(DMSwarmRestoreField(sw, FIELD_RHO, NULL, NULL, (void **)&f->rho));
  PetscCall(DMSwarmRestoreField(sw, FIELD_P, NULL, NULL, (void **)&f->p));
  PetscCall(DMSwarmRestoreField(sw, FIELD_M, NULL, NULL, (void **)&f->m));
  PetscCall(DMSwarmRestoreField(sw, FIELD_KIND, NULL, NULL, (void **)&f->kind));
  PetscCall(DMSwarmRestoreField(sw, FIELD_GROUP, NULL, NULL, (void **)&f->group));
  PetscCall(DMSwarmRestoreField(sw, FIELD_GID, NULL, NULL, (void **)&f->gid));
  PetscCall(DMSwarmRestoreField(sw, FIELD_X0, NULL, NULL, (void **)&f->x0));
  PetscCall(DMSwarmRestoreField(sw, FIELD_GHOST, NULL, NULL, (void **)&f->ghost));
  PetscCall(DMSwarmRestoreField(sw, FIELD_PREV, NULL, NULL, (void **)&f->prev));
  PetscCall(DMSwarmRestoreField(sw, DMSwarmField_rank, NULL, NULL, (void **)&f->rank));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// a[i] = a_old[perm[i]] for an array of n records of bs items of type T, through work.
template <class T>
static void PermuteArray(T *a, PetscInt n, PetscInt bs, const PetscInt perm[], T *work)
{
  for (PetscInt i = 0; i < n; i++)
    for (PetscInt c = 0; c < bs; c++) work[i * bs + c] = a[perm[i] * bs + c];
  std::memcpy(a, work, sizeof(T) * n * bs);
}

PetscErrorCode ParticlesPermute(DM sw, const PetscInt perm[], PetscReal work[], PetscInt64 iwork[])
{
  ParticleFields f;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetFields(sw, &f));
  PermuteArray(f.x, f.n, 3, perm, work);
  PermuteArray(f.v, f.n, 3, perm, work);
  PermuteArray(f.rho, f.n, 1, perm, work);
  PermuteArray(f.p, f.n, 1, perm, work);
  PermuteArray(f.m, f.n, 1, perm, work);
  PermuteArray(f.x0, f.n, 3, perm, work);
  PermuteArray(f.ghost, f.n, 3, perm, work);
  PermuteArray(f.prev, f.n, 4, perm, work);
  PermuteArray(f.gid, f.n, 1, perm, iwork);
  static_assert(sizeof(PetscInt) <= sizeof(PetscInt64), "PetscInt must fit the integer work array");
  PermuteArray(f.kind, f.n, 1, perm, (PetscInt *)iwork);
  PermuteArray(f.group, f.n, 1, perm, (PetscInt *)iwork);
  PermuteArray(f.rank, f.n, 1, perm, (PetscInt *)iwork);
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}
