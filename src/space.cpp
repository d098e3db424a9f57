// The dimension of the run and the 2D forms of the options (space.h).
#include "sph/space.h"
#include "sph/errors.h"
#include <vector>

PetscErrorCode SpaceSetFromOptions(MPI_Comm comm, PetscInt *dim)
{
  PetscFunctionBeginUser;
  *dim = 3;
  PetscOptionsBegin(comm, NULL, "Space options", NULL);
  PetscCall(PetscOptionsInt("-sph_dim", "Dimension: 3, or 2 (the x-z plane, gravity along -z; points are given as x,z, boxes as xmin,zmin,xmax,zmax; masses and forces are per unit width)", NULL, *dim, dim, NULL));
  PetscOptionsEnd();
  PetscCheck(*dim == 2 || *dim == 3, comm, SPH_ERR_INPUT, "-sph_dim %" PetscInt_FMT ": the dimension is 2 or 3", *dim);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscInt SpaceItemSize(PetscInt dim, SpaceLayout layout)
{
  switch (layout) {
  case SPACE_POINTS: return dim;
  case SPACE_BOX: return 2 * dim;
  case SPACE_HPOINTS: return dim - 1;
  case SPACE_HBOX: return 2 * (dim - 1);
  }
  return 0;
}

const char *SpaceItemForm(PetscInt dim, SpaceLayout layout)
{
  static const char *const form[2][4] = {{"x,z", "xmin,zmin,xmax,zmax", "x", "xmin,xmax"}, {"x,y,z", "xmin,ymin,zmin,xmax,ymax,zmax", "x,y", "xmin,ymin,xmax,ymax"}};
  return form[dim == 3][layout];
}

// The n items of the 2D form in u into their 3D form in v (from the last item back, so that
// u may be v).
static void Expand2D(SpaceLayout layout, PetscInt n, const PetscReal u[], PetscReal v[])
{
  const PetscReal W = SPACE_HALF_WIDTH;
  for (PetscInt k = n - 1; k >= 0; k--) {
    const PetscReal *a = &u[k * SpaceItemSize(2, layout)];
    PetscReal        b[6];
    switch (layout) {
    case SPACE_POINTS: b[0] = a[0], b[1] = 0, b[2] = a[1]; break;
    case SPACE_BOX: b[0] = a[0], b[1] = -W, b[2] = a[1], b[3] = a[2], b[4] = W, b[5] = a[3]; break;
    case SPACE_HPOINTS: b[0] = a[0], b[1] = 0; break;
    case SPACE_HBOX: b[0] = a[0], b[1] = -W, b[2] = a[1], b[3] = W; break;
    }
    const PetscInt m = SpaceItemSize(3, layout);
    for (PetscInt d = 0; d < m; d++) v[k * m + d] = b[d];
  }
}

PetscErrorCode SpaceOptionsArray(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], PetscInt dim, SpaceLayout layout, PetscInt nmax, PetscBool exact, PetscReal v[], PetscInt *n, PetscBool *set)
{
  const PetscInt         m = SpaceItemSize(dim, layout), room = nmax * SpaceItemSize(3, layout);
  const char            *p = PetscOptionsObject->prefix ? PetscOptionsObject->prefix : "";
  std::vector<PetscReal> u(v, v + room); // one more than fits, so that too many values are seen
  u.push_back(0);
  PetscInt got = room + 1;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsRealArray(opt, text, NULL, u.data(), &got, set));
  *n = 0;
  if (!*set) PetscFunctionReturn(PETSC_SUCCESS);
  const bool fits = got > 0 && got % m == 0 && (exact ? got == nmax * m : got <= nmax * m);
  if (!fits) {
    char what[96];
    if (exact && nmax == 1) PetscCall(PetscSNPrintf(what, sizeof(what), "%s (%" PetscInt_FMT " values", SpaceItemForm(dim, layout), m));
    else PetscCall(PetscSNPrintf(what, sizeof(what), "%s %" PetscInt_FMT " of %s (%" PetscInt_FMT " values each", exact ? "exactly" : "1 to", nmax, SpaceItemForm(dim, layout), m));
    char obj[80] = "";
    if (p[0]) { // an object's option: name it, as ObjectOptions* do
      PetscCall(PetscSNPrintf(obj, sizeof(obj), "object %s: ", p));
      size_t len;
      PetscCall(PetscStrlen(obj, &len));
      if (len > 3 && obj[len - 3] == '_') obj[len - 3] = ':', obj[len - 2] = ' ', obj[len - 1] = 0;
    }
    SETERRQ(PetscOptionsObject->comm, SPH_ERR_INPUT, "%s-%s%s takes %s%s), got %" PetscInt_FMT " values", obj, p, opt + 1, what, dim == 2 ? " with -sph_dim 2: y is left out" : "", got);
  }
  *n = got / m;
  if (dim == 2) Expand2D(layout, *n, u.data(), v);
  else PetscCall(PetscArraycpy(v, u.data(), got));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SpaceCheckNot2D(MPI_Comm comm, PetscInt dim, const char prefix[], const char opt[], const char why[])
{
  PetscBool has;

  PetscFunctionBeginUser;
  if (dim != 2) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscOptionsHasName(NULL, prefix, opt, &has));
  PetscCheck(!has, comm, SPH_ERR_INPUT, "-%s%s is not an option with -sph_dim 2: %s", prefix ? prefix : "", opt + 1, why);
  PetscFunctionReturn(PETSC_SUCCESS);
}
