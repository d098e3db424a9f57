#pragma once
// Reading the options of a named object (a geometry object, an inlet, an outlet: prefix
// "NAME_"), between PetscOptionsBegin/End. Errors name the object, the option and the value.
#include <petscsys.h>
#include "sph/compat.h"
#include "sph/space.h"

#define OBJECT_NAME_LEN 64

// One item of the layout (space.h) in dimension dim, into v in its 3D form; unit: normalised (an
// error if zero); given (may be NULL): it was set.
PetscErrorCode ObjectOptionsVector(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], PetscInt dim, SpaceLayout layout, PetscReal v[], PetscBool required, PetscBool unit, PetscBool *given);
// A real in the given range (an error outside it).
typedef enum { OBJECT_REAL_ANY, OBJECT_REAL_POSITIVE, OBJECT_REAL_NONNEGATIVE } ObjectRealRange;
PetscErrorCode ObjectOptionsReal(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], PetscReal *v, PetscBool required, ObjectRealRange range);
// One of list[0..n-1] (a PETSc enum list works); *value is the default and the result.
PetscErrorCode ObjectOptionsChoice(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], const char *const list[], PetscInt n, PetscInt *value, PetscBool required);
// A name given in option list (e.g. "-sph_objects") that prefixes options: 1 to
// OBJECT_NAME_LEN - 1 letters, digits or '_', starting with a letter.
PetscErrorCode ObjectCheckName(MPI_Comm comm, const char list[], const char name[]);
