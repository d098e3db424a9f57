#pragma once
// Cell-linked list over owned + ghost particles on the DMDA's cells, each split into
// split^3 sub-cells (this rank's cells plus enough layers for the halo). A particle's
// neighbours lie within `reach` = split sub-cells along each axis: smaller sub-cells mean fewer
// candidates per particle. Within a sub-cell particles are ordered by global id, so every
// particle sees its neighbours in the same order on any number of ranks.
#include <algorithm>
#include <cmath>
#include "sph/domain.h"
#ifdef _OPENMP
  #include <omp.h>
#endif
#if defined(__AVX2__) && defined(__FMA__) && defined(PETSC_USE_REAL_DOUBLE)
  #include <immintrin.h>
  #define SPH_COLLECT_AVX2 1
#endif

typedef struct {
  PetscInt   split, reach; // sub-cells per DMDA cell along each axis; neighbour reach in sub-cells
  PetscReal  size[3];     // sub-cell edges [m]
  PetscInt   lo[3], n[3]; // local grid: global sub-cells lo[d] .. lo[d]+n[d]-1
  PetscInt   ncell;
  PetscInt   np, cap;     // particles binned, allocated
  PetscInt  *start;       // ncell+1: particles of cell c are sorted positions start[c] .. start[c+1]-1
  PetscInt  *order;       // sorted position -> input index (owned first, then ghosts)
  PetscInt   dim;         // of the positions: 2D holds no y
  PetscReal *xs;          // positions in sorted order, by component: x of each, then y (from cap on, 3D only), then z
  PetscInt   nthreads;    // the threads of the build's scans over the cells, and
  PetscInt  *tsum;        // their blocks' sums
} CellList;

// layers: DMDA cell layers added around this rank's cells (they must cover the halo width).
PetscErrorCode CellListCreate(const Domain *dom, PetscInt layers, PetscInt split, CellList *cl);
PetscErrorCode CellListDestroy(CellList *cl);
// Room for np particles (the arrays grow rarely, as the state's).
PetscErrorCode CellListReserve(CellList *cl, PetscInt np);
// The list's arrays lent as n 64-bit and n PetscInt of work (n <= cap, CellListReserve): what
// they hold is needed only from a build to the end of the RHS evaluation that made it, so a
// rebuild can use them until the next build.
static inline void CellListScratch(CellList *cl, PetscInt64 **wide, PetscInt **ints)
{
  static_assert(sizeof(PetscInt64) <= 2 * sizeof(PetscReal), "a 64-bit item fits in a particle's positions");
  *wide = (PetscInt64 *)cl->xs;
  *ints = cl->order;
  cl->np = 0; // the list is spent
}
// Bins na + nb particles: positions of dim components (2D: x, z), one every stride reals, at xa
// (na of them), then at xb; gid likewise.
PetscErrorCode CellListBuild(CellList *cl, const Domain *dom, PetscInt dim, PetscInt stride, PetscInt na, const PetscReal *xa, const PetscInt64 *gida, PetscInt nb, const PetscReal *xb, const PetscInt64 *gidb);

// The positions' components x, y (3D) and z: the arrays from sorted position 0 on.
static inline void CellListComponents(const CellList *cl, const PetscReal **xs, const PetscReal **ys, const PetscReal **zs)
{
  *xs = cl->xs;
  *ys = cl->dim == 3 ? cl->xs + cl->cap : NULL;
  *zs = cl->xs + (cl->dim - 1) * cl->cap;
}

// The position of sorted position s (y = 0 in 2D).
static inline void CellListPosition(const CellList *cl, PetscInt s, PetscReal x[3])
{
  const PetscReal *xs, *ys, *zs;
  CellListComponents(cl, &xs, &ys, &zs);
  x[0] = xs[s];
  x[1] = ys ? ys[s] : 0;
  x[2] = zs[s];
}

// The local cell of sorted position s (< np): the one whose range holds it.
static inline PetscInt CellListCellOfSorted(const CellList *cl, PetscInt s)
{
  return (PetscInt)(std::upper_bound(cl->start, cl->start + cl->ncell + 1, s) - cl->start) - 1;
}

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

