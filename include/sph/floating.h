#pragma once
// The options of a floating body: a wall object with -NAME_motion floating, which moves as a
// rigid body under gravity and the fluid's force and moment (bodies.h). Its mass from
//   -NAME_density rho_b (mass = rho_b N dp^3, in 2D per unit width rho_b N dp^2) or -NAME_mass;
// its centre of mass and inertia about it from its particles (each a cube, in 2D a square, of
// side dp) unless given:
//   -NAME_center_of_mass x,y,z   -NAME_inertia ixx,iyy,izz,ixy,ixz,iyz [kg m^2] (2D: iyy)
// -NAME_fix x,y,z,rx,ry,rz: degrees of freedom held (translations along, rotations about the
// axes; in 2D y, rx and rz are always held); -NAME_initial_velocity, -NAME_initial_omega: its
// motion at t = 0 (the centre of mass's velocity, the angular velocity).
#include <petscsys.h>
#include "sph/compat.h"

typedef struct {
  PetscReal density;    // [kg/m^3], 0 if -NAME_mass is given
  PetscReal mass;       // [kg] (2D: per unit width), 0 if -NAME_density is given
  PetscReal com[3];     // -NAME_center_of_mass [m]
  PetscBool com_set;
  PetscReal inertia[9]; // -NAME_inertia about the centre of mass [kg m^2], row-major
  PetscBool inertia_set;
  PetscBool fix[6];     // x, y, z, rx, ry, rz held
  PetscReal v0[3], w0[3];
} FloatingParams;

// Reads the options of floating object name (prefix "NAME_") in dimension dim.
PetscErrorCode FloatingSetFromOptions(MPI_Comm comm, const char name[], PetscInt dim, FloatingParams *fp);
