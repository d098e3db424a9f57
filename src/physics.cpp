#include "sph/physics.h"

PetscErrorCode PhysicsSetFromOptions(Physics *ph, PetscReal h, PetscReal Hmax)
{
  PetscInt  ng = 3;
  PetscBool set;

  PetscFunctionBeginUser;
  ph->rho0     = 1000.0;
  ph->c0       = 0.0;
  ph->gamma    = 7.0;
  ph->g[0]     = 0.0;
  ph->g[1]     = 0.0;
  ph->g[2]     = -9.81;
  ph->alpha    = 0.1;
  ph->beta     = 0.0;
  ph->eps_xsph = 0.25;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Physics options", NULL);
  PetscCall(PetscOptionsReal("-sph_rho0", "Reference density [kg/m^3]", NULL, ph->rho0, &ph->rho0, NULL));
  PetscCall(PetscOptionsReal("-sph_c0", "Reference speed of sound [m/s] (default: 10 sqrt(|g| Hmax))", NULL, ph->c0, &ph->c0, &set));
  PetscCall(PetscOptionsReal("-sph_gamma", "Exponent of the Tait equation of state", NULL, ph->gamma, &ph->gamma, NULL));
  PetscCall(PetscOptionsRealArray("-sph_gravity", "Body acceleration gx,gy,gz [m/s^2] (default 0,0,-9.81)", NULL, ph->g, &ng, NULL));
  PetscCall(PetscOptionsReal("-sph_alpha", "Artificial viscosity alpha (Monaghan)", NULL, ph->alpha, &ph->alpha, NULL));
  PetscCall(PetscOptionsReal("-sph_beta", "Artificial viscosity beta (Monaghan)", NULL, ph->beta, &ph->beta, NULL));
  PetscCall(PetscOptionsReal("-sph_xsph", "XSPH coefficient epsilon (0 disables)", NULL, ph->eps_xsph, &ph->eps_xsph, NULL));
  PetscOptionsEnd();
  PetscCheck(ph->rho0 > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-sph_rho0 %g must be positive", (double)ph->rho0);
  PetscCheck(ph->gamma > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-sph_gamma %g must be positive", (double)ph->gamma);
  PetscCheck(ph->alpha >= 0 && ph->beta >= 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-sph_alpha %g and -sph_beta %g must not be negative", (double)ph->alpha, (double)ph->beta);
  PetscCheck(ph->eps_xsph >= 0 && ph->eps_xsph <= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-sph_xsph %g must be in [0, 1]", (double)ph->eps_xsph);
  if (!set) {
    const PetscReal gmag = std::sqrt(ph->g[0] * ph->g[0] + ph->g[1] * ph->g[1] + ph->g[2] * ph->g[2]);
    ph->c0               = 10.0 * std::sqrt(gmag * Hmax);
  }
  PetscCheck(ph->c0 > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "speed of sound c0 = %g must be positive: set -sph_c0 (with no gravity it has no default)", (double)ph->c0);
  ph->B    = ph->rho0 * ph->c0 * ph->c0 / ph->gamma;
  ph->eta2 = 0.01 * h * h;
  PetscCall(KernelSetUp(&ph->kernel, KERNEL_CUBIC, h));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode PhysicsView(const Physics *ph, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer, "physics: rho0 %g kg/m^3, c0 %g m/s, gamma %g, B %g Pa, g (%g, %g, %g) m/s^2\n", (double)ph->rho0, (double)ph->c0, (double)ph->gamma, (double)ph->B, (double)ph->g[0], (double)ph->g[1], (double)ph->g[2]));
  PetscCall(PetscViewerASCIIPrintf(viewer, "         artificial viscosity alpha %g beta %g, XSPH eps %g, kernel %s h %g m\n", (double)ph->alpha, (double)ph->beta, (double)ph->eps_xsph, KernelTypes[ph->kernel.type], (double)ph->kernel.h));
  PetscFunctionReturn(PETSC_SUCCESS);
}