// A neighbour's sorted position in the lists below: 64-bit, so that the pair loop's gathers of
// doubles have indices of their own width (with 32-bit indices GCC does not vectorise the loop
// for AVX2, only where AVX-512 masks the mixed widths).
typedef ptrdiff_t NeighbourIndex;

#ifdef SPH_COLLECT_AVX2
// For each 4-bit mask of 64-bit lanes, the 32-bit lane indices that move the selected lanes to
// the front, in order (AVX2 has no compress instruction).
struct CellListLeftPack {
  alignas(32) int idx[16][8];
};
static constexpr CellListLeftPack CellListMakeLeftPack()
{
  CellListLeftPack p{};
  for (int m = 0; m < 16; m++) {
    int k = 0;
    for (int l = 0; l < 4; l++)
      if (m >> l & 1) {
        p.idx[m][2 * k]     = 2 * l;
        p.idx[m][2 * k + 1] = 2 * l + 1;
        k++;
      }
  }
  return p;
}
static constexpr CellListLeftPack kCellListLeftPack = CellListMakeLeftPack();

// The candidates t0 .. t1-1 within sqrt(r2max) of (xi, yi, zi), t != skip, appended to nb[]
// and r2[] from n on, four at a time: r2 as the portable loop computes it, the lanes in reach
// packed to the front and stored whole (the lists have room for 4 past the candidates, and the
// positions' array for 3 past the last particle). Y: the positions have a y component (3D; in
// 2D the sum is that of y = 0). Returns the new n.
template <bool Y>
__attribute__((noinline)) static PetscInt CellListCollectRow(const PetscReal *xs, const PetscReal *ys, const PetscReal *zs, PetscReal xi, PetscReal yi, PetscReal zi, PetscInt t0, PetscInt t1, PetscInt skip, PetscReal r2max, PetscInt n, NeighbourIndex nb[], PetscReal r2[])
{
  const __m256d vx = _mm256_set1_pd(xi), vy = _mm256_set1_pd(yi), vz = _mm256_set1_pd(zi), vr2 = _mm256_set1_pd(r2max);
  const __m256i vskip = _mm256_set1_epi64x(skip), vend = _mm256_set1_epi64x(t1), four = _mm256_set1_epi64x(4);
  __m256i       vt    = _mm256_setr_epi64x(t0, t0 + 1, t0 + 2, t0 + 3);
  for (PetscInt t = t0; t < t1; t += 4) {
    const __m256d ex = _mm256_sub_pd(vx, _mm256_loadu_pd(xs + t)), ez = _mm256_sub_pd(vz, _mm256_loadu_pd(zs + t));
    __m256d       e2;
    if constexpr (Y) {
      const __m256d ey = _mm256_sub_pd(vy, _mm256_loadu_pd(ys + t));
      e2               = _mm256_fmadd_pd(ez, ez, _mm256_fmadd_pd(ex, ex, _mm256_mul_pd(ey, ey))); // as GCC contracts the portable sum
    } else e2 = _mm256_fmadd_pd(ez, ez, _mm256_mul_pd(ex, ex)); // the same with ey = 0
    const __m256i keep = _mm256_andnot_si256(_mm256_cmpeq_epi64(vt, vskip), _mm256_and_si256(_mm256_castpd_si256(_mm256_cmp_pd(e2, vr2, _CMP_LT_OQ)), _mm256_cmpgt_epi64(vend, vt)));
    const int     m    = _mm256_movemask_pd(_mm256_castsi256_pd(keep));
    const __m256i perm = _mm256_load_si256((const __m256i *)kCellListLeftPack.idx[m]);
    _mm256_storeu_si256((__m256i *)(nb + n), _mm256_permutevar8x32_epi32(vt, perm));
    _mm256_storeu_pd(r2 + n, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(e2), perm)));
    n += _mm_popcnt_u32((unsigned)m);
    vt = _mm256_add_epi64(vt, four);
  }
  return n;
}
#endif

