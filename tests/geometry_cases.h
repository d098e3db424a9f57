#pragma once
// What the geometry tests share (tests/test_geometry.cpp, tests/test_mesh.cpp): a case built from
// an options string with its particles gathered on rank 0, checks that rank 0 decides, and the
// count of a shape's particles against its volume.
#include "sph/geometry.h"
#include "sph/errors.h"
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#define NDATA 12 // per particle: x, v, x0, density, kind, group
struct Particle {
  PetscReal x[3], v[3], x0[3], rho;
  PetscInt  kind, group;
  bool      operator==(const Particle &o) const
  {
    for (PetscInt d = 0; d < 3; d++)
      if (x[d] != o.x[d] || v[d] != o.v[d] || x0[d] != o.x0[d]) return false;
    return rho == o.rho && kind == o.kind && group == o.group;
  }
};
typedef std::map<PetscInt64, Particle> ParticleMap; // by global id

static bool failed = false;
// Records a check; rank 0's verdict holds (it has the gathered particles).
static PetscErrorCode Check(MPI_Comm comm, bool ok, const char *what)
{
  int v = ok;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Bcast(&v, 1, MPI_INT, 0, comm));
  PetscCall(PetscPrintf(comm, "  %-78s %s\n", what, v ? "ok" : "FAIL"));
  failed = failed || !v;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Builds the case given by opts on comm (geometry, then particles in a domain around them) and
