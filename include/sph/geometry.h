#pragma once
// The case's initial particles, from options: fluid boxes and a tank of boundary particles,
// all on a lattice of spacing dp.
#include "sph/domain.h"
#include "sph/physics.h"

#define GEOMETRY_MAX_BOXES 16

typedef struct {
  PetscReal dp;                              // -sph_dp: lattice spacing [m]
  PetscInt  nfluid;                          // number of fluid boxes
  PetscReal fluid[GEOMETRY_MAX_BOXES][6];    // -sph_fluid_box: xmin,ymin,zmin,xmax,ymax,zmax (repeat for more)
  PetscBool tank;                            // a tank was given
  PetscReal tank_box[6];                     // -sph_tank_box: inner faces of the tank
  PetscInt  tank_layers;                     // -sph_tank_layers
  PetscBool tank_lid;                        // -sph_tank_lid
  PetscReal bbox[6];                         // box holding every particle (centres +- dp/2)
  PetscReal Hmax;                            // tallest fluid column [m]
} Geometry;

PetscErrorCode GeometrySetFromOptions(MPI_Comm comm, Geometry *geo);
PetscErrorCode GeometryView(const Geometry *geo, PetscViewer viewer);
// Creates on each rank the particles its cells own: boundary first, then fluid; global ids
// follow that enumeration. Density is hydrostatic (EOS inverse) under each fluid box.
PetscErrorCode GeometryCreateParticles(const Geometry *geo, const Physics *ph, const Domain *dom, DM sw);
