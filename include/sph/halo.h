#pragma once
// Ghost particles: copies of the particles of other ranks that lie within `near` (kernel
// support + skin) of this rank's box, and the fluid within `near` of the box of the ghost nodes
// its mdbc walls read (boundary.h). Built after each migration; the state is refreshed by a
// PetscSF broadcast in every right-hand-side evaluation.
#include <petscsf.h>
#include "sph/domain.h"

typedef struct {
  StateLayout  lay;      // of the states
  PetscReal    width;    // the farthest a ghost can lie from the box: kernel support + skin, 3 supports + skin with mdbc
  PetscReal    near;     // kernel support + skin
  PetscMPIInt  nrank;    // ranks of the last build
  PetscReal   *nodes;    // their ghost-node boxes, 6 per rank (lo > hi: none)
  PetscSF      sf;       // roots: owned particles; leaves: ghost slots
  MPI_Datatype unit;     // one state: lay.dof reals
  PetscInt     n;        // number of ghosts
  PetscInt     cap;      // allocated ghost slots
  PetscReal   *state;    // ghost state, lay.dof per ghost
  PetscReal   *m;        // ghost mass
  PetscInt    *kind;     // ghost kind
  PetscInt    *group;    // ghost group (the object that made it)
  PetscInt64  *gid;      // ghost global ids
  PetscInt     nimage, image_cap; // ghosts that are periodic images, allocated slots
  PetscInt    *image;    // their ghost slots
  PetscReal   *shift;    // and the period added to their position, 3 per image
} Halo;

PetscErrorCode HaloCreate(Halo *halo, const StateLayout &lay, PetscReal width, PetscReal near);
PetscErrorCode HaloDestroy(Halo *halo);
// Squared distance from x to the box [lo, hi] (0 inside).
static inline PetscReal HaloBoxDistance2(const PetscReal lo[3], const PetscReal hi[3], const PetscReal x[3])
{
  PetscReal d2 = 0.0;
  for (PetscInt d = 0; d < 3; d++) {
    const PetscReal e = x[d] < lo[d] ? lo[d] - x[d] : (x[d] > hi[d] ? x[d] - hi[d] : 0.0);
    d2 += e * e;
  }
  return d2;
}
// Finds, for each owned particle and each of its periodic images, the ranks whose box lies
// within `near` of it, or whose ghost-node box does if it is on the fluid side (this rank too,
// for an image), builds the SF, and fills the ghosts' state, mass, kind, group and id from the
// nown owned particles' u (lay.dof each), m, kind, group, gid. nodes: this rank's ghost-node
// box (lo[3], hi[3]; NULL or lo > hi: none).
PetscErrorCode HaloBuild(Halo *halo, const Domain *dom, MPI_Comm comm, PetscInt nown, const PetscReal u[], const PetscReal m[], const PetscInt kind[], const PetscInt group[], const PetscInt64 gid[], const PetscReal nodes[6]);
// Refreshes the ghosts' state from the owned state u.
PetscErrorCode HaloUpdateBegin(Halo *halo, const PetscReal u[]);
PetscErrorCode HaloUpdateEnd(Halo *halo, const PetscReal u[]);
