#include "sph/neighbours.h"
#include "sph/log.h"

PetscErrorCode CellListCreate(const Domain *dom, PetscInt layers, PetscInt split, CellList *cl)
{
  PetscFunctionBeginUser;
  PetscCheck(split >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "cell split %" PetscInt_FMT " must be at least 1", split);
  PetscCall(PetscMemzero(cl, sizeof(*cl)));
  cl->split = split;
  cl->reach = split; // sub-cells are >= support/split wide
  cl->ncell = 1;
  for (PetscInt d = 0; d < 3; d++) {
    cl->size[d] = dom->cell[d] / split;
    // Along a periodic direction the grid goes on past the box, for the ghost images.
    cl->lo[d] = (dom->periodic[d] ? dom->own_lo[d] - layers : PetscMax(0, dom->own_lo[d] - layers)) * split;
    cl->n[d]  = (dom->periodic[d] ? dom->own_hi[d] + layers : PetscMin(dom->n[d], dom->own_hi[d] + layers)) * split - cl->lo[d];
    cl->ncell *= cl->n[d];
  }
  PetscCall(PetscMalloc1(cl->ncell + 1, &cl->start));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CellListDestroy(CellList *cl)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(cl->start));
  PetscCall(PetscFree2(cl->order, cl->xs));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CellListReserve(CellList *cl, PetscInt np)
{
  PetscFunctionBeginUser;
  PetscInt cap = cl->cap;
  if (StateGrow(np, &cap)) {
    PetscCall(PetscFree2(cl->order, cl->xs));
    cl->cap = cap;
    PetscCall(PetscMalloc2(cl->cap, &cl->order, 3 * cl->cap + 3, &cl->xs)); // 3 past the last z: CellListCollectRow's loads
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CellListBuild(CellList *cl, const Domain *dom, PetscInt na, const PetscReal *xa, const PetscInt64 *gida, PetscInt nb, const PetscReal *xb, const PetscInt64 *gidb, PetscInt stride)
{
  const PetscInt np = na + nb;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Neighbours, 0, 0, 0, 0));
  PetscCall(CellListReserve(cl, np));
  cl->np = np;
  PetscCall(PetscArrayzero(cl->start, cl->ncell + 1));
  // Counting sort by cell, particles clamped to the local grid; threads scatter in any order,
  // then each cell is ordered by (global id, input index), which fixes the result. Each
  // particle's cell is held in the positions' array until the positions are copied in.
  static_assert(sizeof(PetscInt) <= 3 * sizeof(PetscReal), "a cell index fits in a particle's positions");
  PetscInt *start = cl->start, *cellof = (PetscInt *)cl->xs, *order = cl->order;
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < np; i++) {
    const PetscReal *x = i < na ? xa + i * stride : xb + (i - na) * stride;
    cellof[i]          = CellListCellOf(cl, dom, x);
#pragma omp atomic update
    start[cellof[i] + 1]++;
  }
  for (PetscInt c = 0; c < cl->ncell; c++) start[c + 1] += start[c];
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < np; i++) {
    PetscInt s;
#pragma omp atomic capture
    s = start[cellof[i]]++;
    order[s] = i;
  }
  for (PetscInt c = cl->ncell; c > 0; c--) start[c] = start[c - 1];
  start[0] = 0;
  // Within each cell, order by global id (insertion sort: cells hold a few). Along a periodic
  // direction a particle's images lie a period apart, in other cells: within a cell the ids
  // differ, and the input index only breaks ties that cannot occur.
  const auto before = [&](PetscInt o, PetscInt p) {
    const PetscInt64 go = o < na ? gida[o] : gidb[o - na], gp = p < na ? gida[p] : gidb[p - na];
    return go < gp || (go == gp && o < p);
  };
#pragma omp parallel for schedule(dynamic, 256)
  for (PetscInt c = 0; c < cl->ncell; c++)
    for (PetscInt s = start[c] + 1; s < start[c + 1]; s++) {
      const PetscInt o = order[s];
      PetscInt       t = s;
      for (; t > start[c] && before(o, order[t - 1]); t--) order[t] = order[t - 1];
      order[t] = o;
    }
  PetscReal *xs = cl->xs, *ys = xs + cl->cap, *zs = ys + cl->cap;
#pragma omp parallel for schedule(static)
  for (PetscInt s = 0; s < np; s++) {
    const PetscInt   i = order[s];
    const PetscReal *x = i < na ? xa + i * stride : xb + (i - na) * stride;
    xs[s]              = x[0];
    ys[s]              = x[1];
    zs[s]              = x[2];
  }
  PetscCall(PetscLogEventEnd(SPH_Neighbours, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NeighbourListsReserve(NeighbourLists *nl, PetscInt cap)
{
  PetscInt nt = 1;

  PetscFunctionBeginUser;
#ifdef _OPENMP
  nt = omp_get_max_threads();
#endif
  if (cap <= nl->cap && nt <= nl->threads) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscFree2(nl->nb, nl->raw));
  PetscInt grown = 0;
  StateGrow(cap, &grown);
  nl->cap     = (grown + 7) / 8 * 8; // whole 64-byte blocks
  nl->threads = nt;
  PetscCall(PetscMalloc2(nt * nl->cap, &nl->nb, 4 * nt * nl->cap + 8, &nl->raw));
  nl->real = (PetscReal *)(((uintptr_t)nl->raw + 63) & ~(uintptr_t)63);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NeighbourListsDestroy(NeighbourLists *nl)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree2(nl->nb, nl->raw));
  PetscFunctionReturn(PETSC_SUCCESS);
}
