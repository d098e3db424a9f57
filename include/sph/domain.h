#pragma once
// The cell grid (cells at least the kernel support wide) and its decomposition, which a DMDA
// gives: each rank owns a box of cells and the particles inside it.
#include <petscdmda.h>
#include "sph/checkpoint.h"
#include "sph/state.h"
#include <cmath>
#include <vector>

typedef enum { OUTSIDE_REMOVE = 0, OUTSIDE_ERROR = 1 } OutsidePolicy;
extern const char *const OutsidePolicies[];

typedef struct {
  PetscInt    dim;           // -sph_dim: in 2D one cell across y, and the DMDA is 2D over x and z
  MPI_Comm    comm;          // the ranks of the decomposition; the DMDA that makes it is destroyed once
                             // read (it holds about 11 bytes per cell, 22 per particle in a fine 2D run)
  PetscReal   lo[3], hi[3];  // the global box [m]
  PetscReal   cell[3];       // cell edge in each direction (>= kernel support)
  PetscInt    n[3];          // cells in each direction
  PetscMPIInt P[3];          // ranks in each direction
  PetscInt   *proc_of[3];    // proc_of[d][i]: process coordinate owning cell i along d
  PetscInt   *start[3];      // start[d][p]: first cell of process coordinate p along d (P[d]+1 entries)
  PetscInt    own_lo[3], own_hi[3]; // this rank's cells [own_lo, own_hi)
  PetscReal   box_lo[3], box_hi[3]; // this rank's box [m]
  OutsidePolicy outside;
  PetscInt    removed;       // particles removed because they left the box (global count)
  PetscReal   cellmin;       // the kernel support: cells are at least this wide
  PetscReal   balance;       // -sph_balance: imbalance that triggers a new decomposition (0: never)
  PetscReal   wall_weight;   // -sph_balance_wall_weight: a fixed wall particle's share of work
  PetscInt    rebalances;    // new decompositions so far
  PetscBool   periodic[3];   // -sph_periodic: the box is one period along these directions
  PetscReal   box[6];        // -sph_domain, if box_set (else the caller's default)
  PetscBool   box_set;
} Domain;

// Reads -sph_outside, -sph_balance*, -sph_domain and -sph_periodic.
PetscErrorCode DomainSetFromOptions(MPI_Comm comm, PetscInt dim, Domain *dom);
// Decomposes [lo, hi] into cells >= cellmin by a DMDA (after DomainSetFromOptions); reads
// -da_processors_* and -da_grid_*. In 2D the y range is one cell about y = 0, and the DMDA's second axis is z
// (-da_processors_y, -da_grid_y).
PetscErrorCode DomainCreate(MPI_Comm comm, const PetscReal lo[3], const PetscReal hi[3], PetscReal cellmin, Domain *dom);
PetscErrorCode DomainDestroy(Domain *dom);
PetscErrorCode DomainView(const Domain *dom, PetscViewer viewer);

// Cell index of x along d, clamped to the grid.
static inline PetscInt DomainCellIndex(const Domain *dom, PetscInt d, PetscReal x)
{
  PetscInt i = (PetscInt)std::floor((x - dom->lo[d]) / dom->cell[d]);
  return i < 0 ? 0 : (i >= dom->n[d] ? dom->n[d] - 1 : i);
}
// The global cell of x as one number (x fastest), for ordering particles by cell.
static inline PetscInt64 DomainCellKey(const Domain *dom, const PetscReal x[3])
{
  PetscInt c[3];
  for (PetscInt d = 0; d < 3; d++) c[d] = DomainCellIndex(dom, d, x[d]);
  return ((PetscInt64)c[2] * dom->n[1] + c[1]) * dom->n[0] + c[0];
}
// x brought into [lo, hi) along the periodic directions (positions drift past the box between
// rebuilds: they are wrapped only at migration, so ghost images stay consistent in between).
static inline void DomainWrap(const Domain *dom, PetscReal x[3])
{
  for (PetscInt d = 0; d < 3; d++)
    if (dom->periodic[d]) {
      const PetscReal L = dom->hi[d] - dom->lo[d];
      PetscReal       y = dom->lo[d] + std::fmod(x[d] - dom->lo[d], L);
      if (y < dom->lo[d]) y += L;
      x[d] = y < dom->hi[d] ? y : dom->lo[d]; // y == hi only by round-off: hi is lo
    }
}
// The periodic image of x nearest to xref (x unchanged along non-periodic directions).
template <class T>
static inline void DomainNearestImage(const Domain *dom, const T xref[3], PetscReal x[3])
{
  for (PetscInt d = 0; d < 3; d++)
    if (dom->periodic[d]) {
      const PetscReal L = dom->hi[d] - dom->lo[d];
      x[d] -= L * std::round((x[d] - xref[d]) / L);
    }
}
static inline PetscBool DomainInside(const Domain *dom, const PetscReal x[3])
{
  for (PetscInt d = 0; d < 3; d++)
    if (!(x[d] >= dom->lo[d] && x[d] < dom->hi[d])) return PETSC_FALSE; // also catches NaN
  return PETSC_TRUE;
}
// Rank owning the cell of a point inside the box (DMDA order: x fastest).
static inline PetscMPIInt DomainOwner(const Domain *dom, const PetscReal x[3])
{
  PetscInt p[3];
  for (PetscInt d = 0; d < 3; d++) p[d] = dom->proc_of[d][DomainCellIndex(dom, d, x[d])];
  return (PetscMPIInt)(p[0] + dom->P[0] * (p[1] + dom->P[1] * p[2]));
}

// Load imbalance: the largest work of a rank over the mean (fluid and moving particles count 1,
// fixed walls wall_weight), from the local particles' kinds.
PetscErrorCode DomainImbalance(const Domain *dom, PetscInt n, const PetscInt kind[], PetscReal *imbalance);
// A new decomposition with the same process grid, cut where the work along each axis reaches
// equal shares. Particles must be migrated afterwards.
// u: the states of n particles, of layout lay.
PetscErrorCode DomainBalance(Domain *dom, PetscInt n, const PetscReal u[], const StateLayout &lay, const PetscInt kind[]);

// A checkpoint's part (checkpoint.h): the count of particles removed.
static inline CheckpointValue DomainCheckpointValue(Domain *dom) { return CheckpointValue{"removed", PETSC_INT, &dom->removed}; }
// Sends every particle to the rank that owns its cell, after wrapping periodic directions. Particles outside the box are
// reported (step, time, id, position) and removed or, with -sph_outside error, stop the run.
PetscErrorCode DomainMigrate(Domain *dom, DM sw, PetscInt step, PetscReal time);