// The particles near point x (in local cell `cell`): every sorted position t != skip within
// sqrt(r2max), cell by cell in a fixed order, written to nb[] with dx = x - x_t in dx[], dy[],
// dz[] and r2 = |dx|^2 in r2[]; returns their number. The arrays need room for the candidates,
// CellListMaxCandidates. Compacted lists let the pair loop run over neighbours only, in SIMD.
// Without AVX2, three passes, since only the first and the last vectorise: the candidates'
// distances (SIMD), the compaction of those in reach (one compare and two stores each), their
// offsets (SIMD). With it, the first two are one, CellListCollectRow (the same lists).
static inline PetscInt CellListNeighboursOf(const CellList *cl, const PetscReal x[3], PetscInt skip, PetscInt cell, PetscReal r2max, NeighbourIndex nb[], PetscReal dx[], PetscReal dy[], PetscReal dz[], PetscReal r2[])
{
  const PetscInt   ci = cell % cl->n[0], cj = (cell / cl->n[0]) % cl->n[1], ck = cell / (cl->n[0] * cl->n[1]);
  const PetscReal  xi = x[0], yi = x[1], zi = x[2];
  const PetscReal *xs, *ys, *zs; // by component: the candidates' loads are contiguous
  CellListComponents(cl, &xs, &ys, &zs);
  const PetscInt   R  = cl->reach;
  PetscInt         n = 0;
#ifndef SPH_COLLECT_AVX2
  PetscInt   m = 0, p0 = 0, p1 = 0; // m candidates' distances stored; the previous row's p0 .. p1-1 not yet compacted
  const auto compact = [&]() {
    for (PetscInt t = p0; t < p1; t++) { // in place: r2[n] lies at or before r2[m - (p1 - t)]
      const PetscReal d2 = r2[m - (p1 - t)];
      nb[n] = t;
      r2[n] = d2;
      n += (d2 < r2max) & (t != skip);
    }
  };
#endif
  for (PetscInt k = PetscMax(ck - R, 0); k <= PetscMin(ck + R, cl->n[2] - 1); k++)
    for (PetscInt j = PetscMax(cj - R, 0); j <= PetscMin(cj + R, cl->n[1] - 1); j++) {
      const PetscInt row = (k * cl->n[1] + j) * cl->n[0];
      const PetscInt t0 = cl->start[row + PetscMax(ci - R, 0)], t1 = cl->start[row + PetscMin(ci + R, cl->n[0] - 1) + 1];
#ifdef SPH_COLLECT_AVX2
      n = ys ? CellListCollectRow<true>(xs, ys, zs, xi, yi, zi, t0, t1, skip, r2max, n, nb, r2) : CellListCollectRow<false>(xs, ys, zs, xi, yi, zi, t0, t1, skip, r2max, n, nb, r2);
#else
      PetscReal *e2 = r2 + m + (p1 - p0) - t0; // this row's distances, after the previous row's
      if (ys) {
  #pragma omp simd
        for (PetscInt t = t0; t < t1; t++) {
          const PetscReal ex = xi - xs[t], ey = yi - ys[t], ez = zi - zs[t];
          e2[t] = ex * ex + ey * ey + ez * ez;
        }
      } else {
  #pragma omp simd
        for (PetscInt t = t0; t < t1; t++) {
          const PetscReal ex = xi - xs[t], ez = zi - zs[t];
          e2[t] = ex * ex + ez * ez;
        }
      }
      m += p1 - p0; // the previous row, compacted while this row's stores retire
      compact();
      p0 = t0;
      p1 = t1;
#endif
    }
#ifndef SPH_COLLECT_AVX2
  m += p1 - p0;
  compact();
#endif
#pragma omp simd
  for (PetscInt q = 0; q < n; q++) {
    const NeighbourIndex t = nb[q];
    dx[q] = xi - xs[t];
    dy[q] = ys ? yi - ys[t] : 0;
    dz[q] = zi - zs[t];
  }
  return n;
}

