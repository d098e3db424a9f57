// Loads on walls: forces and moments, and the wall method's pressure gauges (loads.h).
#include "sph/loads.h"
#include "sph/errors.h"
#include "sph/log.h"
#include <algorithm>
#include <cmath>
#include <vector>

PetscErrorCode LoadsSetUp(MPI_Comm comm, const Geometry *geo, const Boundary *bnd, Probes *pr, Loads *ld)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(ld, sizeof(*ld)));
  ld->gather = new OrderedGather();
  for (PetscInt g = 0; g < geo->nobj; g++) {
    const GeometryObject *o = &geo->obj[g];
    ld->of_group[g]         = -1;
    if (!o->force) continue;
    const PetscInt k = ld->nforce++;
    ld->of_group[g]  = k;
    ld->group[k]     = g;
    for (PetscInt d = 0; d < 3; d++) ld->point[k][d] = o->force_point[d];
    PetscCall(PetscStrncpy(ld->name[k], o->name, OBJECT_NAME_LEN));
  }
  if (pr->npressure && pr->pressure_method == PRESSURE_WALL) {
    PetscCheck(bnd->type == BOUNDARY_MDBC, comm, SPH_ERR_INPUT, "-sph_gauge_pressure_method wall needs -sph_boundary mdbc: only mDBC gives the wall particles the fluid's pressure");
    ld->gauges = pr;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode LoadsOpen(Loads *ld, MPI_Comm comm, const char dir[], PetscInt restart_step)
{
  char file[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < ld->nforce; k++) {
    PetscCall(PetscSNPrintf(file, sizeof(file), "%s/force_%s.csv", dir, ld->name[k]));
    PetscCall(CsvOpen(comm, &ld->csv[k], file, "step,time,fx,fy,fz,fx_pressure,fy_pressure,fz_pressure,fx_viscous,fy_viscous,fz_viscous,mx,my,mz", restart_step));
    PetscCall(PetscPrintf(comm, "loads: the fluid's force and moment about (%g, %g, %g) on %s -> %s\n", (double)ld->point[k][0], (double)ld->point[k][1], (double)ld->point[k][2], ld->name[k], file));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Per owned particle of a force object with fluid in reach: (object, id, m_b fp, m_b fv, x_b).
static void ForceRecords(const Loads *ld, Rhs *rhs, const State *st, const CellList *cl, std::vector<PetscReal> &rec)
{
  const RhsWork *w = &rhs->work;
  for (PetscInt s = 0; s < cl->np; s++) {
    const PetscInt i = cl->order[s];
    if (i >= st->n || ld->of_group[st->group[i]] < 0) continue;
    PetscReal fp[3], fv[3], x[3];
    if (!RhsWallForce(rhs->ph, w, cl, s, [&](NeighbourIndex t) { return KindFluidSide(w->kind[t]); }, fp, fv)) continue;
    CellListPosition(cl, s, x);
    const PetscReal m = st->m[i], r[11] = {(PetscReal)ld->of_group[st->group[i]], (PetscReal)st->gid[i], m * fp[0], m * fp[1], m * fp[2], m * fv[0], m * fv[1], m * fv[2], x[0], x[1], x[2]};
    rec.insert(rec.end(), r, r + 11);
  }
}

// Per gauge and owned wall particle within a kernel support of it: (gauge, id, V W, V W p).
static void GaugeRecords(const Loads *ld, Rhs *rhs, const State *st, const CellList *cl, std::vector<PetscReal> &rec)
{
  const RhsWork  *w  = &rhs->work;
  const Kernel   *k  = &rhs->ph->kernel;
  const Probes   *pr = ld->gauges;
  NeighbourIndex *nb;
  PetscReal      *bx, *by, *bz, *br2;
  NeighbourListsOfThread(&w->lists, &nb, &bx, &by, &bz, &br2);
  for (PetscInt g = 0; g < pr->npressure; g++) {
    const PetscReal *y = &pr->pressure_xyz[3 * g];
    const PetscInt   n = CellListNeighboursOf(cl, y, -1, CellListCellOf(cl, rhs->dom, y), k->support2, nb, bx, by, bz, br2);
    for (PetscInt q = 0; q < n; q++) {
      const NeighbourIndex t = nb[q];
      const PetscInt       i = cl->order[t];
      if (i >= st->n || !KindIsWall(w->kind[t])) continue;
      const PetscReal vw   = w->V[t] * KernelW(k, std::sqrt(br2[q]));
      const PetscReal r[4] = {(PetscReal)g, (PetscReal)st->gid[i], vw, vw * PhysicsPressure(rhs->ph, w->rho[t])};
      rec.insert(rec.end(), r, r + 4);
    }
  }
}

// Rank 0: the forces, their parts and moments of the sorted records -> force_NAME.csv.
static PetscErrorCode WriteForces(Loads *ld, const std::vector<PetscReal> &all)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < ld->nforce; k++) {
    PetscReal row[12] = {0}; // F, its pressure part, its viscous part, M
    for (size_t q = 0; q < all.size(); q += 11) {
      if ((PetscInt)all[q] != k) continue;
      const PetscReal *fp = &all[q + 2], *fv = &all[q + 5], *x = &all[q + 8], *c = ld->point[k];
      const PetscReal  f[3] = {fp[0] + fv[0], fp[1] + fv[1], fp[2] + fv[2]}, e[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
      for (PetscInt d = 0; d < 3; d++) {
        row[d] += f[d];
        row[3 + d] += fp[d];
        row[6 + d] += fv[d];
      }
      row[9] += e[1] * f[2] - e[2] * f[1];
      row[10] += e[2] * f[0] - e[0] * f[2];
      row[11] += e[0] * f[1] - e[1] * f[0];
    }
    PetscCall(CsvRow(&ld->csv[k], ld->step, ld->t, 12, row));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0: each gauge's Shepard average of the sorted records -> gauge_pressure.csv.
static PetscErrorCode WriteGauges(Loads *ld, const std::vector<PetscReal> &all)
{
  Probes *pr = ld->gauges;

  PetscFunctionBeginUser;
  for (PetscInt g = 0; g < pr->npressure; g++) {
    PetscReal num = 0, den = 0;
    for (size_t q = 0; q < all.size(); q += 4)
      if ((PetscInt)all[q] == g) {
        den += all[q + 2];
        num += all[q + 3];
      }
    pr->last_pressure[g] = den > 0 ? num / den : NAN;
  }
  PetscCall(CsvRow(&pr->f_pressure, ld->step, ld->t, pr->npressure, pr->last_pressure));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode LoadsSample(Loads *ld, Rhs *rhs, const State *st, const CellList *cl, PetscReal t)
{
  std::vector<PetscReal> mine;

  PetscFunctionBeginUser;
  if (!ld->pending) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCheck(std::fabs(t - ld->t) <= 1e-12 * PetscMax(std::fabs(t), 1), st->comm, PETSC_ERR_PLIB, "loads sampled at t = %.17g s, requested at t = %.17g s", (double)t, (double)ld->t);
  PetscCall(PetscLogEventBegin(SPH_Probes, 0, 0, 0, 0));
  if (ld->nforce) {
    ForceRecords(ld, rhs, st, cl, mine);
    PetscCall(OrderedGatherRun(st->comm, mine, 11, ld->gather));
    PetscCall(WriteForces(ld, ld->gather->all));
  }
  if (ld->gauges) {
    mine.clear();
    GaugeRecords(ld, rhs, st, cl, mine);
    PetscCall(OrderedGatherRun(st->comm, mine, 4, ld->gather));
    PetscCall(WriteGauges(ld, ld->gather->all));
  }
  ld->pending = PETSC_FALSE;
  PetscCall(PetscLogEventEnd(SPH_Probes, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode LoadsDestroy(Loads *ld)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < ld->nforce; k++) PetscCall(CsvClose(&ld->csv[k]));
  delete ld->gather;
  ld->gather = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}
