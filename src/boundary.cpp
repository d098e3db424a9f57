// Wall densities: DBC or mDBC (boundary.h).
#include "sph/boundary.h"
#include "sph/errors.h"
#include "sph/log.h"

const char *const BoundaryTypes[] = {"dbc", "mdbc", "BoundaryType", "BOUNDARY_", NULL};
const char *const MdbcFallbacks[] = {"dbc", "shepard", "MdbcFallback", "MDBC_FALLBACK_", NULL};

PetscErrorCode BoundarySetFromOptions(MPI_Comm comm, PetscReal wall_friction, Boundary *bnd)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(bnd, sizeof(*bnd)));
  bnd->type     = BOUNDARY_MDBC;
  bnd->fallback = MDBC_FALLBACK_DBC;
  PetscOptionsBegin(comm, NULL, "Boundary options", NULL);
  PetscCall(PetscOptionsEnum("-sph_boundary", "Wall density: dbc (continuity equation, Crespo et al. 2007) or mdbc (extrapolated from the fluid at the wall particles' mirror images, English et al. 2022)", NULL, BoundaryTypes, (PetscEnum)bnd->type, (PetscEnum *)&bnd->type, NULL));
  PetscCall(PetscOptionsEnum("-sph_mdbc_fallback", "mdbc, where the fit at the ghost node is ill-conditioned (outside the fluid): dbc (the continuity equation) or shepard (the Shepard value, rho0 without fluid; DualSPHysics')", NULL, MdbcFallbacks, (PetscEnum)bnd->fallback, (PetscEnum *)&bnd->fallback, NULL));
  PetscCall(PetscOptionsBool("-sph_mdbc_push_only", "mdbc: a wall on the fallback (the continuity equation) whose density is below rho0 acts with rho0, so that it pushes the fluid and never pulls it", NULL, bnd->push_only, &bnd->push_only, NULL));
  PetscOptionsEnd();
  PetscCheck(!bnd->push_only || bnd->type == BOUNDARY_MDBC, comm, SPH_ERR_INPUT, "-sph_mdbc_push_only is for -sph_boundary mdbc (the walls of -sph_boundary dbc follow the continuity equation alone)");
  PetscCheck(wall_friction == 1 || bnd->type == BOUNDARY_MDBC, comm, SPH_ERR_INPUT, "-sph_wall_friction %g needs -sph_boundary mdbc: a wall particle's normal is the direction of its ghost-node offset", (double)wall_friction);
  bnd->normals = (PetscBool)(wall_friction < 1);
  bnd->vec3    = MPI_DATATYPE_NULL;
  if (bnd->normals) {
    PetscCallMPI(MPI_Type_contiguous(3, MPIU_REAL, &bnd->vec3));
    PetscCallMPI(MPI_Type_commit(&bnd->vec3));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BoundaryDestroy(Boundary *bnd)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree2(bnd->rho, bnd->fitted));
  PetscCall(PetscFree(bnd->rho_ghost));
  PetscCall(PetscFree(bnd->fluid_cell));
  PetscCall(PetscFree3(bnd->normal, bnd->normal_own, bnd->normal_ghost));
  if (bnd->vec3 != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&bnd->vec3));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscReal BoundaryHaloWidth(const Boundary *bnd, PetscReal support, PetscReal skin)
{
  return (bnd->type == BOUNDARY_MDBC ? 3 : 1) * support + skin;
}

