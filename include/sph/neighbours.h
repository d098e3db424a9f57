#pragma once
// Cell-linked list over owned + ghost particles on the DMDA's cells, each split into
// split^3 sub-cells (this rank's cells plus enough layers for the halo). A particle's
// neighbours lie within `reach` = split sub-cells along each axis: smaller sub-cells mean fewer
// candidates per particle. Within a sub-cell particles are ordered by global id, so every
// particle sees its neighbours in the same order on any number of ranks.
#include <cmath>
#include "sph/domain.h"

typedef struct {
  PetscInt   split, reach; // sub-cells per DMDA cell along each axis; neighbour reach in sub-cells
  PetscReal  size[3];     // sub-cell edges [m]
  PetscInt   lo[3], n[3]; // local grid: global sub-cells lo[d] .. lo[d]+n[d]-1
  PetscInt   ncell;
  PetscInt   np, cap;     // particles binned, allocated
  PetscInt  *start;       // ncell+1: particles of cell c are sorted positions start[c] .. start[c+1]-1
  PetscInt  *order;       // sorted position -> input index (owned first, then ghosts)
  PetscInt  *cellof;      // input index -> local cell
  PetscReal *xs;          // positions in sorted order, 3 per particle
  PetscInt64 *gs;         // global ids in sorted order
} CellList;

// layers: DMDA cell layers added around this rank's cells (they must cover the halo width).
PetscErrorCode CellListCreate(const Domain *dom, PetscInt layers, PetscInt split, CellList *cl);
PetscErrorCode CellListDestroy(CellList *cl);
// Bins n particles; x(i) = xa + i*stride for i < na, xb + (i-na)*stride after; gid likewise.
PetscErrorCode CellListBuild(CellList *cl, const Domain *dom, PetscInt na, const PetscReal *xa, const PetscInt64 *gida,
                             PetscInt nb, const PetscReal *xb, const PetscInt64 *gidb, PetscInt stride);

// The local sub-cell of point x, as CellListBuild bins a particle there: clamped to the global
// grid (as DomainCellIndex; not along a periodic direction), then to the local one.
static inline PetscInt CellListCellOf(const CellList *cl, const Domain *dom, const PetscReal x[3])
{
  PetscInt c[3];
  for (PetscInt d = 0; d < 3; d++) {
    PetscInt g = (PetscInt)std::floor((x[d] - dom->lo[d]) / cl->size[d]);
    if (!dom->periodic[d]) g = PetscMin(PetscMax(g, 0), dom->n[d] * cl->split - 1);
    c[d] = PetscMin(PetscMax(g - cl->lo[d], 0), cl->n[d] - 1);
  }
  return (c[2] * cl->n[1] + c[1]) * cl->n[0] + c[0];
}

// Calls f(t, dx, r2) for every sorted position t within sqrt(r2max) of point x, which lies in
// local sub-cell `cell`, cell by cell in a fixed order, dx = x - x_t.
template <class Fn>
static inline void CellListForPoint(const CellList *cl, const PetscReal x[3], PetscInt cell, PetscReal r2max, Fn &&f)
{
  const PetscInt  ci = cell % cl->n[0], cj = (cell / cl->n[0]) % cl->n[1], ck = cell / (cl->n[0] * cl->n[1]);
  const PetscReal xi = x[0], yi = x[1], zi = x[2];
  const PetscInt  R  = cl->reach;
  for (PetscInt k = PetscMax(ck - R, 0); k <= PetscMin(ck + R, cl->n[2] - 1); k++)
    for (PetscInt j = PetscMax(cj - R, 0); j <= PetscMin(cj + R, cl->n[1] - 1); j++) {
      const PetscInt row = (k * cl->n[1] + j) * cl->n[0];
      const PetscInt t0 = cl->start[row + PetscMax(ci - R, 0)], t1 = cl->start[row + PetscMin(ci + R, cl->n[0] - 1) + 1];
      for (PetscInt t = t0; t < t1; t++) {
        const PetscReal dx[3] = {xi - cl->xs[3 * t], yi - cl->xs[3 * t + 1], zi - cl->xs[3 * t + 2]};
        const PetscReal r2    = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
        if (r2 < r2max) f(t, dx, r2);
      }
    }
}

// Calls f(t, dx, r2) for every sorted position t != s within sqrt(r2max) of sorted position s,
// cell by cell in a fixed order, dx = x_s - x_t.
template <class Fn>
static inline void CellListForNeighbours(const CellList *cl, PetscInt s, PetscInt cell, PetscReal r2max, Fn &&f)
{
  CellListForPoint(cl, &cl->xs[3 * s], cell, r2max, [&](PetscInt t, const PetscReal dx[3], PetscReal r2) {
    if (t != s) f(t, dx, r2);
  });
}