// gathers every particle on rank 0. Every option in opts must have been used.
static PetscErrorCode BuildCase(MPI_Comm comm, const std::string &opts, Geometry *geo, ParticleMap &all, Physics *phys = NULL)
{
  PetscOptions o;
  Domain       dom;
  DM           sw;
  Physics      ph;
  PetscMPIInt  size, rank;
  PetscInt     nleft;
  char       **names, **values;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(PetscOptionsCreate(&o));
  PetscCall(PetscOptionsInsertString(o, opts.c_str()));
  PetscCall(PetscOptionsPush(o));
  PetscInt dim;
  PetscCall(SpaceSetFromOptions(comm, &dim));
  PetscCall(GeometrySetFromOptions(comm, dim, geo));
  // The particles need only the density's EOS: water, c0 = 10 m/s.
  PetscCall(PetscMemzero(&ph, sizeof(ph)));
  ph.rho0 = 1000;
  ph.gamma = 7;
  ph.c0    = 10;
  ph.B     = ph.rho0 * ph.c0 * ph.c0 / ph.gamma;
  ph.g[2]  = -9.81;
  PetscReal lo[3], hi[3];
  for (PetscInt d = 0; d < 3; d++) {
    lo[d] = geo->bbox[d] - geo->dp;
    hi[d] = geo->bbox[d + 3] + geo->dp;
  }
  PetscCall(DomainSetFromOptions(comm, dim, &dom));
  PetscCall(DomainCreate(comm, lo, hi, 2.4 * geo->dp, &dom));
  PetscCall(ParticlesCreate(comm, dim, FIELD_FOR_ALL, &sw));
  PetscCall(GeometryCreateParticles(geo, &ph, &dom, sw));
  if (phys) *phys = ph;

  ParticleFields f;
  PetscCall(ParticlesGetFields(sw, &f));
  std::vector<PetscReal> mine((NDATA + 1) * f.n), every;
  for (PetscInt i = 0; i < f.n; i++) {
    PetscReal *m = &mine[(NDATA + 1) * i];
    StateVecGet(f.lay.dim, &f.u[f.lay.dof * i], m);
    StateVecGet(f.lay.dim, &f.u[f.lay.dof * i + f.lay.v], m + 3);
    StateVecGet(f.lay.dim, &f.x0[f.lay.dim * i], m + 6);
    m[9]  = f.u[f.lay.dof * i + f.lay.rho];
    m[10] = f.kind[i];
    m[11] = f.group[i];
    m[12] = (PetscReal)f.gid[i]; // exact below 2^53
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscMPIInt              n = (PetscMPIInt)mine.size(), total = 0; // reals
  std::vector<PetscMPIInt> counts(size), displs(size);
  PetscCallMPI(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm));
  for (PetscMPIInt r = 0; r < size; r++) {
    displs[r] = total;
    total += counts[r];
  }
  every.resize(rank ? 0 : total);
  PetscCallMPI(MPI_Gatherv(mine.data(), n, MPIU_REAL, every.data(), counts.data(), displs.data(), MPIU_REAL, 0, comm));
  all.clear();
  for (size_t i = 0; i < every.size(); i += NDATA + 1) {
    const PetscReal *m   = &every[i];
    const PetscInt64 gid = (PetscInt64)m[NDATA];
    if (all.count(gid)) all[-1 - gid] = Particle(); // a duplicate id: the id checks fail
    Particle &p = all[gid];
    for (PetscInt d = 0; d < 3; d++) {
      p.x[d]  = m[d];
      p.v[d]  = m[3 + d];
      p.x0[d] = m[6 + d];
    }
    p.rho   = m[9];
    p.kind  = (PetscInt)m[10];
    p.group = (PetscInt)m[11];
  }
  PetscCall(DMDestroy(&sw));
  PetscCall(DomainDestroy(&dom));
  PetscCall(PetscOptionsLeftGet(o, &nleft, &names, &values));
  for (PetscInt i = 0; i < nleft; i++) PetscCall(PetscPrintf(comm, "  test case option -%s was not used\n", names[i]));
  PetscCheck(nleft == 0, comm, PETSC_ERR_ARG_WRONG, "the test case has unused options: a typo in the test");
  PetscCall(PetscOptionsLeftRestore(o, &nleft, &names, &values));
  PetscCall(PetscOptionsPop());
  PetscCall(PetscOptionsDestroy(&o));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Global ids are 0..count-1, each once.
// Rank independence: the particles all of comm made from opts, ids included, equal those
// rank 0 makes alone.
static PetscErrorCode CheckAsOneRank(MPI_Comm comm, const std::string &opts, const ParticleMap &all)
{
  PetscMPIInt rank;
  bool        same = true;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    Geometry    g1;
    ParticleMap serial;
    PetscCall(BuildCase(PETSC_COMM_SELF, opts, &g1, serial));
    same = serial == all;
    PetscCall(GeometryDestroy(&g1));
  }
  PetscCall(Check(comm, same, "particles and ids equal those made on one rank"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static bool IdsComplete(const Geometry *geo, const ParticleMap &all)
{
  return (PetscInt64)all.size() == geo->count && !all.empty() && all.begin()->first == 0 && all.rbegin()->first == geo->count - 1;
}

static std::string Num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// A shape case: its options, and what it fills: V, its volume (2D: area), and A, the area of its
// surface (2D: the perimeter).
struct ShapeCase {
  const char *what;
  std::string opts;
  double      V, A;
};

// Each case makes N particles with |N dp^d - V| <= A dp, global ids 0..N-1 each once (in 2D all at y = 0).
static inline PetscErrorCode CheckShapeCases(MPI_Comm comm, const std::vector<ShapeCase> &cases, PetscInt dim, double dp)
{
  const double cell = std::pow(dp, (double)dim);

  PetscFunctionBeginUser;
  for (const ShapeCase &c : cases) {
    Geometry    geo;
    ParticleMap all;
    PetscCall(BuildCase(comm, c.opts, &geo, all));
    PetscInt64 N     = 0;
    bool       plane = true;
    for (const auto &p : all) {
      N += p.second.group == 0;
      plane = plane && p.second.x[1] == 0 && p.second.x0[1] == 0;
    }
    const double err = std::fabs(N * cell - c.V), tol = c.A * dp;
    PetscCall(PetscPrintf(comm, "%s: N = %" PetscInt64_FMT ", N dp^%" PetscInt_FMT " = %.6g, %s = %.6g m^%" PetscInt_FMT ", |N dp^d - %s| = %.3g <= %s dp = %.3g\n", c.what, N, dim, N * cell, dim == 3 ? "V" : "A", c.V, dim, dim == 3 ? "V" : "A", err, dim == 3 ? "A" : "P", tol));
    PetscCall(Check(comm, !all.empty() && err <= tol, dim == 3 ? "count within one lattice layer of the volume" : "count within one lattice layer of the area"));
    if (dim == 2) PetscCall(Check(comm, plane, "every particle at y = 0"));
    PetscCall(Check(comm, IdsComplete(&geo, all) && N == geo.obj[0].count, "global ids 0..N-1 once each, counts agree with GeometrySetFromOptions"));
    PetscCall(GeometryDestroy(&geo));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The tests' main: PETSc around run, exit status 1 if a check failed (2 on an error).
static inline int GeometryTestMain(int argc, char **argv, PetscErrorCode (*run)(void))
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  const int status = ErrorsExitStatus(run());
  if (status > 1) return status;
  PetscCall(PetscFinalize());
  return status ? status : (failed ? 1 : 0);
}
