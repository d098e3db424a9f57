#include "sph/probes.h"
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include "sph/errors.h"
#include "sph/log.h"
#include "sph/space.h"

const char *const HeightMethods[]   = {"kernel", "particle", "HeightMethod", "HEIGHT_", NULL};
const char *const PressureMethods[] = {"shepard", "wall", "PressureMethod", "PRESSURE_", NULL};

// Column name of a gauge: prefix and its n coordinates as given, e.g. h_0.5_0.03 (no commas;
// in 2D without y: skip_y).
static std::string GaugeName(const char *prefix, const PetscReal *x, PetscInt n, bool skip_y)
{
  std::string s = prefix;
  char        buf[64];
  for (PetscInt d = 0; d < n; d++) {
    if (skip_y && d == 1) continue;
    std::snprintf(buf, sizeof(buf), "_%g", (double)x[d]);
    s += buf;
  }
  return s;
}

PetscErrorCode ProbesSetFromOptions(MPI_Comm comm, const Geometry *geo, const char *dir, Probes *pr)
{
  PetscInt  nh, np, nl;
  PetscBool seth, setp, setl;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(pr, sizeof(*pr)));
  pr->front         = (PetscBool)(geo->nwall > 0);
  pr->wall_x        = geo->fluid_bbox[0];
  pr->floor_z       = geo->fluid_bbox[2];
  pr->band          = 3 * geo->dp;
  pr->half_dp       = 0.5 * geo->dp;
  pr->interval      = 1e-3;
  pr->height_method = HEIGHT_KERNEL;
  pr->height_radius = geo->dp;
  pr->pressure_wet  = 0.5;
  PetscOptionsBegin(comm, NULL, "Probe options", NULL);
  PetscCall(PetscOptionsBool("-sph_front", "Write the surge front to <output dir>/front.csv (default: on when there are walls)", NULL, pr->front, &pr->front, NULL));
  PetscCall(PetscOptionsReal("-sph_front_wall", "x of the wall the front is measured from [m] (default: the fluid's xmin)", NULL, pr->wall_x, &pr->wall_x, NULL));
  PetscCall(PetscOptionsReal("-sph_front_floor", "z of the floor [m] (default: the fluid's zmin)", NULL, pr->floor_z, &pr->floor_z, NULL));
  PetscCall(PetscOptionsReal("-sph_front_band", "Fluid below floor + band counts for the front [m] (default: 3 dp)", NULL, pr->band, &pr->band, NULL));
  PetscCall(PetscOptionsReal("-sph_probe_interval", "Time between probe samples [s]", NULL, pr->interval, &pr->interval, NULL));
  PetscCall(SpaceOptionsArray(PetscOptionsObject, "-sph_gauge_height", "Free-surface height gauges x1,y1,x2,y2,... [m], written to <output dir>/gauge_height.csv (default: none)", geo->dim, SPACE_HPOINTS, PROBES_MAX_GAUGES, PETSC_FALSE, pr->height_xy, &nh, &seth));
  PetscCall(PetscOptionsEnum("-sph_gauge_height_method", "Surface height: kernel (where the kernel-interpolated fluid fraction on the vertical crosses 1/2) or particle (highest fluid particle within -sph_gauge_radius, + dp/2)", NULL, HeightMethods, (PetscEnum)pr->height_method, (PetscEnum *)&pr->height_method, NULL));
  PetscCall(PetscOptionsReal("-sph_gauge_radius", "Horizontal radius of the particle height gauge [m] (default: dp)", NULL, pr->height_radius, &pr->height_radius, NULL));
  PetscCall(SpaceOptionsArray(PetscOptionsObject, "-sph_gauge_pressure", "Pressure gauges x1,y1,z1,x2,y2,z2,... [m], written to <output dir>/gauge_pressure.csv (default: none)", geo->dim, SPACE_POINTS, PROBES_MAX_GAUGES, PETSC_FALSE, pr->pressure_xyz, &np, &setp));
  PetscCall(PetscOptionsEnum("-sph_gauge_pressure_method", "Gauge pressure: shepard (interpolated from the fluid particles) or wall (averaged over the wall particles in reach, whose pressure mDBC extrapolates from the fluid: -sph_boundary mdbc)", NULL, PressureMethods, (PetscEnum)pr->pressure_method, (PetscEnum *)&pr->pressure_method, NULL));
  PetscCall(PetscOptionsReal("-sph_gauge_pressure_wet", "Shepard pressure gauge: the fluid fraction of the kernel's space not taken by walls from which it reads (below: NaN, dry), so that a few splashing particles are no load; 0: any fluid in reach", NULL, pr->pressure_wet, &pr->pressure_wet, NULL));
  PetscCall(PetscOptionsBool("-sph_energy", "Write the fluid's energies, centre of mass and angular momentum to <output dir>/energy.csv", NULL, pr->energy, &pr->energy, NULL));
  if (geo->dim == 3) PetscCall(SpaceOptionsArray(PetscOptionsObject, "-sph_energy_lz_axis", "x,y of the vertical axis of the angular momentum Lz in energy.csv [m] (default 0,0)", geo->dim, SPACE_HPOINTS, 1, PETSC_TRUE, pr->lz_axis, &nl, &setl));
  PetscOptionsEnd();
  PetscCall(SpaceCheckNot2D(comm, geo->dim, NULL, "-sph_energy_lz_axis", "Lz, about a vertical axis, is 0 in the x-z plane"));
  PetscCheck(pr->pressure_wet >= 0 && pr->pressure_wet <= 1, comm, SPH_ERR_INPUT, "-sph_gauge_pressure_wet %g must be in [0, 1]", (double)pr->pressure_wet);
  PetscCheck(pr->height_radius > 0, comm, SPH_ERR_INPUT, "-sph_gauge_radius %g must be positive", (double)pr->height_radius);
  pr->dim       = geo->dim;
  pr->nheight   = nh;
  pr->npressure = np;
  PetscCall(PetscStrncpy(pr->dir, dir, sizeof(pr->dir)));
  if (pr->nheight && pr->height_method == HEIGHT_KERNEL) {
    // The vertical from the bottom of every particle to the top of the default domain (the
    // particles' box and as much again above it), sampled every dp/10.
    const PetscReal zlo = geo->bbox[2], zhi = geo->bbox[5] + (geo->bbox[5] - geo->bbox[2]);
    pr->dz              = 0.1 * geo->dp;
    pr->zlo             = zlo;
    pr->nz              = (PetscInt)std::ceil((zhi - zlo) / pr->dz) + 1;
    PetscCall(PetscMalloc2(2 * pr->nheight * pr->nz, &pr->column, 2 * pr->nheight * pr->nz, &pr->column_sum));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ProbesOpen(Probes *pr, MPI_Comm comm, PetscInt restart_step)
{
  PetscFunctionBeginUser;
  char file[PETSC_MAX_PATH_LEN];

  if (pr->front) {
    PetscCall(PetscSNPrintf(file, sizeof(file), "%s/front.csv", pr->dir));
    PetscCall(CsvOpen(comm, &pr->f_front, file, "step,time,front", restart_step));
  }
  if (pr->nheight) {
    std::string h = "step,time";
    for (PetscInt g = 0; g < pr->nheight; g++) h += "," + GaugeName("h", &pr->height_xy[2 * g], 2, pr->dim == 2);
    PetscCall(PetscSNPrintf(file, sizeof(file), "%s/gauge_height.csv", pr->dir));
    PetscCall(CsvOpen(comm, &pr->f_height, file, h.c_str(), restart_step));
    PetscCall(PetscPrintf(comm, "probes: %" PetscInt_FMT " surface-height gauge(s) (%s method) -> %s\n", pr->nheight, HeightMethods[pr->height_method], file));
  }
  if (pr->npressure) {
    std::string h = "step,time";
    for (PetscInt g = 0; g < pr->npressure; g++) h += "," + GaugeName("p", &pr->pressure_xyz[3 * g], 3, pr->dim == 2);
    PetscCall(PetscSNPrintf(file, sizeof(file), "%s/gauge_pressure.csv", pr->dir));
    PetscCall(CsvOpen(comm, &pr->f_pressure, file, h.c_str(), restart_step));
    PetscCall(PetscPrintf(comm, "probes: %" PetscInt_FMT " pressure gauge(s) -> %s\n", pr->npressure, file));
  }
  if (pr->energy) {
    PetscCall(PetscSNPrintf(file, sizeof(file), "%s/energy.csv", pr->dir));
    PetscCall(CsvOpen(comm, &pr->f_energy, file, "step,time,fluid_particles,fluid_mass,kinetic,potential,internal,total,vmax,com_x,com_y,com_z,Lz", restart_step));
    PetscCall(PetscPrintf(comm, "probes: energies -> %s\n", file));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SampleFront(Probes *pr, MPI_Comm comm, const StateLayout &lay, PetscInt n, const PetscReal u[], const PetscInt kind[])
{
  PetscReal xmax = PETSC_MIN_REAL, gmax;

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < n; i++)
    if (KindIsFluid(kind[i]) && u[lay.dof * i + lay.dim - 1] < pr->floor_z + pr->band) xmax = PetscMax(xmax, u[lay.dof * i]); // z, x
  PetscCall(MPIU_Allreduce(&xmax, &gmax, 1, MPIU_REAL, MPI_MAX, comm));
  pr->last_front = gmax + pr->half_dp - pr->wall_x;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SampleHeight(Probes *pr, MPI_Comm comm, const Physics *ph, const StateLayout &lay, PetscInt n, const PetscReal u[], const PetscReal m[], const PetscInt kind[])
{
  const Kernel   *k  = &ph->kernel;
  const PetscInt  ng = pr->nheight;

  PetscFunctionBeginUser;
  if (pr->height_method == HEIGHT_PARTICLE) {
    PetscReal loc[PROBES_MAX_GAUGES], glob[PROBES_MAX_GAUGES];
    const PetscReal r2 = pr->height_radius * pr->height_radius;
    for (PetscInt g = 0; g < ng; g++) loc[g] = PETSC_MIN_REAL;
    for (PetscInt i = 0; i < n; i++) {
      if (!KindIsFluid(kind[i])) continue;
      PetscReal x[3];
      StateVecGet(lay.dim, &u[lay.dof * i], x);
      for (PetscInt g = 0; g < ng; g++) {
        const PetscReal ex = x[0] - pr->height_xy[2 * g], ey = x[1] - pr->height_xy[2 * g + 1];
        if (ex * ex + ey * ey < r2) loc[g] = PetscMax(loc[g], x[2]);
      }
    }
    PetscCall(MPIU_Allreduce(loc, glob, ng, MPIU_REAL, MPI_MAX, comm));
    for (PetscInt g = 0; g < ng; g++) pr->last_height[g] = glob[g] > 0.5 * PETSC_MIN_REAL ? glob[g] + pr->half_dp : NAN;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  // Kernel method: on each gauge's vertical, the kernel sums phi_f(z) = sum_j m_j/rho_j W over the
  // fluid particles j and phi_w(z) over the wall particles, from this rank's particles, then
  // summed over the ranks. The fluid fraction of the space that is not wall, phi_f / (1 - phi_w),
  // is 1 in the water also next to a side wall, and falls to 0 across the free surface.
  const PetscInt nz = pr->nz;
  PetscCall(PetscArrayzero(pr->column, 2 * ng * nz));
  for (PetscInt i = 0; i < n; i++) {
    PetscReal x[3];
    StateVecGet(lay.dim, &u[lay.dof * i], x);
    const PetscReal V = m[i] / u[lay.dof * i + lay.rho];
    for (PetscInt g = 0; g < ng; g++) {
      const PetscReal ex = x[0] - pr->height_xy[2 * g], ey = x[1] - pr->height_xy[2 * g + 1], e2 = ex * ex + ey * ey;
      if (e2 >= k->support2) continue;
      const PetscReal half = std::sqrt(k->support2 - e2); // the samples within the support
      const PetscInt  k0   = PetscMax(0, (PetscInt)std::ceil((x[2] - half - pr->zlo) / pr->dz));
      const PetscInt  k1   = PetscMin(nz - 1, (PetscInt)std::floor((x[2] + half - pr->zlo) / pr->dz));
      PetscReal      *col  = &pr->column[(2 * g + (KindIsFluid(kind[i]) ? 0 : 1)) * nz];
      for (PetscInt kz = k0; kz <= k1; kz++) {
        const PetscReal ez = pr->zlo + kz * pr->dz - x[2];
        col[kz] += V * KernelW(k, std::sqrt(e2 + ez * ez));
      }
    }
  }
  PetscCall(MPIU_Allreduce(pr->column, pr->column_sum, 2 * ng * nz, MPIU_REAL, MPIU_SUM, comm));
  for (PetscInt g = 0; g < ng; g++) {
    const PetscReal *cf = &pr->column_sum[2 * g * nz], *cw = cf + nz;
    PetscReal        h = NAN, above = 0; // fraction at the sample above (0: air above the domain)
    for (PetscInt kz = nz - 1; kz >= 0; kz--) {
      const PetscReal room = 1.0 - cw[kz];
      if (room < 0.1) { // inside a wall: no surface below it is seen from above
        above = 0;
        continue;
      }
      const PetscReal frac = cf[kz] / room;
      if (frac >= 0.5) { // the highest sample in the water: the surface is between it and the one above
        h = pr->zlo + kz * pr->dz;
        if (kz < nz - 1) h += pr->dz * (frac - 0.5) / (frac - above);
        break;
      }
      above = frac;
    }
    pr->last_height[g] = h;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SamplePressure(Probes *pr, MPI_Comm comm, const Physics *ph, const StateLayout &lay, PetscInt n, const PetscReal u[], const PetscReal m[], const PetscInt kind[])
{
  const Kernel  *k  = &ph->kernel;
  const PetscInt ng = pr->npressure;
  PetscReal      loc[3 * PROBES_MAX_GAUGES] = {0}, glob[3 * PROBES_MAX_GAUGES]; // sum V W p, sum V W over the fluid, sum V W over the walls

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < n; i++) {
    const bool fluid = KindIsFluid(kind[i]);
    if (!fluid && !KindIsWall(kind[i])) continue;
    PetscReal x[3];
    StateVecGet(lay.dim, &u[lay.dof * i], x);
    PetscBool        have_p = PETSC_FALSE;
    PetscReal        p = 0, V = 0;
    for (PetscInt g = 0; g < ng; g++) {
      const PetscReal *y  = &pr->pressure_xyz[3 * g];
      const PetscReal  e2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
      if (e2 >= k->support2) continue;
      if (!have_p) {
        p      = fluid ? PhysicsPressure(ph, u[lay.dof * i + lay.rho]) : 0; // a wall's counts for room only
        V      = m[i] / u[lay.dof * i + lay.rho];
        have_p = PETSC_TRUE;
      }
      const PetscReal w = V * KernelW(k, std::sqrt(e2));
      if (fluid) {
        loc[3 * g] += w * p;
        loc[3 * g + 1] += w;
      } else loc[3 * g + 2] += w;
    }
  }
  PetscCall(MPIU_Allreduce(loc, glob, 3 * ng, MPIU_REAL, MPIU_SUM, comm));
  for (PetscInt g = 0; g < ng; g++) {
    const PetscReal fluid = glob[3 * g + 1], room = PetscMax(1 - glob[3 * g + 2], 0.0);
    pr->last_pressure[g]  = fluid > 0 && fluid >= pr->pressure_wet * room ? glob[3 * g] / fluid : NAN;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Elastic energy per unit mass of the Tait EOS, e = int_rho0^rho p/rho'^2 drho' [J/kg].
static inline PetscReal InternalEnergy(const Physics *ph, PetscReal rho)
{
  const PetscReal r = rho / ph->rho0, rg = PhysicsDensityRatioPow(ph, rho); // r^gamma
  return ph->B / ph->rho0 * ((rg / r - 1.0) / (ph->gamma - 1.0) + 1.0 / r - 1.0);
}

static PetscErrorCode SampleEnergy(Probes *pr, MPI_Comm comm, const Physics *ph, const BodyForceParams *bf, const StateLayout &lay, PetscInt n, const PetscReal u[], const PetscReal m[], const PetscInt kind[])
{
  // Sums: fluid count, mass, kinetic, potential, internal, m x, m y, m z, Lz; and the max speed.
  PetscReal loc[9] = {0}, glob[9], vmax = 0, gvmax;

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < n; i++) {
    PetscReal x[3], v[3];
    StateVecGet(lay.dim, &u[lay.dof * i], x);
    StateVecGet(lay.dim, &u[lay.dof * i + lay.v], v);
    loc[4] += m[i] * InternalEnergy(ph, u[lay.dof * i + lay.rho]);
    if (!KindIsFluid(kind[i])) continue;
    const PetscReal v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    loc[0] += 1;
    loc[1] += m[i];
    loc[2] += 0.5 * m[i] * v2;
    loc[3] += m[i] * BodyForcePotential(ph, bf, x);
    for (PetscInt d = 0; d < 3; d++) loc[5 + d] += m[i] * x[d];
    loc[8] += m[i] * ((x[0] - pr->lz_axis[0]) * v[1] - (x[1] - pr->lz_axis[1]) * v[0]);
    vmax = PetscMax(vmax, v2);
  }
  PetscCall(MPIU_Allreduce(loc, glob, 9, MPIU_REAL, MPIU_SUM, comm));
  PetscCall(MPIU_Allreduce(&vmax, &gvmax, 1, MPIU_REAL, MPI_MAX, comm));
  PetscReal *e = pr->last_energy;
  e[0]         = glob[0];                     // fluid particles
  e[1]         = glob[1];                     // fluid mass
  e[2]         = glob[2];                     // kinetic
  e[3]         = glob[3];                     // potential
  e[4]         = glob[4];                     // internal
  e[5]         = glob[2] + glob[3] + glob[4]; // total
  e[6]         = std::sqrt(gvmax);
  for (PetscInt d = 0; d < 3; d++) e[7 + d] = glob[1] > 0 ? glob[5 + d] / glob[1] : NAN;
  e[10] = glob[8];
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ProbesSample(Probes *pr, const Physics *ph, const BodyForceParams *bf, const State *st, PetscInt step, PetscReal t, PetscBool due)
{
  const MPI_Comm   comm = st->comm;
  const PetscInt   n = st->n, *kind = st->kind;
  const PetscReal *m = st->m, *u;

  PetscFunctionBeginUser;
  if (!due) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscLogEventBegin(SPH_Probes, 0, 0, 0, 0));
  PetscCall(VecGetArrayRead(st->U, &u));
  if (pr->front) {
    PetscCall(SampleFront(pr, comm, st->lay, n, u, kind));
    PetscCall(CsvRow(&pr->f_front, step, t, 1, &pr->last_front));
  }
  if (pr->nheight) {
    PetscCall(SampleHeight(pr, comm, ph, st->lay, n, u, m, kind));
    PetscCall(CsvRow(&pr->f_height, step, t, pr->nheight, pr->last_height));
  }
  if (pr->npressure && pr->pressure_method == PRESSURE_SHEPARD) { // the wall method's: LoadsSample
    PetscCall(SamplePressure(pr, comm, ph, st->lay, n, u, m, kind));
    PetscCall(CsvRow(&pr->f_pressure, step, t, pr->npressure, pr->last_pressure));
  }
  if (pr->energy) {
    PetscCall(SampleEnergy(pr, comm, ph, bf, st->lay, n, u, m, kind));
    PetscCall(CsvRow(&pr->f_energy, step, t, 11, pr->last_energy));
  }
  PetscCall(VecRestoreArrayRead(st->U, &u));
  while (pr->next <= t + 1e-12) pr->next += pr->interval > 0 ? pr->interval : PETSC_MAX_REAL;
  PetscCall(PetscLogEventEnd(SPH_Probes, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ProbesDestroy(Probes *pr)
{
  PetscFunctionBeginUser;
  CsvFile *files[] = {&pr->f_front, &pr->f_height, &pr->f_pressure, &pr->f_energy};
  for (CsvFile *f : files) PetscCall(CsvClose(f));
  PetscCall(PetscFree2(pr->column, pr->column_sum));
  PetscFunctionReturn(PETSC_SUCCESS);
}
