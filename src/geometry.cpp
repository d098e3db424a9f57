#include "sph/geometry.h"
#include <cmath>
#include <vector>

// The embedded default: Martin & Moyce's n^2 = 2 column (a = 2.25 in) in a narrow 3D tank.
static const PetscReal default_a = 0.05715;

PetscErrorCode GeometrySetFromOptions(MPI_Comm comm, Geometry *geo)
{
  PetscInt  nf = 6 * GEOMETRY_MAX_BOXES, nt = 6;
  PetscReal fluid[6 * GEOMETRY_MAX_BOXES];
  PetscBool set;

  PetscFunctionBeginUser;
  const PetscReal a = default_a;
  geo->dp          = a / 10;
  geo->tank_layers = 3;
  geo->tank_lid    = PETSC_FALSE;
  const PetscReal tank[6] = {0, 0, 0, 6 * a, 0.4 * a, 2.5 * a};
  const PetscReal col[6]  = {0, 0, 0, a, 0.4 * a, 2 * a};
  PetscOptionsBegin(comm, NULL, "Geometry options", NULL);
  PetscCall(PetscOptionsReal("-sph_dp", "Particle spacing [m]", NULL, geo->dp, &geo->dp, NULL));
  PetscCall(PetscOptionsRealArray("-sph_fluid_box", "Fluid boxes xmin,ymin,zmin,xmax,ymax,zmax [m], 6 values per box", NULL, fluid, &nf, &set));
  if (set) {
    PetscCheck(nf > 0 && nf % 6 == 0, comm, PETSC_ERR_ARG_WRONG, "-sph_fluid_box takes 6 values per box, got %" PetscInt_FMT, nf);
    geo->nfluid = nf / 6;
    for (PetscInt b = 0; b < geo->nfluid; b++)
      for (PetscInt c = 0; c < 6; c++) geo->fluid[b][c] = fluid[6 * b + c];
  } else {
    geo->nfluid = 1;
    for (PetscInt c = 0; c < 6; c++) geo->fluid[0][c] = col[c];
  }
  PetscCall(PetscArraycpy(geo->tank_box, tank, 6));
  geo->tank = PETSC_TRUE;
  PetscCall(PetscOptionsRealArray("-sph_tank_box", "Inner faces of the tank xmin,ymin,zmin,xmax,ymax,zmax [m]", NULL, geo->tank_box, &nt, &set));
  PetscCheck(!set || nt == 6, comm, PETSC_ERR_ARG_WRONG, "-sph_tank_box takes 6 values, got %" PetscInt_FMT, nt);
  PetscCall(PetscOptionsBool("-sph_tank", "Build the tank (false: no walls)", NULL, geo->tank, &geo->tank, NULL));
  PetscCall(PetscOptionsInt("-sph_tank_layers", "Layers of boundary particles in the tank walls", NULL, geo->tank_layers, &geo->tank_layers, NULL));
  PetscCall(PetscOptionsBool("-sph_tank_lid", "Close the tank at the top", NULL, geo->tank_lid, &geo->tank_lid, NULL));
  PetscOptionsEnd();

  PetscCheck(geo->dp > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_dp %g must be positive", (double)geo->dp);
  PetscCheck(geo->tank_layers >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_tank_layers %" PetscInt_FMT " must be at least 1", geo->tank_layers);
  geo->Hmax = 0;
  for (PetscInt d = 0; d < 3; d++) {
    geo->bbox[d]     = PETSC_MAX_REAL;
    geo->bbox[d + 3] = PETSC_MIN_REAL;
  }
  for (PetscInt b = 0; b < geo->nfluid; b++) {
    const PetscReal *f = geo->fluid[b];
    for (PetscInt d = 0; d < 3; d++) {
      PetscCheck(f[d + 3] > f[d], comm, PETSC_ERR_ARG_OUTOFRANGE, "fluid box %" PetscInt_FMT " is empty along %c: [%g, %g]", b, (char)('x' + d), (double)f[d], (double)f[d + 3]);
      if (geo->tank) {
        const PetscReal tol = 1e-6 * geo->dp;
        PetscCheck(f[d] >= geo->tank_box[d] - tol && f[d + 3] <= geo->tank_box[d + 3] + tol, comm, PETSC_ERR_ARG_OUTOFRANGE, "fluid box %" PetscInt_FMT " [%g, %g] along %c overlaps the tank walls (inside is [%g, %g])", b, (double)f[d], (double)f[d + 3], (char)('x' + d), (double)geo->tank_box[d], (double)geo->tank_box[d + 3]);
      }
      geo->bbox[d]     = PetscMin(geo->bbox[d], f[d]);
      geo->bbox[d + 3] = PetscMax(geo->bbox[d + 3], f[d + 3]);
    }
    geo->Hmax = PetscMax(geo->Hmax, f[5] - f[2]);
  }
  if (geo->tank)
    for (PetscInt d = 0; d < 3; d++) {
      PetscCheck(geo->tank_box[d + 3] > geo->tank_box[d], comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_tank_box is empty along %c", (char)('x' + d));
      const PetscReal t = geo->tank_layers * geo->dp;
      geo->bbox[d]      = PetscMin(geo->bbox[d], geo->tank_box[d] - t);
      geo->bbox[d + 3]  = PetscMax(geo->bbox[d + 3], geo->tank_box[d + 3] + (d < 2 || geo->tank_lid ? t : 0));
    }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode GeometryView(const Geometry *geo, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer, "geometry: dp %g m, %" PetscInt_FMT " fluid boxes, tallest column %g m\n", (double)geo->dp, geo->nfluid, (double)geo->Hmax));
  for (PetscInt b = 0; b < geo->nfluid; b++) PetscCall(PetscViewerASCIIPrintf(viewer, "  fluid box %" PetscInt_FMT ": [%g, %g] x [%g, %g] x [%g, %g]\n", b, (double)geo->fluid[b][0], (double)geo->fluid[b][3], (double)geo->fluid[b][1], (double)geo->fluid[b][4], (double)geo->fluid[b][2], (double)geo->fluid[b][5]));
  if (geo->tank) PetscCall(PetscViewerASCIIPrintf(viewer, "  tank (inside): [%g, %g] x [%g, %g] x [%g, %g], %" PetscInt_FMT " layers, %s\n", (double)geo->tank_box[0], (double)geo->tank_box[3], (double)geo->tank_box[1], (double)geo->tank_box[4], (double)geo->tank_box[2], (double)geo->tank_box[5], geo->tank_layers, geo->tank_lid ? "closed" : "open at the top"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Hydrostatic pressure at x: under the deepest fluid box whose footprint (widened by
// `margin`, so walls beside and below it are included) holds x. Gravity is taken along -z.
static PetscReal HydrostaticPressure(const Geometry *geo, const Physics *ph, const PetscReal x[3], PetscReal margin)
{
  PetscReal p = 0;
  for (PetscInt b = 0; b < geo->nfluid; b++) {
    const PetscReal *f = geo->fluid[b];
    if (x[0] < f[0] - margin || x[0] > f[3] + margin || x[1] < f[1] - margin || x[1] > f[4] + margin || x[2] > f[5]) continue;
    p = PetscMax(p, -ph->rho0 * ph->g[2] * (f[5] - x[2]));
  }
  return p;
}

// Number of lattice sites of spacing dp in [lo, hi].
static PetscInt LatticeCount(PetscReal lo, PetscReal hi, PetscReal dp)
{
  return (PetscInt)std::floor((hi - lo) / dp + 0.5);
}

PetscErrorCode GeometryCreateParticles(const Geometry *geo, const Physics *ph, const Domain *dom, DM sw)
{
  MPI_Comm    comm;
  PetscMPIInt rank;
  struct Site {
    PetscReal x[3];
    PetscInt  kind, group;
    PetscInt64 gid;
  };
  std::vector<Site> mine;
  PetscInt64        gid = 0;
  const PetscReal   dp = geo->dp, m = ph->rho0 * dp * dp * dp;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  // Every rank enumerates every site (so global ids do not depend on the rank count) and keeps
  // those in its own cells.
  auto add = [&](const PetscReal x[3], PetscInt kind, PetscInt group) {
    if (DomainInside(dom, x) && DomainOwner(dom, x) == rank) mine.push_back({{x[0], x[1], x[2]}, kind, group, gid});
    gid++;
  };
  if (geo->tank) {
    const PetscInt L = geo->tank_layers;
    PetscInt       n[3];
    for (PetscInt d = 0; d < 3; d++) n[d] = LatticeCount(geo->tank_box[d], geo->tank_box[d + 3], dp);
    for (PetscInt k = -L; k < n[2] + (geo->tank_lid ? L : 0); k++)
      for (PetscInt j = -L; j < n[1] + L; j++)
        for (PetscInt i = -L; i < n[0] + L; i++) {
          if (i >= 0 && i < n[0] && j >= 0 && j < n[1] && k >= 0 && k < n[2]) continue; // inside
          const PetscReal x[3] = {geo->tank_box[0] + (i + 0.5) * dp, geo->tank_box[1] + (j + 0.5) * dp, geo->tank_box[2] + (k + 0.5) * dp};
          add(x, KIND_WALL, 0);
        }
  }
  const PetscInt64 nwall = gid;
  for (PetscInt b = 0; b < geo->nfluid; b++) {
    const PetscReal *f = geo->fluid[b];
    PetscInt         n[3];
    for (PetscInt d = 0; d < 3; d++) n[d] = LatticeCount(f[d], f[d + 3], dp);
    for (PetscInt k = 0; k < n[2]; k++)
      for (PetscInt j = 0; j < n[1]; j++)
        for (PetscInt i = 0; i < n[0]; i++) {
          const PetscReal x[3] = {f[0] + (i + 0.5) * dp, f[1] + (j + 0.5) * dp, f[2] + (k + 0.5) * dp};
          add(x, KIND_FLUID, 1 + b);
        }
  }
  PetscCheck(gid > nwall, comm, PETSC_ERR_ARG_WRONG, "the case has no fluid particles: the fluid boxes are thinner than dp = %g m", (double)dp);

  ParticleFields pf;
  PetscCall(DMSwarmSetLocalSizes(sw, (PetscInt)mine.size(), 1024));
  PetscCall(ParticlesGetFields(sw, &pf));
  const PetscReal margin = geo->tank_layers * dp;
  for (PetscInt i = 0; i < pf.n; i++) {
    const Site &s = mine[i];
    for (PetscInt d = 0; d < 3; d++) {
      pf.x[3 * i + d] = s.x[d];
      pf.v[3 * i + d] = 0;
    }
    pf.p[i]     = HydrostaticPressure(geo, ph, s.x, s.kind == KIND_FLUID ? 0 : margin);
    pf.rho[i]   = PhysicsDensity(ph, pf.p[i]);
    pf.m[i]     = m;
    pf.kind[i]  = s.kind;
    pf.group[i] = s.group;
    pf.gid[i]   = s.gid;
    pf.rank[i]  = rank;
  }
  PetscCall(ParticlesRestoreFields(sw, &pf));
  PetscFunctionReturn(PETSC_SUCCESS);
}
