// Body forces: options of the central gravity (the uniform gravity is read by the physics).
#include "sph/bodyforce.h"

PetscErrorCode BodyForceSetFromOptions(MPI_Comm comm, const Physics *ph, BodyForceParams *bf)
{
  PetscInt  nc = 3;
  PetscBool set;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(bf, sizeof(*bf)));
  bf->rmin = ph->kernel.support;
  PetscOptionsBegin(comm, NULL, "Body force options", NULL);
  PetscCall(PetscOptionsReal("-sph_central_gravity", "Central gravity G [m^3/s^2]: acceleration -G (x - c)/max(r, rmin)^3 towards -sph_central_point, added to -sph_gravity (0: off)", NULL, bf->G, &bf->G, NULL));
  PetscCall(PetscOptionsRealArray("-sph_central_point", "Centre c of the central gravity x,y,z [m] (default 0,0,0)", NULL, bf->c, &nc, &set));
  PetscCall(PetscOptionsReal("-sph_central_rmin", "Radius inside which the central pull falls linearly to 0 at the centre [m] (default: the kernel support, 2h for the cubic spline)", NULL, bf->rmin, &bf->rmin, NULL));
  PetscOptionsEnd();
  PetscCheck(!set || nc == 3, comm, PETSC_ERR_ARG_WRONG, "-sph_central_point takes 3 values, got %" PetscInt_FMT, nc);
  PetscCheck(bf->G >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_central_gravity %g must not be negative", (double)bf->G);
  PetscCheck(bf->rmin > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_central_rmin %g must be positive", (double)bf->rmin);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodyForceView(const BodyForceParams *bf, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  if (bf->G != 0.0) PetscCall(PetscViewerASCIIPrintf(viewer, "body force: central gravity G %g m^3/s^2 towards (%g, %g, %g) m, bounded inside rmin %g m (at most %g m/s^2)\n", (double)bf->G, (double)bf->c[0], (double)bf->c[1], (double)bf->c[2], (double)bf->rmin, (double)(bf->G / (bf->rmin * bf->rmin))));
  PetscFunctionReturn(PETSC_SUCCESS);
}
