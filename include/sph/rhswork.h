#pragma once
// The RHS's per-particle arrays in cell order, and the force of the fluid on a wall particle
// from them: shared by the RHS, the loads on walls (loads.h) and floating bodies (bodies.h).
#include "sph/neighbours.h"
#include "sph/physics.h"
#include "sph/state.h"

// Per-particle arrays in cell-sorted order (owned + ghosts), refilled in each evaluation.
typedef struct {
  PetscInt   cap;
  PetscInt   dim;       // of the velocities v (2D: x, z)
  PetscReal *v, *rho;
  PetscReal *c;         // the speed of sound, negative for a particle that does not flow (KindFlows):
                        // the pair loop's fluid-pair mask comes with a value it gathers anyway
  PetscReal *P, *V;     // p/rho^2 and m/rho (PairParticle); the mass is V rho
  KindCode  *kind;
  const PetscReal *normal; // the walls' unit normals (BoundaryNormals), or NULL without -sph_wall_friction below 1
  bool      *active;    // per local cell (a byte: there are more cells than particles): holds a particle that is not a fixed wall
  bool      *wall_cell; // per local cell, with the walls' normals only: holds a wall particle
  PetscInt   ncell_cap; // cells active has room for
  NeighbourLists lists; // per thread, for the pair loop and the mdbc fits
} RhsWork;

// The velocity of sorted position s as x, y, z (y = 0 in 2D).
static inline void RhsVelocity(const RhsWork *w, PetscInt s, PetscReal v[3]) { StateVecGet(w->dim, &w->v[w->dim * s], v); }

// Whether the particle at sorted position s flows (KindFlows), from the sign of its c.
static inline bool RhsFlows(const RhsWork *w, PetscInt s) { return w->c[s] > 0; }

// The pair arrays of the RHS at sorted position s, the pressure by the EOS.
static inline PairParticle RhsPairParticle(const Physics *ph, const RhsWork *w, PetscInt s)
{
  return PairParticle{w->rho[s], PhysicsPressure(ph, w->rho[s]), std::fabs(w->c[s]), w->V[s] * w->rho[s], w->P[s], w->V[s]};
}

// The force per unit mass [4] (PairLoad) on the particle at sorted position s from its
// neighbours t (sorted positions) that pulls(t) accepts, pressure part into fp and viscous part into fv
// (zeroed first), with the thread's neighbour lists. Returns how many neighbours acted.
template <class Pulls>
static inline PetscInt RhsWallForce(const Physics *ph, const RhsWork *w, const CellList *cl, PetscInt s, Pulls pulls, PetscReal fp[3], PetscReal fv[3])
{
  NeighbourIndex *nb;
  PetscReal      *bx, *by, *bz, *br2;
  NeighbourListsOfThread(&w->lists, &nb, &bx, &by, &bz, &br2);
  const PetscInt     n = CellListNeighbours(cl, s, CellListCellOfSorted(cl, s), ph->kernel.support2, nb, bx, by, bz, br2);
  const PairParticle a = RhsPairParticle(ph, w, s);
  PetscInt           acted = 0;
  for (PetscInt d = 0; d < 3; d++) fp[d] = fv[d] = 0;
  for (PetscInt q = 0; q < n; q++) {
    const NeighbourIndex t = nb[q];
    if (!pulls(t)) continue;
    const PetscReal dx[3] = {bx[q], by[q], bz[q]};
    PetscReal       vs[3], vt[3];
    RhsVelocity(w, s, vs);
    RhsVelocity(w, t, vt);
    const PetscReal dv[3] = {vs[0] - vt[0], vs[1] - vt[1], vs[2] - vt[2]};
    PairLoad(ph, dx, std::sqrt(br2[q]), dv, a, RhsPairParticle(ph, w, t), w->normal ? &w->normal[3 * s] : PairNoNormal, fp, fv);
    acted++;
  }
  return acted;
}
