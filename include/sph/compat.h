#pragma once
// Version shims so sph builds on PETSc 3.18 and newer.
#include <petscsys.h>
#if PETSC_VERSION_LT(3, 19, 0)
  #define PETSC_SUCCESS ((PetscErrorCode)0)
#endif
