#include "sph/domain.h"
#include "sph/errors.h"
#include "sph/log.h"
#include "sph/space.h"
#include <vector>

static PetscErrorCode DomainSetUpLayout(Domain *dom, DM da);

// The DMDA of n cells per axis on P ranks per axis (PETSC_DECIDE) with l[d] cells per rank (or
// NULL): 3D, or in 2D over x and z (the DMDA's second axis).
static PetscErrorCode DomainCreateDA(MPI_Comm comm, PetscInt dim, const PetscInt n[3], const PetscInt P[3], PetscInt *const l[3], DM *da)
{
  PetscFunctionBeginUser;
  if (dim == 3) PetscCall(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, n[0], n[1], n[2], P[0], P[1], P[2], 1, 0, l[0], l[1], l[2], da));
  else PetscCall(DMDACreate2d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, n[0], n[2], P[0], P[2], 1, 0, l[0], l[2], da));
  PetscCall(PetscObjectSetName((PetscObject)*da, "cells"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The DMDA's cells, ranks, this rank's corner and size, and the cells per rank, along x, y, z
// (in 2D one cell and one rank across y).
static PetscErrorCode DomainGetDA(const Domain *dom, DM da, PetscInt n[3], PetscInt P[3], PetscInt xs[3], PetscInt xm[3], const PetscInt *l[3])
{
  static const PetscInt one = 1;
  PetscInt              a[3], p[3], s[3], m[3];
  const PetscInt       *r[3];

  PetscFunctionBeginUser;
  PetscCall(DMDAGetInfo(da, NULL, &a[0], &a[1], &a[2], &p[0], &p[1], &p[2], NULL, NULL, NULL, NULL, NULL, NULL));
  PetscCall(DMDAGetOwnershipRanges(da, &r[0], &r[1], &r[2]));
  PetscCall(DMDAGetCorners(da, &s[0], &s[1], &s[2], &m[0], &m[1], &m[2]));
  const PetscInt map[3] = {0, dom->dim == 3 ? 1 : -1, dom->dim == 3 ? 2 : 1}; // the DMDA's axis of x, y, z
  for (PetscInt d = 0; d < 3; d++) {
    const PetscInt e = map[d];
    n[d]             = e < 0 ? 1 : a[e];
    P[d]             = e < 0 ? 1 : p[e];
    xs[d]            = e < 0 ? 0 : s[e];
    xm[d]            = e < 0 ? 1 : m[e];
    l[d]             = e < 0 ? &one : r[e];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

const char *const OutsidePolicies[] = {"remove", "error", "OutsidePolicy", "OUTSIDE_", NULL};

PetscErrorCode DomainSetFromOptions(MPI_Comm comm, PetscInt dim, Domain *dom)
{
  char     periodic[8] = "";
  PetscInt nb;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(dom, sizeof(*dom)));
  dom->dim         = dim;
  dom->outside     = OUTSIDE_REMOVE;
  dom->balance     = 1.15;
  dom->wall_weight = 0.2;
  PetscOptionsBegin(comm, NULL, "Domain options", NULL);
  PetscCall(PetscOptionsEnum("-sph_outside", "What to do with a particle that leaves the domain: remove (reported) or error", NULL, OutsidePolicies, (PetscEnum)dom->outside, (PetscEnum *)&dom->outside, NULL));
  PetscCall(PetscOptionsReal("-sph_balance", "Recompute the rank boxes when the load imbalance (max/mean work per rank) exceeds this (0: never)", NULL, dom->balance, &dom->balance, NULL));
  PetscCall(PetscOptionsReal("-sph_balance_wall_weight", "Work of a fixed wall particle relative to a fluid particle, for load balancing", NULL, dom->wall_weight, &dom->wall_weight, NULL));
  PetscCall(SpaceOptionsArray(PetscOptionsObject, "-sph_domain", "Domain xmin,ymin,zmin,xmax,ymax,zmax [m] (default: the particles' box, widened by the kernel support, and by its height above)", dim, SPACE_BOX, 1, PETSC_TRUE, dom->box, &nb, &dom->box_set));
  PetscCall(PetscOptionsString("-sph_periodic", "Periodic directions, e.g. x or xy: the domain box (-sph_domain, by default the particles' box along these directions) is one period", NULL, periodic, periodic, sizeof(periodic), NULL));
  PetscOptionsEnd();
  for (const char *c = periodic; *c; c++) {
    PetscCheck(*c >= 'x' && *c <= 'z', comm, SPH_ERR_INPUT, "-sph_periodic %s: use the letters x, y and z", periodic);
    PetscCheck(*c != 'y' || dim == 3, comm, SPH_ERR_INPUT, "-sph_periodic %s: with -sph_dim 2 there is no y direction (use x and z)", periodic);
    dom->periodic[*c - 'x'] = PETSC_TRUE;
  }
  PetscCheck(dom->balance == 0 || dom->balance >= 1, comm, SPH_ERR_INPUT, "-sph_balance %g must be 0 (off) or at least 1", (double)dom->balance);
  PetscCheck(dom->wall_weight >= 0, comm, SPH_ERR_INPUT, "-sph_balance_wall_weight %g must not be negative", (double)dom->wall_weight);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode DomainCreate(MPI_Comm comm, const PetscReal lo[3], const PetscReal hi[3], PetscReal cellmin, Domain *dom)
{
  PetscMPIInt size;
  PetscInt    n[3];
  PetscBool   set = PETSC_FALSE, flg;
  DM          da;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  for (PetscInt d = 0; d < 3; d++) {
    const bool across = dom->dim == 2 && d == 1; // one cell about the plane y = 0
    PetscCheck(across || hi[d] > lo[d], comm, SPH_ERR_INPUT, "domain is empty along %c: [%g, %g]", (char)('x' + d), (double)lo[d], (double)hi[d]);
    dom->lo[d] = across ? -0.5 * cellmin : lo[d];
    dom->hi[d] = across ? 0.5 * cellmin : hi[d];
    n[d]       = across ? 1 : PetscMax(1, (PetscInt)std::floor((hi[d] - lo[d]) / cellmin));
  }
  const PetscInt decide[3] = {PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE};
  PetscInt *const none[3]  = {NULL, NULL, NULL};
  dom->comm                = comm;
  PetscCall(DomainCreateDA(comm, dom->dim, n, decide, none, &da));
  // Slices along x by default; -da_processors_x/y/z choose any other layout.
  for (const char *opt : {"-da_processors_x", "-da_processors_y", "-da_processors_z"}) {
    PetscCall(PetscOptionsHasName(NULL, NULL, opt, &flg));
    set = (PetscBool)(set || flg);
  }
  if (!set && n[0] >= size) PetscCall(DMDASetNumProcs(da, size, 1, 1));
  PetscCall(DMSetFromOptions(da));
  PetscCall(DMSetUp(da));
  dom->cellmin = cellmin;
  PetscCall(DomainSetUpLayout(dom, da));
  PetscCall(DMDestroy(&da));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Reads the decomposition off the DMDA: who owns which cells, and this rank's box.
static PetscErrorCode DomainSetUpLayout(Domain *dom, DM da)
{
  MPI_Comm        comm = dom->comm;
  PetscMPIInt     rank;
  PetscInt        n[3], P[3], xs[3], xm[3], pc[3];
  const PetscInt *l[3];

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(DomainGetDA(dom, da, n, P, xs, xm, l));
  for (PetscInt d = 0; d < 3; d++) {
    const PetscReal lo = dom->lo[d], hi = dom->hi[d];
    dom->n[d]          = n[d];
    dom->P[d]          = (PetscMPIInt)P[d];
    dom->cell[d]       = (hi - lo) / n[d];
    // -da_grid_* may have changed the cell count: cells must still hold the kernel support.
    PetscCheck(dom->cell[d] >= dom->cellmin * (1.0 - 1e-12), comm, SPH_ERR_INPUT, "cells along %c are %g m wide, less than the kernel support %g m (check -da_grid_%c)", (char)('x' + d), (double)dom->cell[d], (double)dom->cellmin, (char)(dom->dim == 2 && d == 2 ? 'y' : 'x' + d));
    PetscCall(PetscFree(dom->proc_of[d]));
    PetscCall(PetscFree(dom->start[d]));
    PetscCall(PetscMalloc1(n[d], &dom->proc_of[d]));
    PetscCall(PetscMalloc1(P[d] + 1, &dom->start[d]));
    dom->start[d][0] = 0;
    for (PetscInt p = 0; p < P[d]; p++) {
      dom->start[d][p + 1] = dom->start[d][p] + l[d][p];
      for (PetscInt i = dom->start[d][p]; i < dom->start[d][p + 1]; i++) dom->proc_of[d][i] = p;
    }
    dom->own_lo[d] = xs[d];
    dom->own_hi[d] = xs[d] + xm[d];
    dom->box_lo[d] = lo + xs[d] * dom->cell[d];
    dom->box_hi[d] = (xs[d] + xm[d] == n[d]) ? hi : lo + (xs[d] + xm[d]) * dom->cell[d];
    pc[d]          = dom->proc_of[d][xs[d]];
  }
  PetscCheck(pc[0] + P[0] * (pc[1] + P[1] * pc[2]) == rank, PETSC_COMM_SELF, PETSC_ERR_PLIB, "DMDA rank order is not x-fastest");
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode DomainImbalance(const Domain *dom, PetscInt n, const PetscInt kind[], PetscReal *imbalance)
{
  MPI_Comm    comm = dom->comm;
  PetscMPIInt size;
  PetscReal   w = 0, wmax, wsum;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  for (PetscInt i = 0; i < n; i++) w += KindIsFixedWall(kind[i]) ? dom->wall_weight : 1.0;
  PetscCall(MPIU_Allreduce(&w, &wmax, 1, MPIU_REAL, MPI_MAX, comm));
  PetscCall(MPIU_Allreduce(&w, &wsum, 1, MPIU_REAL, MPI_SUM, comm));
  *imbalance = wsum > 0 ? wmax * size / wsum : 1.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode DomainBalance(Domain *dom, PetscInt n, const PetscReal u[], const StateLayout &lay, const PetscInt kind[])
{
  MPI_Comm comm    = dom->comm;
  PetscInt *l[3] = {NULL, NULL, NULL};

  PetscFunctionBeginUser;
  // Along each split direction, cut the cells where the cumulative work reaches equal shares
  // (a product of 1D cuts: slabs exactly, boxes approximately).
  for (PetscInt d = 0; d < 3; d++) {
    const PetscInt P = dom->P[d], nc = dom->n[d], comp = StateAxis(lay.dim, d); // none: y in 2D, one cell
    PetscCall(PetscCalloc1(P, &l[d]));
    std::vector<PetscReal> h(nc, 0.0);
    for (PetscInt i = 0; i < n; i++) h[comp < 0 ? 0 : DomainCellIndex(dom, d, u[lay.dof * i + comp])] += KindIsFixedWall(kind[i]) ? dom->wall_weight : 1.0;
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, h.data(), (PetscMPIInt)nc, MPIU_REAL, MPI_SUM, comm));
    PetscReal total = 0, cum = 0;
    for (PetscInt c = 0; c < nc; c++) total += h[c];
    PetscInt c = 0;
    for (PetscInt p = 0; p < P; p++) {
      const PetscInt first = c;
      if (p == P - 1) c = nc;
      else { // at least one cell, and enough left for the ranks after this one
        do cum += h[c++];
        while (c < nc - (P - 1 - p) && cum + 0.5 * h[c] < total * (p + 1) / P);
      }
      l[d][p] = c - first;
    }
  }
  DM             da;
  const PetscInt P[3] = {dom->P[0], dom->P[1], dom->P[2]};
  PetscCall(DomainCreateDA(comm, dom->dim, dom->n, P, l, &da));
  PetscCall(DMSetUp(da));
  for (PetscInt d = 0; d < 3; d++) PetscCall(PetscFree(l[d]));
  PetscCall(DomainSetUpLayout(dom, da));
  PetscCall(DMDestroy(&da));
  dom->rebalances++;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode DomainDestroy(Domain *dom)
{
  PetscFunctionBeginUser;
  for (PetscInt d = 0; d < 3; d++) {
    PetscCall(PetscFree(dom->proc_of[d]));
    PetscCall(PetscFree(dom->start[d]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode DomainView(const Domain *dom, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer, "domain: [%g, %g] x [%g, %g] x [%g, %g] m, %" PetscInt_FMT " x %" PetscInt_FMT " x %" PetscInt_FMT " cells of %g x %g x %g m, %d x %d x %d ranks, periodic along %s%s%s%s, particles outside: %s\n", (double)dom->lo[0], (double)dom->hi[0], (double)dom->lo[1], (double)dom->hi[1], (double)dom->lo[2], (double)dom->hi[2], dom->n[0], dom->n[1], dom->n[2], (double)dom->cell[0], (double)dom->cell[1], (double)dom->cell[2], dom->P[0], dom->P[1], dom->P[2], dom->periodic[0] ? "x" : "", dom->periodic[1] ? "y" : "", dom->periodic[2] ? "z" : "", dom->periodic[0] || dom->periodic[1] || dom->periodic[2] ? "" : "none", OutsidePolicies[dom->outside]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Sends every particle to its owner, at most MIGRATE_BLOCK from each rank at a time: DMSwarm
// packs the particles it sends and receives into buffers of their own, besides the swarm, which
// at the first rebuild (each rank made a block of the lattice's rows) would hold about half of
// the particles; blocks keep those buffers a few MB. The order the particles arrive in does not
// matter: the sort by cell follows.
static PetscErrorCode DomainMigrateInBlocks(const Domain *dom, DM sw)
{
  enum { MIGRATE_BLOCK = 1 << 16 };
  MPI_Comm    comm;
  PetscMPIInt rank;
  PetscInt    left;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  do {
    ParticleFields f;
    PetscInt       sent = 0;
    left                = 0;
    PetscCall(ParticlesGetFields(sw, &f));
    for (PetscInt i = 0; i < f.n; i++) {
      PetscReal x[3];
      StateVecGet(f.lay.dim, &f.u[f.lay.dof * i], x);
      const PetscMPIInt owner = DomainOwner(dom, x);
      const bool        now   = owner != rank && sent < MIGRATE_BLOCK;
      sent += now;
      left += owner != rank && !now;
      f.rank[i] = now ? owner : rank;
    }
    PetscCall(ParticlesRestoreFields(sw, &f));
    PetscCall(DMSwarmMigrate(sw, PETSC_TRUE));
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &left, 1, MPIU_INT, MPI_SUM, comm));
  } while (left);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode DomainMigrate(Domain *dom, DM sw, PetscInt step, PetscReal time)
{
  MPI_Comm       comm;
  ParticleFields f;
  PetscInt       nout = 0, nout_global, shown = 0, nbody[2] = {0, 0};
  const PetscInt max_shown = 10;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Migrate, 0, 0, 0, 0));
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; i < f.n; i++) {
    PetscReal *ui = &f.u[f.lay.dof * i], x[3], v[3];
    StateVecGet(f.lay.dim, ui, x);
    DomainWrap(dom, x);
    StateVecSet(f.lay.dim, ui, x);
    if (DomainInside(dom, x)) {
      f.rank[i] = 0; // kept: DomainMigrateInBlocks sends it to its owner
    } else {
      f.rank[i] = -1;
      StateVecGet(f.lay.dim, &ui[f.lay.v], v);
      if (shown++ < max_shown)
        PetscCall(PetscSynchronizedPrintf(comm, "particle %" PetscInt64_FMT " (kind %" PetscInt_FMT ") left the domain at step %" PetscInt_FMT ", t = %g s: position (%g, %g, %g), velocity (%g, %g, %g)\n", f.gid[i], f.kind[i], step, (double)time, (double)x[0], (double)x[1], (double)x[2], (double)v[0], (double)v[1], (double)v[2]));
      nout++;
      nbody[0] += f.kind[i] == KIND_FLOATING;
    }
  }
  if (nout > max_shown) PetscCall(PetscSynchronizedPrintf(comm, "... and %" PetscInt_FMT " more particles on this rank\n", nout - max_shown));
  PetscCall(PetscSynchronizedFlush(comm, PETSC_STDOUT));
  PetscCall(MPIU_Allreduce(&nout, &nout_global, 1, MPIU_INT, MPI_SUM, comm));
  PetscCall(MPIU_Allreduce(&nbody[0], &nbody[1], 1, MPIU_INT, MPI_SUM, comm));
  // A body without some of its particles would have another mass and shape.
  PetscCheck(nbody[1] == 0, comm, SPH_ERR_RUN, "%" PetscInt_FMT " particles of floating bodies left the domain at step %" PetscInt_FMT ", t = %g s (see above): give a -sph_domain that holds the bodies' whole path", nbody[1], step, (double)time);
  PetscCheck(nout_global == 0 || dom->outside != OUTSIDE_ERROR, comm, SPH_ERR_RUN, "%" PetscInt_FMT " particles left the domain at step %" PetscInt_FMT ", t = %g s (see above; -sph_outside remove drops them instead)", nout_global, step, (double)time);
  // Removal moves the last particle into the freed slot: walk backwards.
  PetscInt n = f.n;
  std::vector<PetscInt> gone;
  for (PetscInt i = n - 1; i >= 0; i--)
    if (f.rank[i] < 0) gone.push_back(i);
  PetscCall(ParticlesRestoreFields(sw, &f));
  for (PetscInt i : gone) PetscCall(DMSwarmRemovePointAtIndex(sw, i));
  if (nout_global) {
    dom->removed += nout_global;
    PetscCall(PetscPrintf(comm, "removed %" PetscInt_FMT " particles that left the domain at step %" PetscInt_FMT " (%" PetscInt_FMT " so far)\n", nout_global, step, dom->removed));
  }
  PetscCall(DomainMigrateInBlocks(dom, sw));
  PetscCall(PetscLogEventEnd(SPH_Migrate, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}
