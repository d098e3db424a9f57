// Reading the options of a named object (object_options.h).
#include "sph/object_options.h"
#include "sph/errors.h"
#include <cctype>
#include <cmath>

// For messages: the object's name (the options prefix without its trailing '_') and the
// option's full name, e.g. "paddle" and "-paddle_period".
typedef struct {
  char object[64], option[128];
} OptionNames;

static PetscErrorCode GetNames(const PetscOptionItems *PetscOptionsObject, const char opt[], OptionNames *nm)
{
  const char *p = PetscOptionsObject->prefix ? PetscOptionsObject->prefix : "";
  size_t      n;

  PetscFunctionBeginUser;
  PetscCall(PetscStrncpy(nm->object, p, sizeof(nm->object)));
  PetscCall(PetscStrlen(nm->object, &n));
  if (n > 0 && nm->object[n - 1] == '_') nm->object[n - 1] = 0;
  PetscCall(PetscSNPrintf(nm->option, sizeof(nm->option), "-%s%s", p, opt + 1));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ObjectOptionsVector(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], PetscInt dim, SpaceLayout layout, PetscReal v[], PetscBool required, PetscBool unit, PetscBool *given)
{
  OptionNames    nm;
  const PetscInt n = SpaceItemSize(3, layout);
  PetscInt       got;
  PetscBool      set;

  PetscFunctionBeginUser;
  PetscCall(GetNames(PetscOptionsObject, opt, &nm));
  PetscCall(SpaceOptionsArray(PetscOptionsObject, opt, text, dim, layout, 1, PETSC_TRUE, v, &got, &set));
  if (given) *given = set;
  PetscCheck(set || !required, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: %s is required: %s", nm.object, nm.option, text);
  if (unit) {
    PetscReal norm = 0;
    for (PetscInt d = 0; d < n; d++) norm += v[d] * v[d];
    norm = std::sqrt(norm);
    PetscCheck(norm > 0, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: %s is a direction and must not be zero", nm.object, nm.option);
    for (PetscInt d = 0; d < n; d++) v[d] /= norm;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ObjectOptionsReal(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], PetscReal *v, PetscBool required, ObjectRealRange range)
{
  OptionNames nm;
  PetscBool   set;

  PetscFunctionBeginUser;
  PetscCall(GetNames(PetscOptionsObject, opt, &nm));
  PetscCall(PetscOptionsReal(opt, text, NULL, *v, v, &set));
  PetscCheck(set || !required, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: %s is required: %s", nm.object, nm.option, text);
  PetscCheck(range != OBJECT_REAL_POSITIVE || *v > 0, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: %s %g must be positive", nm.object, nm.option, (double)*v);
  PetscCheck(range != OBJECT_REAL_NONNEGATIVE || *v >= 0, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: %s %g must not be negative", nm.object, nm.option, (double)*v);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ObjectOptionsChoice(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], const char *const list[], PetscInt n, PetscInt *value, PetscBool required)
{
  OptionNames nm;
  char        str[256], choices[256] = "";
  PetscBool   set, found;

  PetscFunctionBeginUser;
  PetscCall(GetNames(PetscOptionsObject, opt, &nm));
  PetscCall(PetscOptionsString(opt, text, NULL, list[*value], str, sizeof(str), &set));
  PetscCheck(set || !required, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: %s is required: %s", nm.object, nm.option, text);
  if (!set) PetscFunctionReturn(PETSC_SUCCESS); // keeps the default
  PetscCall(PetscEListFind(n, list, str, value, &found));
  if (!found) {
    for (PetscInt i = 0; i < n; i++) {
      PetscCall(PetscStrlcat(choices, i ? ", " : "", sizeof(choices)));
      PetscCall(PetscStrlcat(choices, list[i], sizeof(choices)));
    }
    SETERRQ(PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: unknown %s %s (choose %s)", nm.object, nm.option, str, choices);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ObjectCheckName(MPI_Comm comm, const char list[], const char name[])
{
  size_t len;

  PetscFunctionBeginUser;
  PetscCall(PetscStrlen(name, &len));
  PetscCheck(len > 0 && len < OBJECT_NAME_LEN, comm, SPH_ERR_INPUT, "%s: object name '%s' must have 1 to %d characters", list, name, OBJECT_NAME_LEN - 1);
  PetscCheck(std::isalpha((unsigned char)name[0]), comm, SPH_ERR_INPUT, "%s: object name '%s' must start with a letter (it prefixes the object's options)", list, name);
  for (size_t c = 0; c < len; c++) PetscCheck(std::isalnum((unsigned char)name[c]) || name[c] == '_', comm, SPH_ERR_INPUT, "%s: object name '%s' may hold only letters, digits and '_'", list, name);
  PetscFunctionReturn(PETSC_SUCCESS);
}

