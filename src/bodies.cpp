// Floating bodies (bodies.h).
#include "sph/bodies.h"
#include "sph/errors.h"
#include "sph/gather.h"
#include "sph/log.h"
#include <cmath>
#include <vector>

struct BodiesWork {
  std::vector<PetscReal> mine, result;
  OrderedGather          gather;
};

// Records of the owned particles of the bodies: (body, id, then nv values from get(i, values)).
template <class Get>
static PetscErrorCode GatherBodies(const Bodies *bo, const State *st, PetscInt nv, Get get)
{
  std::vector<PetscReal> &mine = bo->work->mine;

  PetscFunctionBeginUser;
  mine.clear();
  for (PetscInt i = 0; i < st->n; i++) {
    if (st->kind[i] != KIND_FLOATING) continue;
    PetscReal r[16];
    r[0] = (PetscReal)bo->of_group[st->group[i]];
    r[1] = (PetscReal)st->gid[i];
    if (get(i, r + 2)) mine.insert(mine.end(), r, r + 2 + nv);
  }
  PetscCall(OrderedGatherRun(st->comm, mine, 2 + nv, &bo->work->gather));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0 computed nb values per body into result; every rank gets them.
static PetscErrorCode ShareResult(const Bodies *bo, MPI_Comm comm, PetscInt nb)
{
  PetscFunctionBeginUser;
  bo->work->result.resize(bo->n * nb);
  PetscCallMPI(MPI_Bcast(bo->work->result.data(), (PetscMPIInt)(bo->n * nb), MPIU_REAL, 0, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0: mass, centroid, centre of mass and inertia [23] of body b from the records (b, id, x0).
static void BodyMassProperties(Body *b, PetscInt dim, PetscReal dp, const PetscReal *rec, size_t nrec, PetscReal out[17])
{
  PetscReal c[3] = {0, 0, 0}, I[9] = {0};
  for (size_t q = 0; q < nrec; q++)
    for (PetscInt d = 0; d < 3; d++) c[d] += rec[5 * q + 2 + d];
  for (PetscInt d = 0; d < 3; d++) c[d] /= (PetscReal)nrec;
  const PetscReal M  = b->par.density > 0 ? b->par.density * (PetscReal)nrec * std::pow(dp, (PetscReal)dim) : b->par.mass;
  const PetscReal mu = M / (PetscReal)nrec; // each particle a cube (2D: square) of side dp
  PetscReal       X0[3];
  for (PetscInt d = 0; d < 3; d++) X0[d] = b->par.com_set ? b->par.com[d] : c[d];
  for (size_t q = 0; q < nrec; q++) {
    const PetscReal *x = &rec[5 * q + 2], r[3] = {x[0] - X0[0], x[1] - X0[1], x[2] - X0[2]};
    const PetscReal  r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    for (PetscInt i = 0; i < 3; i++)
      for (PetscInt j = 0; j < 3; j++) I[3 * i + j] += mu * ((i == j ? r2 + dp * dp / 6 : 0) - r[i] * r[j]);
  }
  if (b->par.inertia_set) PetscArraycpy(I, b->par.inertia, 9);
  else if (dim == 2) { // only iyy acts in the plane
    const PetscReal iyy = I[4];
    for (PetscInt k = 0; k < 9; k++) I[k] = k % 4 == 0 ? 1 : 0;
    I[4] = iyy;
  }
  out[0] = (PetscReal)nrec;
  out[1] = M;
  for (PetscInt d = 0; d < 3; d++) out[2 + d] = c[d], out[5 + d] = X0[d];
  for (PetscInt k = 0; k < 9; k++) out[8 + k] = I[k];
}

// Each floating particle of sw at rest gets the velocity of its body's initial motion.
static PetscErrorCode InitialVelocities(const Bodies *bo, DM sw)
{
  ParticleFields f;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; i < f.n; i++) {
    if (f.kind[i] != KIND_FLOATING) continue;
    PetscReal x0[3], x[3], v[3], a[3];
    StateVecGet(f.lay.dim, &f.x0[f.lay.dim * i], x0);
    RigidEvaluate(&bo->body[bo->of_group[f.group[i]]].rm, x0, x, v, a);
    StateVecSet(f.lay.dim, &f.u[f.lay.dof * i + f.lay.v], v);
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodiesSetUp(MPI_Comm comm, Geometry *geo, const Physics *ph, const BodyForceParams *bf, const Domain *dom, DM sw, PetscBool restarted, Bodies *bo)
{
  enum { NB = 17 };
  State st; // the swarm's particles, as the gather reads them

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(bo, sizeof(*bo)));
  bo->dim = geo->dim, bo->dom = dom, bo->ph = ph, bo->bf = bf;
  for (PetscInt g = 0; g < geo->nobj; g++) {
    GeometryObject *o = &geo->obj[g];
    bo->of_group[g]   = -1;
    if (o->kind != KIND_FLOATING) continue;
    Body *b         = &bo->body[bo->n];
    bo->of_group[g] = bo->n++;
    b->group        = g;
    b->par          = o->body;
    PetscCall(PetscStrncpy(b->name, o->name, OBJECT_NAME_LEN));
    o->motion.rigid = &b->rm;
  }
  if (!bo->n) PetscFunctionReturn(PETSC_SUCCESS);
  bo->work = new BodiesWork();
  ParticleFields f;
  PetscCall(ParticlesGetFields(sw, &f));
  st.comm = comm, st.n = f.n, st.kind = f.kind, st.group = f.group, st.gid = f.gid;
  PetscCall(GatherBodies(bo, &st, 3, [&](PetscInt i, PetscReal *r) {
    StateVecGet(f.lay.dim, &f.x0[f.lay.dim * i], r);
    return true;
  }));
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  bo->work->result.assign(bo->n * NB, 0);
  if (!rank) {
    const std::vector<PetscReal> &all = bo->work->gather.all;
    for (size_t q0 = 0, q1; q0 < all.size(); q0 = q1) {
      const PetscInt k = (PetscInt)all[q0];
      for (q1 = q0; q1 < all.size() && (PetscInt)all[q1] == k; q1 += 5) {}
      BodyMassProperties(&bo->body[k], geo->dim, geo->dp, &all[q0], (q1 - q0) / 5, &bo->work->result[k * NB]);
    }
  }
  PetscCall(ShareResult(bo, comm, NB));
  for (PetscInt k = 0; k < bo->n; k++) {
    Body            *b = &bo->body[k];
    const PetscReal *r = &bo->work->result[k * NB];
    b->count           = (PetscInt64)r[0];
    b->mass            = r[1];
    PetscCheck(b->count > 0, comm, SPH_ERR_INPUT, "floating body %s has no particles", b->name);
    for (PetscInt d = 0; d < 3; d++) {
      b->c0[d]    = r[2 + d];
      b->rm.X0[d] = b->rm.X[d] = r[5 + d];
      b->rm.V[d]  = b->par.v0[d];
      b->rm.w[d]  = b->par.w0[d];
    }
    for (PetscInt j = 0; j < 9; j++) b->I0[j] = r[8 + j];
    b->rm.q[0] = 1;
    RigidQuaternionToMatrix(b->rm.q, b->rm.R);
  }
  if (!restarted) PetscCall(InitialVelocities(bo, sw));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodiesView(const Bodies *bo, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < bo->n; k++) {
    const Body      *b = &bo->body[k];
    const PetscReal *I = b->I0, *X = b->rm.X0;
    PetscCall(PetscViewerASCIIPrintf(viewer, "floating body %s: %" PetscInt64_FMT " particles, mass %g kg%s, centre of mass (%g, %g, %g) m, inertia about it [%g %g %g; %g %g %g; %g %g %g] kg m^2%s\n", b->name, b->count, (double)b->mass, bo->dim == 2 ? " per m" : "", (double)X[0], (double)X[1], (double)X[2], (double)I[0], (double)I[1], (double)I[2], (double)I[3], (double)I[4], (double)I[5], (double)I[6], (double)I[7], (double)I[8], bo->dim == 2 ? " per m (iyy acts)" : ""));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodiesOpen(Bodies *bo, MPI_Comm comm, const char dir[], PetscInt restart_step)
{
  char file[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < bo->n; k++) {
    PetscCall(PetscSNPrintf(file, sizeof(file), "%s/body_%s.csv", dir, bo->body[k].name));
    PetscCall(CsvOpen(comm, &bo->body[k].csv, file, "step,time,x,y,z,q0,q1,q2,q3,roll,pitch,yaw,vx,vy,vz,wx,wy,wz,fx,fy,fz,mx,my,mz", restart_step));
    PetscCall(PetscPrintf(comm, "bodies: the motion of %s -> %s\n", bo->body[k].name, file));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0: the rigid motion [22] of body b fitted to its records (b, id, x, v, x0), 13 values into
// out: X, q, V, w; and the largest distance of a particle from its fitted place into b->deform.
// Positions are first taken to the periodic images next to the body's first particle.
static void BodyFit(Body *b, const Domain *dom, PetscInt dim, PetscReal *rec, size_t nrec, PetscReal out[13])
{
  enum { NR = 11 };
  const PetscReal ref[3] = {rec[2], rec[3], rec[4]};
  PetscReal       c[3] = {0, 0, 0}, Vb[3] = {0, 0, 0}, S[9] = {0}, J[9] = {0}, L[3] = {0, 0, 0};
  for (size_t q = 0; q < nrec; q++) {
    PetscReal *x = &rec[NR * q + 2];
    DomainNearestImage(dom, ref, x);
    for (PetscInt d = 0; d < 3; d++) c[d] += x[d], Vb[d] += x[3 + d];
  }
  for (PetscInt d = 0; d < 3; d++) c[d] /= (PetscReal)nrec, Vb[d] /= (PetscReal)nrec;
  for (size_t q = 0; q < nrec; q++) {
    const PetscReal *x = &rec[NR * q + 2], *v = x + 3, *x0 = x + 6;
    const PetscReal  r[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]}, r0[3] = {x0[0] - b->c0[0], x0[1] - b->c0[1], x0[2] - b->c0[2]};
    const PetscReal  u[3] = {v[0] - Vb[0], v[1] - Vb[1], v[2] - Vb[2]}, r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    PetscReal        ru[3];
    RigidCross(r, u, ru);
    for (PetscInt i = 0; i < 3; i++) {
      L[i] += ru[i];
      for (PetscInt j = 0; j < 3; j++) {
        S[3 * i + j] += r0[i] * r[j];
        J[3 * i + j] += (i == j ? r2 : 0) - r[i] * r[j];
      }
    }
  }
  RigidMotion    *rm = &b->rm;
  const PetscBool free_rot[3] = {(PetscBool)!b->par.fix[3], (PetscBool)!b->par.fix[4], (PetscBool)!b->par.fix[5]};
  PetscReal       q[4], R[9], w[3], d0[3], e[3], we[3];
  RigidFitRotation(S, dim, q);
  RigidQuaternionToMatrix(q, R);
  if (!RigidSolve3(J, L, free_rot, w)) w[0] = w[1] = w[2] = 0; // a line of particles: no spin about it
  for (PetscInt d = 0; d < 3; d++) d0[d] = rm->X0[d] - b->c0[d];
  RigidMatVec(R, d0, e);
  RigidCross(w, e, we);
  for (PetscInt d = 0; d < 3; d++) {
    out[d]      = c[d] + e[d];
    out[7 + d]  = b->par.fix[d] ? 0 : Vb[d] + we[d];
    out[10 + d] = w[d];
  }
  for (PetscInt k = 0; k < 4; k++) out[3 + k] = q[k];
  for (size_t n = 0; n < nrec; n++) {
    const PetscReal *x = &rec[NR * n + 2], *x0 = x + 6, g[3] = {x0[0] - rm->X0[0], x0[1] - rm->X0[1], x0[2] - rm->X0[2]};
    PetscReal        y[3], dist = 0;
    RigidMatVec(R, g, y);
    for (PetscInt d = 0; d < 3; d++) dist += PetscSqr(out[d] + y[d] - x[d]);
    b->deform = PetscMax(b->deform, std::sqrt(dist));
  }
}

// Calls body(k, first record, count) for each body's run of records in the gathered list.
template <class Each>
static void ForEachBody(std::vector<PetscReal> &all, PetscInt nr, Each body)
{
  for (size_t q0 = 0, q1; q0 < all.size(); q0 = q1) {
    const PetscInt k = (PetscInt)all[q0];
    for (q1 = q0; q1 < all.size() && (PetscInt)all[q1] == k; q1 += nr) {}
    body(k, &all[q0], (q1 - q0) / nr);
  }
}

PetscErrorCode BodiesKinematics(Bodies *bo, const State *st, const PetscReal u[])
{
  enum { NB = 13 };
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  if (!bo->n) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(GatherBodies(bo, st, 9, [&](PetscInt i, PetscReal *r) {
    const PetscReal *ui = &u[st->lay.dof * i];
    StateVecGet(st->lay.dim, ui, r);
    StateVecGet(st->lay.dim, &ui[st->lay.v], r + 3);
    StateVecGet(st->lay.dim, &st->x0[st->lay.dim * i], r + 6);
    return true;
  }));
  PetscCallMPI(MPI_Comm_rank(st->comm, &rank));
  bo->work->result.assign(bo->n * NB, 0);
  if (!rank) ForEachBody(bo->work->gather.all, 11, [&](PetscInt k, PetscReal *rec, size_t n) { BodyFit(&bo->body[k], bo->dom, bo->dim, rec, n, &bo->work->result[k * NB]); });
  PetscCall(ShareResult(bo, st->comm, NB));
  for (PetscInt k = 0; k < bo->n; k++) {
    RigidMotion     *rm = &bo->body[k].rm;
    const PetscReal *r  = &bo->work->result[k * NB];
    for (PetscInt d = 0; d < 3; d++) rm->X[d] = r[d], rm->V[d] = r[7 + d], rm->w[d] = r[10 + d];
    for (PetscInt j = 0; j < 4; j++) rm->q[j] = r[3 + j];
    RigidQuaternionToMatrix(rm->q, rm->R);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0: body b's force and moment from its records (b, id, m f, x), then the Newton-Euler
// accelerations [24, 25] (docs/model.md), held degrees of freedom removed: 12 values into out: A, alpha, F, T.
static void BodyAccelerations(const Bodies *bo, const Body *b, const PetscReal *rec, size_t nrec, PetscReal out[12])
{
  const RigidMotion *rm = &b->rm;
  PetscReal          F[3] = {0, 0, 0}, T[3] = {0, 0, 0}, I[9], RI[9], Iw[3], wIw[3], rhs[3], alpha[3];
  for (size_t q = 0; q < nrec; q++) {
    const PetscReal *f = &rec[8 * q + 2], *x = f + 3, r[3] = {x[0] - rm->X[0], x[1] - rm->X[1], x[2] - rm->X[2]};
    PetscReal        rf[3];
    RigidCross(r, f, rf);
    for (PetscInt d = 0; d < 3; d++) F[d] += f[d], T[d] += rf[d];
  }
  for (PetscInt i = 0; i < 3; i++) // I = R I0 R^T
    for (PetscInt j = 0; j < 3; j++) RI[3 * i + j] = rm->R[3 * i] * b->I0[j] + rm->R[3 * i + 1] * b->I0[3 + j] + rm->R[3 * i + 2] * b->I0[6 + j];
  for (PetscInt i = 0; i < 3; i++)
    for (PetscInt j = 0; j < 3; j++) I[3 * i + j] = RI[3 * i] * rm->R[3 * j] + RI[3 * i + 1] * rm->R[3 * j + 1] + RI[3 * i + 2] * rm->R[3 * j + 2];
  RigidMatVec(I, rm->w, Iw);
  RigidCross(rm->w, Iw, wIw);
  for (PetscInt d = 0; d < 3; d++) rhs[d] = T[d] - wIw[d];
  const PetscBool free_rot[3] = {(PetscBool)!b->par.fix[3], (PetscBool)!b->par.fix[4], (PetscBool)!b->par.fix[5]};
  if (!RigidSolve3(I, rhs, free_rot, alpha)) alpha[0] = alpha[1] = alpha[2] = 0;
  for (PetscInt d = 0; d < 3; d++) {
    out[d]     = b->par.fix[d] ? 0 : F[d] / b->mass + BodyForceComponent(bo->ph, bo->bf, rm->X, d);
    out[3 + d] = alpha[d];
    out[6 + d] = F[d];
    out[9 + d] = T[d];
  }
}

// Rank 0: the rows of body_NAME.csv.
static PetscErrorCode WriteRows(Bodies *bo)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < bo->n; k++) {
    Body              *b  = &bo->body[k];
    const RigidMotion *rm = &b->rm;
    PetscReal          row[22], X[3] = {rm->X[0], rm->X[1], rm->X[2]};
    for (PetscInt d = 0; d < 3; d++) // in the periodic domain
      if (bo->dom->periodic[d]) {
        const PetscReal L = bo->dom->hi[d] - bo->dom->lo[d];
        X[d] -= L * std::floor((X[d] - bo->dom->lo[d]) / L);
      }
    for (PetscInt d = 0; d < 3; d++) {
      row[d]      = X[d];
      row[10 + d] = rm->V[d];
      row[13 + d] = rm->w[d];
      row[16 + d] = b->F[d];
      row[19 + d] = b->T[d];
    }
    for (PetscInt j = 0; j < 4; j++) row[3 + j] = rm->q[j];
    RigidRollPitchYaw(rm->R, &row[7]);
    PetscCall(CsvRow(&b->csv, bo->step, bo->t, 22, row));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodiesDynamics(Bodies *bo, const State *st, const Halo *halo, const RhsWork *w, const CellList *cl, PetscReal t)
{
  enum { NB = 12 };
  std::vector<PetscReal> &mine = bo->work->mine;
  PetscMPIInt             rank;

  PetscFunctionBeginUser;
  if (!bo->n) PetscFunctionReturn(PETSC_SUCCESS);
  mine.clear();
  for (PetscInt s = 0; s < cl->np; s++) {
    const PetscInt i = cl->order[s];
    if (i >= st->n || w->kind[s] != KIND_FLOATING) continue;
    // Fluid, walls and other bodies push a body; its own particles do not.
    const auto group = [&](NeighbourIndex t) { const PetscInt j = cl->order[t]; return j < st->n ? st->group[j] : halo->group[j - st->n]; };
    const auto pulls = [&](NeighbourIndex t) { return KindFluidSide(w->kind[t]) || (KindIsWall(w->kind[t]) && group(t) != st->group[i]); };
    PetscReal  fp[3], fv[3], x[3];
    CellListPosition(cl, s, x);
    if (!RhsWallForce(bo->ph, w, cl, s, pulls, fp, fv)) continue;
    const PetscInt k = bo->of_group[st->group[i]];
    DomainNearestImage(bo->dom, bo->body[k].rm.X, x);
    const PetscReal m = st->m[i], r[8] = {(PetscReal)k, (PetscReal)st->gid[i], m * (fp[0] + fv[0]), m * (fp[1] + fv[1]), m * (fp[2] + fv[2]), x[0], x[1], x[2]};
    mine.insert(mine.end(), r, r + 8);
  }
  PetscCall(OrderedGatherRun(st->comm, mine, 8, &bo->work->gather));
  PetscCallMPI(MPI_Comm_rank(st->comm, &rank));
  bo->work->result.assign(bo->n * NB, 0);
  if (!rank) { // a body with nothing in reach has no records: gravity alone
    for (PetscInt k = 0; k < bo->n; k++) BodyAccelerations(bo, &bo->body[k], NULL, 0, &bo->work->result[k * NB]);
    ForEachBody(bo->work->gather.all, 8, [&](PetscInt k, PetscReal *rec, size_t n) { BodyAccelerations(bo, &bo->body[k], rec, n, &bo->work->result[k * NB]); });
  }
  PetscCall(ShareResult(bo, st->comm, NB));
  for (PetscInt k = 0; k < bo->n; k++) {
    Body            *b = &bo->body[k];
    const PetscReal *r = &bo->work->result[k * NB];
    for (PetscInt d = 0; d < 3; d++) b->rm.A[d] = r[d], b->rm.alpha[d] = r[3 + d], b->F[d] = r[6 + d], b->T[d] = r[9 + d];
  }
  if (bo->pending) {
    PetscCheck(std::fabs(t - bo->t) <= 1e-12 * PetscMax(std::fabs(t), 1), st->comm, PETSC_ERR_PLIB, "bodies sampled at t = %.17g s, requested at t = %.17g s", (double)t, (double)bo->t);
    PetscCall(WriteRows(bo));
    bo->pending = PETSC_FALSE;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

void BodiesRates(const Bodies *bo, const State *st, PetscReal f[])
{
  if (!bo->n) return;
  for (PetscInt i = 0; i < st->n; i++) {
    if (st->kind[i] != KIND_FLOATING) continue;
    PetscReal x0[3], x[3], v[3], a[3];
    StateVecGet(st->lay.dim, &st->x0[st->lay.dim * i], x0);
    RigidEvaluate(&bo->body[bo->of_group[st->group[i]]].rm, x0, x, v, a);
    StateVecSet(st->lay.dim, &f[st->lay.dof * i], v);
    StateVecSet(st->lay.dim, &f[st->lay.dof * i + st->lay.v], a);
  }
}

PetscErrorCode BodiesSummary(const Bodies *bo, MPI_Comm comm)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < bo->n; k++) {
    const Body *b = &bo->body[k];
    PetscReal   rpy[3];
    RigidRollPitchYaw(b->rm.R, rpy);
    PetscCall(PetscPrintf(comm, "floating body %s: centre of mass (%.6g, %.6g, %.6g) m, roll %.4g, pitch %.4g, yaw %.4g degrees; its particles stayed within %.3g m of rigid motion\n", b->name, (double)b->rm.X[0], (double)b->rm.X[1], (double)b->rm.X[2], (double)(rpy[0] * 180 / PETSC_PI), (double)(rpy[1] * 180 / PETSC_PI), (double)(rpy[2] * 180 / PETSC_PI), (double)b->deform));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode BodiesDestroy(Bodies *bo)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < bo->n; k++) PetscCall(CsvClose(&bo->body[k].csv));
  delete bo->work;
  bo->work = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}
