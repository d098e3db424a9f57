// The options of a floating body (floating.h).
#include "sph/floating.h"
#include "sph/errors.h"
#include "sph/object_options.h"
#include <cmath>
#include <cstring>

static const char *const DofNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

// -NAME_fix: a comma-separated list of DofNames.
static PetscErrorCode FixOptions(PetscOptionItems *PetscOptionsObject, const char name[], PetscInt dim, PetscBool fix[6])
{
  const char *prefix = PetscOptionsObject->prefix;
  char       *list[6];
  PetscInt    n = 6;
  PetscBool   set;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsStringArray("-fix", "Degrees of freedom held: any of x,y,z,rx,ry,rz (default none; in 2D y,rx,rz always)", NULL, list, &n, &set));
  for (PetscInt k = 0; k < 6; k++) fix[k] = (PetscBool)(dim == 2 && (k == 1 || k == 3 || k == 5));
  if (!set) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt i = 0; i < n; i++) {
    PetscInt k = 0;
    while (k < 6 && std::strcmp(list[i], DofNames[k])) k++;
    PetscCheck(k < 6, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: -%sfix: unknown degree of freedom '%s' (choose from x, y, z, rx, ry, rz)", name, prefix, list[i]);
    fix[k] = PETSC_TRUE;
    PetscCall(PetscFree(list[i]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// -NAME_inertia: six values (2D: one) into the symmetric matrix I, which must be positive definite.
static PetscErrorCode InertiaOptions(PetscOptionItems *PetscOptionsObject, const char name[], PetscInt dim, PetscReal I[9], PetscBool *set)
{
  const char *prefix = PetscOptionsObject->prefix;
  PetscReal   v[7];
  PetscInt    n = 7;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsRealArray("-inertia", dim == 3 ? "Inertia tensor about the centre of mass ixx,iyy,izz,ixy,ixz,iyz [kg m^2] (default: from the particles)" : "Moment of inertia about the y axis through the centre of mass [kg m^2 per m] (default: from the particles)", NULL, v, &n, set));
  if (!*set) PetscFunctionReturn(PETSC_SUCCESS);
  const PetscInt want = dim == 3 ? 6 : 1;
  PetscCheck(n == want, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: -%sinertia takes %" PetscInt_FMT " value%s (%s), not %" PetscInt_FMT, name, prefix, want, want > 1 ? "s" : "", dim == 3 ? "ixx,iyy,izz,ixy,ixz,iyz" : "iyy", n);
  if (dim == 2) {
    const PetscReal J[9] = {1, 0, 0, 0, v[0], 0, 0, 0, 1}; // only iyy acts in the plane
    PetscCall(PetscArraycpy(I, J, 9));
  } else {
    const PetscReal J[9] = {v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]};
    PetscCall(PetscArraycpy(I, J, 9));
  }
  // Positive definite: the leading minors (Sylvester).
  const PetscReal m1 = I[0], m2 = I[0] * I[4] - I[1] * I[3];
  const PetscReal m3 = I[0] * (I[4] * I[8] - I[5] * I[7]) - I[1] * (I[3] * I[8] - I[5] * I[6]) + I[2] * (I[3] * I[7] - I[4] * I[6]);
  PetscCheck(m1 > 0 && m2 > 0 && m3 > 0, PetscOptionsObject->comm, SPH_ERR_INPUT, "object %s: -%sinertia is not positive definite (singular or negative): a body's inertia tensor must be", name, prefix);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode FloatingSetFromOptions(MPI_Comm comm, const char name[], PetscInt dim, FloatingParams *fp)
{
  char      prefix[80];
  PetscBool dset, mset;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(fp, sizeof(*fp)));
  PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", name));
  PetscOptionsBegin(comm, prefix, "Floating body (-NAME_motion floating)", NULL);
  PetscCall(PetscOptionsReal("-density", "Density of the floating body [kg/m^3] (required unless -NAME_mass)", NULL, fp->density, &fp->density, &dset));
  PetscCall(PetscOptionsReal("-mass", "Mass of the floating body [kg] (2D: per unit width) (required unless -NAME_density)", NULL, fp->mass, &fp->mass, &mset));
  PetscCheck(dset || mset, comm, SPH_ERR_INPUT, "object %s: a floating body needs -%sdensity or -%smass", name, prefix, prefix);
  PetscCheck(!(dset && mset), comm, SPH_ERR_INPUT, "object %s: give -%sdensity or -%smass, not both", name, prefix, prefix);
  PetscCheck(!dset || fp->density > 0, comm, SPH_ERR_INPUT, "object %s: -%sdensity %g must be positive", name, prefix, (double)fp->density);
  PetscCheck(!mset || fp->mass > 0, comm, SPH_ERR_INPUT, "object %s: -%smass %g must be positive", name, prefix, (double)fp->mass);
  PetscCall(ObjectOptionsVector(PetscOptionsObject, "-center_of_mass", "Centre of mass x,y,z [m] (default: the particles' centroid)", dim, SPACE_POINTS, fp->com, PETSC_FALSE, PETSC_FALSE, &fp->com_set));
  PetscCall(InertiaOptions(PetscOptionsObject, name, dim, fp->inertia, &fp->inertia_set));
  PetscCall(FixOptions(PetscOptionsObject, name, dim, fp->fix));
  PetscCall(ObjectOptionsVector(PetscOptionsObject, "-initial_velocity", "Velocity of the centre of mass at t = 0 vx,vy,vz [m/s] (default 0)", dim, SPACE_POINTS, fp->v0, PETSC_FALSE, PETSC_FALSE, NULL));
  if (dim == 3) PetscCall(ObjectOptionsVector(PetscOptionsObject, "-initial_omega", "Angular velocity at t = 0 wx,wy,wz [rad/s] (default 0)", dim, SPACE_POINTS, fp->w0, PETSC_FALSE, PETSC_FALSE, NULL));
  else PetscCall(ObjectOptionsReal(PetscOptionsObject, "-initial_omega", "Angular velocity about y at t = 0 [rad/s] (default 0)", &fp->w0[1], PETSC_FALSE, OBJECT_REAL_ANY));
  PetscOptionsEnd();
  for (PetscInt d = 0; d < 3; d++) {
    PetscCheck(!fp->fix[d] || fp->v0[d] == 0, comm, SPH_ERR_INPUT, "object %s: -%sinitial_velocity has a %c component, but -%sfix holds %s", name, prefix, (char)('x' + d), prefix, DofNames[d]);
    PetscCheck(!fp->fix[3 + d] || fp->w0[d] == 0, comm, SPH_ERR_INPUT, "object %s: -%sinitial_omega has a %c component, but -%sfix holds %s", name, prefix, (char)('x' + d), prefix, DofNames[3 + d]);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
