#include "sph/neighbours.h"
#include "sph/log.h"

PetscErrorCode CellListCreate(const Domain *dom, PetscInt layers, PetscInt split, CellList *cl)
{
  PetscFunctionBeginUser;
  PetscCheck(split >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "cell split %" PetscInt_FMT " must be at least 1", split);
  PetscCall(PetscMemzero(cl, sizeof(*cl)));
  cl->split = split;
  cl->dim   = dom->dim;
  cl->reach = split; // sub-cells are >= support/split wide
  cl->ncell = 1;
  for (PetscInt d = 0; d < 3; d++) {
    cl->size[d] = dom->cell[d] / split;
    // Along a periodic direction the grid goes on past the box, for the ghost images.
    cl->lo[d] = (dom->periodic[d] ? dom->own_lo[d] - layers : PetscMax(0, dom->own_lo[d] - layers)) * split;
    cl->n[d]  = (dom->periodic[d] ? dom->own_hi[d] + layers : PetscMin(dom->n[d], dom->own_hi[d] + layers)) * split - cl->lo[d];
    cl->ncell *= cl->n[d];
  }
  cl->nthreads = 1;
#ifdef _OPENMP
  cl->nthreads = omp_get_max_threads();
#endif
  PetscCall(PetscMalloc2(cl->ncell + 1, &cl->start, cl->nthreads, &cl->tsum));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The scans over the cells' counts, in blocks of cells, one block per thread: a[0..n) zeroed;
// replaced by its inclusive prefix sum; shifted by one, a[c] = a[c - 1] and a[0] = 0. Integer
// sums: the result is the serial one.
enum CellScan { SCAN_ZERO, SCAN_SUM, SCAN_SHIFT };
static void CellCountsScan(const CellList *cl, enum CellScan op, PetscInt *a, PetscInt n)
{
  PetscInt *tsum = cl->tsum;
#pragma omp parallel num_threads(cl->nthreads)
  {
    PetscInt t = 0, nt = 1;
#ifdef _OPENMP
    t  = omp_get_thread_num();
    nt = omp_get_num_threads();
#endif
    const PetscInt lo = (PetscInt)((PetscInt64)n * t / nt), hi = (PetscInt)((PetscInt64)n * (t + 1) / nt);
    if (op == SCAN_ZERO)
      for (PetscInt c = lo; c < hi; c++) a[c] = 0;
    else if (op == SCAN_SUM) {
      for (PetscInt c = lo + 1; c < hi; c++) a[c] += a[c - 1];
      tsum[t] = hi > lo ? a[hi - 1] : 0;
#pragma omp barrier
      PetscInt base = 0;
      for (PetscInt u = 0; u < t; u++) base += tsum[u];
      for (PetscInt c = lo; c < hi; c++) a[c] += base;
    } else {
      tsum[t] = hi > lo ? a[hi - 1] : 0;
#pragma omp barrier
      PetscInt before = 0; // the last value of the nearest non-empty block before this one
      for (PetscInt u = t - 1; u >= 0; u--)
        if ((PetscInt64)n * (u + 1) / nt > (PetscInt64)n * u / nt) {
          before = tsum[u];
          break;
        }
      for (PetscInt c = hi - 1; c > lo; c--) a[c] = a[c - 1];
      if (hi > lo) a[lo] = before;
    }
  }
}

PetscErrorCode CellListDestroy(CellList *cl)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree2(cl->start, cl->tsum));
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
    PetscCall(PetscMalloc2(cl->cap, &cl->order, cl->dim * cl->cap + 3, &cl->xs)); // 3 past the last z: CellListCollectRow's loads
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CellListBuild(CellList *cl, const Domain *dom, PetscInt dim, PetscInt stride, PetscInt na, const PetscReal *xa, const PetscInt64 *gida, PetscInt nb, const PetscReal *xb, const PetscInt64 *gidb)
{
  const PetscInt np       = na + nb;
  const auto     position = [&](PetscInt i, PetscReal x[3]) { StateVecGet(dim, i < na ? xa + i * stride : xb + (i - na) * stride, x); };

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Neighbours, 0, 0, 0, 0));
  PetscCall(CellListReserve(cl, np));
  cl->np = np;
  CellCountsScan(cl, SCAN_ZERO, cl->start, cl->ncell + 1);
  // Counting sort by cell, particles clamped to the local grid; threads scatter in any order,
  // then each cell is ordered by (global id, input index), which fixes the result. Each
  // particle's cell is held in the positions' array until the positions are copied in.
  static_assert(sizeof(PetscInt) <= 2 * sizeof(PetscReal), "a cell index fits in a particle's positions");
  PetscInt *start = cl->start, *cellof = (PetscInt *)cl->xs, *order = cl->order;
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < np; i++) {
    PetscReal x[3];
    position(i, x);
    cellof[i] = CellListCellOf(cl, dom, x);
#pragma omp atomic update
    start[cellof[i] + 1]++;
  }
  CellCountsScan(cl, SCAN_SUM, start, cl->ncell + 1);
#pragma omp parallel for schedule(static)
  for (PetscInt i = 0; i < np; i++) {
    PetscInt s;
#pragma omp atomic capture
    s = start[cellof[i]]++;
    order[s] = i;
  }
  CellCountsScan(cl, SCAN_SHIFT, start, cl->ncell + 1);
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
  PetscReal *xs = cl->xs, *ys = cl->dim == 3 ? xs + cl->cap : NULL, *zs = xs + (cl->dim - 1) * cl->cap;
#pragma omp parallel for schedule(static)
  for (PetscInt s = 0; s < np; s++) {
    PetscReal x[3];
    position(order[s], x);
    xs[s] = x[0];
    if (ys) ys[s] = x[1];
    zs[s] = x[2];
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