PetscErrorCode BoundaryCheck(MPI_Comm comm, const Boundary *bnd, DM sw, const Domain *dom, PetscReal support, PetscReal skin)
{
  ParticleFields f;
  PetscInt64     n[5] = {0, 0, 0, 0, 0}; // walls, walls with a ghost node, those with an offset along x, y, z
  const PetscReal width = BoundaryHaloWidth(bnd, support, skin);

  PetscFunctionBeginUser;
  if (bnd->type != BOUNDARY_MDBC) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; i < f.n; i++)
    if (KindIsWall(f.kind[i])) {
      n[0]++;
      PetscReal o[3];
      StateVecGet(f.lay.dim, &f.ghost[f.lay.dim * i], o);
      n[1] += o[0] != 0 || o[1] != 0 || o[2] != 0;
      for (PetscInt d = 0; d < 3; d++) n[2 + d] += o[d] != 0;
    }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, n, 5, MPIU_INT64, MPI_SUM, comm));
  PetscCheck(n[0] == 0 || n[1] > 0, comm, SPH_ERR_INPUT, "-sph_boundary mdbc: none of the %" PetscInt64_FMT " wall particles has a ghost-node offset (dataset %s in a checkpoint): restart it with -sph_boundary dbc", n[0], FIELD_NAME_ghost);
  for (PetscInt d = 0; d < 3; d++) {
    const PetscReal L = dom->hi[d] - dom->lo[d];
    PetscCheck(!dom->periodic[d] || !n[2 + d] || L >= 2 * width, comm, SPH_ERR_INPUT, "-sph_boundary mdbc: %" PetscInt64_FMT " wall particles have ghost nodes offset along the periodic direction %c, whose period %g m must then be at least twice the mdbc halo width (3 kernel supports + skin) %g m", n[2 + d], (char)('x' + d), (double)L, (double)width);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BoundaryGhostNodeBox(const Boundary *bnd, DM sw, PetscReal support, PetscInt n, const PetscReal u[], const PetscInt kind[], PetscReal box[6])
{
  ParticleFields  f;
  const PetscReal reach2 = 4 * support * support;

  PetscFunctionBeginUser;
  for (PetscInt d = 0; d < 3; d++) {
    box[d]     = PETSC_MAX_REAL;
    box[d + 3] = -PETSC_MAX_REAL;
  }
  if (bnd->type != BOUNDARY_MDBC) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; i < n; i++) {
    if (!KindIsWall(kind[i])) continue;
    PetscReal o[3], x[3];
    StateVecGet(f.lay.dim, &f.ghost[f.lay.dim * i], o);
    StateVecGet(f.lay.dim, &u[f.lay.dof * i], x);
    const PetscReal o2 = o[0] * o[0] + o[1] * o[1] + o[2] * o[2];
    if (o2 == 0 || o2 > reach2) continue; // as BoundaryApply: no fit
    const bool      fixed = KindIsFixedWall(kind[i]);
    const PetscReal r     = std::sqrt(o2);
    for (PetscInt d = 0; d < 3; d++) {
      box[d]     = PetscMin(box[d], fixed ? x[d] + o[d] : x[d] - r);
      box[d + 3] = PetscMax(box[d + 3], fixed ? x[d] + o[d] : x[d] + r);
    }
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BoundaryRebuild(Boundary *bnd, DM sw, PetscInt nghost, PetscInt ncell)
{
  ParticleFields f;

  PetscFunctionBeginUser;
  if (bnd->type != BOUNDARY_MDBC) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(ParticlesGetFields(sw, &f));
  PetscInt cap = bnd->cap;
  if (StateGrow(f.n, &cap)) {
    PetscCall(PetscFree2(bnd->rho, bnd->fitted));
    bnd->cap = cap;
    PetscCall(PetscMalloc2(bnd->cap, &bnd->rho, bnd->cap, &bnd->fitted));
  }
  bnd->offset = f.ghost;
  bnd->dim    = f.lay.dim;
  PetscCall(ParticlesRestoreFields(sw, &f));
  cap = bnd->ghost_cap;
  if (StateGrow(nghost, &cap)) {
    PetscCall(PetscFree(bnd->rho_ghost));
    bnd->ghost_cap = cap;
    PetscCall(PetscMalloc1(bnd->ghost_cap, &bnd->rho_ghost));
  }
  if (ncell > bnd->cell_cap) { // a rebalance may give the rank a larger cell grid
    PetscCall(PetscFree(bnd->fluid_cell));
    bnd->cell_cap = ncell;
    PetscCall(PetscMalloc1(bnd->cell_cap, &bnd->fluid_cell));
  }
  cap = bnd->normal_cap;
  if (bnd->normals && StateGrow(f.n + nghost, &cap)) { // the owned and the ghost arrays fit in the sorted one's size
    PetscCall(PetscFree3(bnd->normal, bnd->normal_own, bnd->normal_ghost));
    bnd->normal_cap = cap;
    PetscCall(PetscMalloc3(3 * cap, &bnd->normal, 3 * cap, &bnd->normal_own, 3 * cap, &bnd->normal_ghost));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Solves A y = b (4x4) by Gaussian elimination with partial pivoting; returns det A.
static PetscReal Solve4(PetscReal A[4][4], PetscReal b[4], PetscReal y[4])
{
  PetscReal det = 1;
  for (PetscInt k = 0; k < 4; k++) {
    PetscInt p = k;
    for (PetscInt r = k + 1; r < 4; r++)
      if (std::fabs(A[r][k]) > std::fabs(A[p][k])) p = r;
    if (p != k) {
      for (PetscInt c = 0; c < 4; c++) std::swap(A[k][c], A[p][c]);
      std::swap(b[k], b[p]);
      det = -det;
    }
    det *= A[k][k];
    if (A[k][k] == 0) return 0;
    for (PetscInt r = k + 1; r < 4; r++) {
      const PetscReal l = A[r][k] / A[k][k];
      for (PetscInt c = k; c < 4; c++) A[r][c] -= l * A[k][c];
      b[r] -= l * b[k];
    }
  }
  for (PetscInt k = 3; k >= 0; k--) {
    PetscReal s = b[k];
    for (PetscInt c = k + 1; c < 4; c++) s -= A[k][c] * y[c];
    y[k] = s / A[k][k];
  }
  return det;
}

BoundaryFit BoundaryExtrapolate(const Physics *ph, const CellList *cl, const Domain *dom, const PetscReal rho[], const PetscReal V[], const KindCode kind[], const PetscReal xb[3], const PetscReal off[3], NeighbourIndex nb[], PetscReal dx[], PetscReal dy[], PetscReal dz[], PetscReal r2[], PetscReal *rho_b)
{
  const Kernel   *k     = &ph->kernel;
  const PetscReal xg[3] = {xb[0] + off[0], xb[1] + off[1], xb[2] + off[2]};
  PetscReal       A[4][4] = {{0}}, b[4] = {0, 0, 0, 0}, y[4];
  PetscInt        nfluid = 0;
  const PetscInt  n      = CellListNeighboursOf(cl, xg, -1, CellListCellOf(cl, dom, xg), k->support2, nb, dx, dy, dz, r2);
  for (PetscInt q = 0; q < n; q++) {
    const PetscInt t = nb[q];
    if (!KindFluidSide(kind[t])) continue;
    const PetscReal e[3] = {dx[q], dy[q], dz[q]}, r = std::sqrt(r2[q]), W = KernelW(k, r), F = KernelF(k, r), Vt = V[t];
    const PetscReal row[4] = {W, F * e[0], F * e[1], F * e[2]}; // W and grad_g W
    for (PetscInt i = 0; i < 4; i++) {
      A[i][0] += Vt * row[i];
      for (PetscInt j = 0; j < 3; j++) A[i][j + 1] += Vt * row[i] * e[j];
      b[i] += Vt * rho[t] * row[i];
    }
    nfluid++;
  }
  if (!nfluid) {
    *rho_b = ph->rho0;
    return BOUNDARY_FIT_NONE;
  }
  const PetscReal shepard = b[0] / A[0][0];
  if (ph->dim == 2) A[2][2] = 1; // in the x-z plane the fit has no y gradient: its row and column are 0
  if (std::fabs(Solve4(A, b, y)) < BOUNDARY_DET_MIN) {
    *rho_b = shepard;
    return BOUNDARY_FIT_SHEPARD;
  }
  // y = (rho_g, -G): rho_b = rho_g + G . (x_b - x_g) = rho_g + (-G) . off
  *rho_b = y[0] + y[1] * off[0] + y[2] * off[1] + y[3] * off[2];
  return BOUNDARY_FIT_LINEAR;
}

void BoundaryOffsetAt(const Motion *mo, const PetscReal x0[3], const PetscReal off0[3], PetscReal t, PetscReal off[3])
{
  for (PetscInt d = 0; d < 3; d++) off[d] = off0[d];
  if (mo->type != MOTION_ROTATION && mo->type != MOTION_ROTATION_SINE && mo->type != MOTION_FLOATING) return; // a translation leaves it
  // The law is rigid: the ghost node moves as the point it was at t = 0.
  const PetscReal g0[3] = {x0[0] + off0[0], x0[1] + off0[1], x0[2] + off0[2]};
  PetscReal       xb[3], xg[3], v[3], a[3];
  MotionEvaluate(mo, x0, t, xb, v, a);
  MotionEvaluate(mo, g0, t, xg, v, a);
  for (PetscInt d = 0; d < 3; d++) off[d] = xg[d] - xb[d];
}

// The walls' unit normals at time t into bnd->normal (BoundaryNormals): the owned walls' from
// their ghost-node offsets, the ghosts' from their owners.
static PetscErrorCode NormalsApply(Boundary *bnd, const MotionTable *laws, const CellList *cl, const Halo *halo, PetscInt nown, const PetscInt own_group[], const PetscReal own_x0[], PetscReal t, const KindCode kind[])
{
  PetscFunctionBeginUser;
#pragma omp parallel for schedule(static)
  for (PetscInt s = 0; s < cl->np; s++) {
    const PetscInt i = cl->order[s];
    if (i >= nown) continue;
    PetscReal *n = &bnd->normal_own[3 * i], x0[3] = {0, 0, 0}, off0[3], off[3] = {0, 0, 0};
    StateVecGet(bnd->dim, &bnd->offset[bnd->dim * i], off0);
    if (own_x0) StateVecGet(bnd->dim, &own_x0[bnd->dim * i], x0);
    if (KindIsWall(kind[s])) BoundaryOffsetAt(laws->law[own_group[i]], x0, off0, t, off);
    const PetscReal r = std::sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]);
    for (PetscInt d = 0; d < 3; d++) n[d] = r > 0 ? off[d] / r : 0;
  }
  PetscCall(PetscSFBcastBegin(halo->sf, bnd->vec3, bnd->normal_own, bnd->normal_ghost, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, bnd->vec3, bnd->normal_own, bnd->normal_ghost, MPI_REPLACE));
#pragma omp parallel for schedule(static)
  for (PetscInt s = 0; s < cl->np; s++) {
    const PetscInt   i = cl->order[s];
    const PetscReal *n = i < nown ? &bnd->normal_own[3 * i] : &bnd->normal_ghost[3 * (i - nown)];
    for (PetscInt d = 0; d < 3; d++) bnd->normal[3 * s + d] = n[d];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BoundaryApply(Boundary *bnd, const Physics *ph, const MotionTable *laws, const Domain *dom, const CellList *cl, const Halo *halo, PetscInt nown, const PetscInt own_group[], const PetscReal own_x0[], const PetscReal own_m[], PetscReal t, PetscReal rho[], PetscReal c[], PetscReal P[], PetscReal V[], const KindCode kind[], const NeighbourLists *lists)
{
  const PetscReal reach2 = 4 * ph->kernel.support2; // a ghost node within a support of the surface
  PetscInt64      nfit[3] = {0, 0, 0};

  PetscFunctionBeginUser;
  if (bnd->type != BOUNDARY_MDBC) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscLogEventBegin(SPH_Boundary, 0, 0, 0, 0));
  CellListFlagCells(cl, bnd->fluid_cell, [&](PetscInt s) { return KindFluidSide(kind[s]); });
  // Owned particles' values, read by the pair loop through the sorted arrays. Each wall's fit
  // reads only fluid densities: no order dependence.
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : nfit[:3])
  for (PetscInt cell = 0; cell < cl->ncell; cell++)
    for (PetscInt s = cl->start[cell]; s < cl->start[cell + 1]; s++) {
      const PetscInt i = cl->order[s];
      if (i >= nown) continue;
      bnd->rho[i]    = rho[s];
      bnd->fitted[i] = false;
      if (!KindIsWall(kind[s])) continue;
      PetscReal x0[3] = {0, 0, 0}, off0[3], off[3];
      StateVecGet(bnd->dim, &bnd->offset[bnd->dim * i], off0);
      if (off0[0] * off0[0] + off0[1] * off0[1] + off0[2] * off0[2] > reach2 || (!off0[0] && !off0[1] && !off0[2]) || !CellListAnyNear(cl, bnd->fluid_cell, cell)) continue; // no fluid reaches it
      if (own_x0) StateVecGet(bnd->dim, &own_x0[bnd->dim * i], x0);
      BoundaryOffsetAt(laws->law[own_group[i]], x0, off0, t, off);
      NeighbourIndex *nb;
      PetscReal      *dx, *dy, *dz, *r2, rb, xb[3];
      NeighbourListsOfThread(lists, &nb, &dx, &dy, &dz, &r2);
      CellListPosition(cl, s, xb);
      const BoundaryFit fit = BoundaryExtrapolate(ph, cl, dom, rho, V, kind, xb, off, nb, dx, dy, dz, r2, &rb);
      nfit[fit]++;
      if (fit == BOUNDARY_FIT_LINEAR || bnd->fallback == MDBC_FALLBACK_SHEPARD) {
        bnd->rho[i]    = rb;
        bnd->fitted[i] = true;
      } else if (bnd->push_only) bnd->rho[i] = PetscMax(rho[s], ph->rho0); // else its own density, by the continuity equation
    }
  for (PetscInt f = 0; f < 3; f++) bnd->nfit[f] += nfit[f];
  // Ghost walls get their owner's value: a ghost node may need fluid beyond this rank's halo.
  PetscCall(PetscSFBcastBegin(halo->sf, MPIU_REAL, bnd->rho, bnd->rho_ghost, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, MPIU_REAL, bnd->rho, bnd->rho_ghost, MPI_REPLACE));
  for (PetscInt s = 0; s < cl->np; s++) {
    if (!KindIsWall(kind[s])) continue;
    const PetscInt i = cl->order[s];
    PairParticleSetEOS(ph, s, i < nown ? bnd->rho[i] : bnd->rho_ghost[i - nown], i < nown ? own_m[i] : halo->m[i - nown], false, rho, c, P, V);
  }
  if (bnd->normals) PetscCall(NormalsApply(bnd, laws, cl, halo, nown, own_group, own_x0, t, kind));
  PetscCall(PetscLogEventEnd(SPH_Boundary, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BoundarySummary(MPI_Comm comm, const Boundary *bnd)
{
  PetscInt64 n[3];

  PetscFunctionBeginUser;
  if (bnd->type != BOUNDARY_MDBC) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Allreduce(bnd->nfit, n, 3, MPIU_INT64, MPI_SUM, comm));
  const PetscReal all = PetscMax((PetscReal)(n[0] + n[1] + n[2]), 1);
  PetscCall(PetscPrintf(comm, "mdbc: wall densities by the first-order fit %.1f %%, ill-conditioned (%s) %.1f %%, no fluid in reach (%s) %.1f %% of %" PetscInt64_FMT " evaluations\n", 100 * n[2] / all, bnd->fallback == MDBC_FALLBACK_DBC ? "continuity" : "Shepard", 100 * n[1] / all, bnd->fallback == MDBC_FALLBACK_DBC ? "continuity" : "rho0", 100 * n[0] / all, n[0] + n[1] + n[2]));
  PetscFunctionReturn(PETSC_SUCCESS);
}
