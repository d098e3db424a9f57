// Body forces: options of the central gravity and the damping zone (the uniform gravity is read
// by the physics).
#include "sph/bodyforce.h"
#include "sph/errors.h"
#include "sph/space.h"

PetscErrorCode BodyForceSetFromOptions(MPI_Comm comm, const Physics *ph, BodyForceParams *bf)
{
  PetscInt  nc, nz;
  PetscReal zone[6];
  PetscBool set, setz, setr;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(bf, sizeof(*bf)));
  bf->rmin = ph->kernel.support;
  PetscOptionsBegin(comm, NULL, "Body force options", NULL);
  PetscCall(PetscOptionsReal("-sph_central_gravity", "Central gravity G [m^3/s^2]: acceleration -G (x - c)/max(r, rmin)^3 towards -sph_central_point, added to -sph_gravity (0: off)", NULL, bf->G, &bf->G, NULL));
  PetscCall(SpaceOptionsArray(PetscOptionsObject, "-sph_central_point", "Centre c of the central gravity x,y,z [m] (default 0,0,0)", ph->dim, SPACE_POINTS, 1, PETSC_TRUE, bf->c, &nc, &set));
  PetscCall(PetscOptionsReal("-sph_central_rmin", "Radius inside which the central pull falls linearly to 0 at the centre [m] (default: the kernel support, 2h for the cubic spline)", NULL, bf->rmin, &bf->rmin, NULL));
  bf->damp_rate = 10;
  PetscCall(SpaceOptionsArray(PetscOptionsObject, "-sph_damping_zone", "Damping zone x0,y0,z0,x1,y1,z1 [m]: from the plane through x0 normal to x1 - x0, a drag -sigma v whose rate grows as sigma_max s^2 to sigma_max at x1 and stays there beyond (s: the distance from the plane over |x1 - x0|) (default: none)", ph->dim, SPACE_POINTS, 2, PETSC_TRUE, zone, &nz, &setz));
  PetscCall(PetscOptionsReal("-sph_damping_rate", "Largest rate sigma_max of the damping zone [1/s]", NULL, bf->damp_rate, &bf->damp_rate, &setr));
  PetscOptionsEnd();
  PetscCheck(bf->damp_rate >= 0, comm, SPH_ERR_INPUT, "-sph_damping_rate %g must not be negative", (double)bf->damp_rate);
  PetscCheck(setz || !setr, comm, SPH_ERR_INPUT, "-sph_damping_rate %g is given without -sph_damping_zone", (double)bf->damp_rate);
  if (setz) {
    const PetscReal L2 = PetscSqr(zone[3] - zone[0]) + PetscSqr(zone[4] - zone[1]) + PetscSqr(zone[5] - zone[2]);
    PetscCheck(L2 > 0, comm, SPH_ERR_INPUT, "-sph_damping_zone: its start (%g, %g, %g) and end must differ", (double)zone[0], (double)zone[1], (double)zone[2]);
    for (PetscInt d = 0; d < 3; d++) {
      bf->damp_x0[d] = zone[d];
      bf->damp_e[d]  = (zone[3 + d] - zone[d]) / L2;
    }
  } else bf->damp_rate = 0;
  PetscCheck(bf->G >= 0, comm, SPH_ERR_INPUT, "-sph_central_gravity %g must not be negative", (double)bf->G);
  PetscCheck(bf->rmin > 0, comm, SPH_ERR_INPUT, "-sph_central_rmin %g must be positive", (double)bf->rmin);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodyForceView(const BodyForceParams *bf, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  if (bf->G != 0.0) PetscCall(PetscViewerASCIIPrintf(viewer, "body force: central gravity G %g m^3/s^2 towards (%g, %g, %g) m, bounded inside rmin %g m (at most %g m/s^2)\n", (double)bf->G, (double)bf->c[0], (double)bf->c[1], (double)bf->c[2], (double)bf->rmin, (double)(bf->G / (bf->rmin * bf->rmin))));
  if (bf->damp_rate > 0) {
    const PetscReal L2 = 1 / (PetscSqr(bf->damp_e[0]) + PetscSqr(bf->damp_e[1]) + PetscSqr(bf->damp_e[2])); // |e| = 1/L
    PetscCall(PetscViewerASCIIPrintf(viewer, "body force: damping zone from (%g, %g, %g) m to (%g, %g, %g) m (%g m long), rate up to %g 1/s\n", (double)bf->damp_x0[0], (double)bf->damp_x0[1], (double)bf->damp_x0[2], (double)(bf->damp_x0[0] + L2 * bf->damp_e[0]), (double)(bf->damp_x0[1] + L2 * bf->damp_e[1]), (double)(bf->damp_x0[2] + L2 * bf->damp_e[2]), (double)std::sqrt(L2), (double)bf->damp_rate));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
