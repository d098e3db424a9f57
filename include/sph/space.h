#pragma once
// The dimension of the run (-sph_dim 2|3) and how point, vector and box options are given in it.
// In 2D the particles live in the x-z plane at y = 0 (gravity along -z, as in 3D); every
// position stays a 3-vector with y = 0, so that the pair terms, the output and the probes are
// those of 3D. Options then leave y out: a point or vector is x,z, a box xmin,zmin,xmax,zmax, a
// horizontal point x, a horizontal box xmin,xmax. Shapes reach SPACE_HALF_WIDTH across y: the
// plane's lattice sites lie inside them, and their y faces are seams, not surfaces.
#include <petscsys.h>
#include "sph/compat.h"

#define SPACE_HALF_WIDTH 0.5 // [m]: shapes in 2D span y in [-0.5, 0.5], a unit width

// What an option's values are, as given in 3D: points or vectors (x,y,z each), one box
// (xmin,ymin,zmin,xmax,ymax,zmax), horizontal points (x,y each), one horizontal box
// (xmin,ymin,xmax,ymax).
typedef enum { SPACE_POINTS, SPACE_BOX, SPACE_HPOINTS, SPACE_HBOX } SpaceLayout;

// Reads -sph_dim (2 or 3, default 3).
PetscErrorCode SpaceSetFromOptions(MPI_Comm comm, PetscInt *dim);
// Values per item of the layout in dimension dim (e.g. a box: 6 in 3D, 4 in 2D), and their names.
PetscInt    SpaceItemSize(PetscInt dim, SpaceLayout layout);
const char *SpaceItemForm(PetscInt dim, SpaceLayout layout);
// Reads option opt (between PetscOptionsBegin and End) as up to nmax items of the layout (exactly
// nmax with exact) into v, in its 3D form (nmax 3D items of room): given in 2D, the items are
// expanded (y = 0; a box's y extent +-SPACE_HALF_WIDTH). *n: the items read; *set: it was given.
// A count that does not fit is an error naming the option, what it takes in this dimension and
// what it got (so a y value given in 2D is an error).
PetscErrorCode SpaceOptionsArray(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], PetscInt dim, SpaceLayout layout, PetscInt nmax, PetscBool exact, PetscReal v[], PetscInt *n, PetscBool *set);
// An option that has no meaning in 2D: an error naming it, with why, if it is given.
PetscErrorCode SpaceCheckNot2D(MPI_Comm comm, PetscInt dim, const char prefix[], const char opt[], const char why[]);
