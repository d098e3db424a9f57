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
  PetscCall(PetscFree3(cl->order, cl->cellof, cl->xs));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CellListBuild(CellList *cl, const Domain *dom, PetscInt na, const PetscReal *xa, const PetscInt64 *gida, PetscInt nb, const PetscReal *xb, const PetscInt64 *gidb, PetscInt stride)
{
  const PetscInt np = na + nb;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Neighbours, 0, 0, 0, 0));
  PetscInt cap = cl->cap;
  if (StateGrow(np, &cap)) {
    PetscCall(PetscFree3(cl->order, cl->cellof, cl->xs));
    cl->cap = cap;
    PetscCall(PetscMalloc3(cl->cap, &cl->order, cl->cap, &cl->cellof, 3 * cl->cap, &cl->xs));
  }
  cl->np = np;
  PetscCall(PetscArrayzero(cl->start, cl->ncell + 1));
  // Counting sort by cell (stable), particles clamped to the local grid.
  for (PetscInt i = 0; i < np; i++) {
    const PetscReal *x = i < na ? xa + i * stride : xb + (i - na) * stride;
    cl->cellof[i]      = CellListCellOf(cl, dom, x);
    cl->start[cl->cellof[i] + 1]++;
  }
  for (PetscInt c = 0; c < cl->ncell; c++) cl->start[c + 1] += cl->start[c];
  for (PetscInt i = 0; i < np; i++) {
    const PetscInt s = cl->start[cl->cellof[i]]++;
    cl->order[s]     = i;
  }
  for (PetscInt c = cl->ncell; c > 0; c--) cl->start[c] = cl->start[c - 1];
  cl->start[0] = 0;
  // Within each cell, order by global id (insertion sort: cells hold a few, mostly sorted).
  const auto gid = [&](PetscInt i) { return i < na ? gida[i] : gidb[i - na]; };
  for (PetscInt c = 0; c < cl->ncell; c++)
    for (PetscInt s = cl->start[c] + 1; s < cl->start[c + 1]; s++) {
      const PetscInt   o = cl->order[s];
      const PetscInt64 g = gid(o);
      PetscInt         t = s;
      for (; t > cl->start[c] && gid(cl->order[t - 1]) > g; t--) cl->order[t] = cl->order[t - 1];
      cl->order[t] = o;
    }
  for (PetscInt s = 0; s < np; s++) {
    const PetscInt   i = cl->order[s];
    const PetscReal *x = i < na ? xa + i * stride : xb + (i - na) * stride;
    cl->xs[3 * s]      = x[0];
    cl->xs[3 * s + 1]  = x[1];
    cl->xs[3 * s + 2]  = x[2];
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