// The neighbours of sorted position s (in local cell `cell`), as CellListNeighboursOf.
static inline PetscInt CellListNeighbours(const CellList *cl, PetscInt s, PetscInt cell, PetscReal r2max, NeighbourIndex nb[], PetscReal dx[], PetscReal dy[], PetscReal dz[], PetscReal r2[])
{
  PetscReal x[3];
  CellListPosition(cl, s, x);
  return CellListNeighboursOf(cl, x, s, cell, r2max, nb, dx, dy, dz, r2);
}

// The most candidates CellListNeighbours can visit for one particle: (2 reach + 1)^3 sub-cells
// of the fullest one.
static inline PetscInt CellListMaxCandidates(const CellList *cl)
{
  PetscInt occ = 0;
  for (PetscInt c = 0; c < cl->ncell; c++) occ = PetscMax(occ, cl->start[c + 1] - cl->start[c]);
  PetscInt cells = 1; // (2 reach + 1) per axis, fewer where the grid is narrower (2D: one across y)
  for (PetscInt d = 0; d < 3; d++) cells *= PetscMin(2 * cl->reach + 1, cl->n[d]);
  return cells * occ + 4; // and room for CellListCollectRow's last stores
}

// Whether a cell within the neighbour reach of local cell c is flagged (flag: one per local cell).
static inline bool CellListAnyNear(const CellList *cl, const bool flag[], PetscInt c)
{
  const PetscInt ci = c % cl->n[0], cj = (c / cl->n[0]) % cl->n[1], ck = c / (cl->n[0] * cl->n[1]), R = cl->reach;
  for (PetscInt k = PetscMax(ck - R, 0); k <= PetscMin(ck + R, cl->n[2] - 1); k++)
    for (PetscInt j = PetscMax(cj - R, 0); j <= PetscMin(cj + R, cl->n[1] - 1); j++)
      for (PetscInt i = PetscMax(ci - R, 0); i <= PetscMin(ci + R, cl->n[0] - 1); i++)
        if (flag[(k * cl->n[1] + j) * cl->n[0] + i]) return true;
  return false;
}

// Flags each local cell that holds a particle (sorted position s) for which pred(s) holds.
template <class Pred>
static inline void CellListFlagCells(const CellList *cl, bool flag[], Pred &&pred)
{
#pragma omp parallel for schedule(static)
  for (PetscInt c = 0; c < cl->ncell; c++) {
    flag[c] = false;
    for (PetscInt s = cl->start[c]; s < cl->start[c + 1] && !flag[c]; s++) flag[c] = pred(s);
  }
}

// Per-thread lists for CellListNeighbours: room for cap neighbours each. The real arrays start
// on 64-byte boundaries, so that the vectorised pair loop splits every list alike (no alignment
// peeling that could differ between threads or runs): sums are the same on any number of
// threads and ranks.
typedef struct {
  PetscInt   cap, threads;
  NeighbourIndex *nb; // per thread: the neighbours' sorted positions
  PetscReal *real; // per thread: dx, dy, dz, r2 blocks of cap each (64-byte aligned, in raw)
  PetscReal *raw;
} NeighbourLists;

// Room for cap per thread of omp_get_max_threads() (grows rarely: with the fullest cell).
PetscErrorCode NeighbourListsReserve(NeighbourLists *nl, PetscInt cap);
PetscErrorCode NeighbourListsDestroy(NeighbourLists *nl);

// The calling thread's lists.
static inline void NeighbourListsOfThread(const NeighbourLists *nl, NeighbourIndex **nb, PetscReal **dx, PetscReal **dy, PetscReal **dz, PetscReal **r2)
{
  PetscInt tid = 0;
#ifdef _OPENMP
  tid = omp_get_thread_num();
#endif
  PetscReal *b = nl->real + 4 * tid * nl->cap;
  *nb          = nl->nb + tid * nl->cap;
  *dx          = b;
  *dy          = b + nl->cap;
  *dz          = b + 2 * nl->cap;
  *r2          = b + 3 * nl->cap;
}
