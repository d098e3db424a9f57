// Setting up a simulation and its time loop.
#include "sph/sim.h"
#include "sph/log.h"
#include "sph/verlet.h"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sys/resource.h>
#ifdef _OPENMP
  #include <omp.h>
#endif

static PetscErrorCode RHSFunction(TS ts, PetscReal t, Vec U, Vec F, void *ctx)
{
  PetscFunctionBeginUser;
  PetscCall(SimComputeRHS((Sim *)ctx, t, U, F));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The seed's two-stage Runge-Kutta: V* = V + dt/(2 theta) F(V), V' = V + dt ((1-theta) F(V) + theta F(V*)).
// theta = 1/2 is Heun's method, theta = 1 the midpoint method.
static PetscErrorCode RegisterThetaRK(PetscReal theta)
{
  PetscFunctionBeginUser;
  PetscCheck(theta >= 0.5 && theta <= 1.0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-sph_rk_theta %g must be in [0.5, 1]", (double)theta);
  const PetscReal A[4] = {0, 0, 1.0 / (2 * theta), 0}, b[2] = {1 - theta, theta}, c[2] = {0, 1.0 / (2 * theta)};
  PetscCall(TSRKRegister("theta", 2, 2, A, b, c, NULL, 0, NULL));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SimSetUpTS(Sim *sim)
{
  TSAdapt   adapt;
  PetscReal theta = 0.5;
  PetscInt  verlet_steps = SPH_VERLET_STEPS;

  PetscFunctionBeginUser;
  PetscOptionsBegin(sim->comm, NULL, "Time integration options", NULL);
  PetscCall(PetscOptionsReal("-sph_rk_theta", "theta of the seed's two-stage Runge-Kutta (-ts_type rk -ts_rk_type theta): 0.5 Heun, 1 midpoint", NULL, theta, &theta, NULL));
  PetscCall(PetscOptionsInt("-sph_verlet_steps", "Verlet scheme (-ts_type sphverlet): a first-order step every this many steps", NULL, verlet_steps, &verlet_steps, NULL));
  PetscOptionsEnd();
  PetscCheck(verlet_steps >= 1, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_verlet_steps %" PetscInt_FMT " must be at least 1", verlet_steps);
  PetscCall(RegisterThetaRK(theta));
  PetscCall(TSRegisterSPHVerlet());
  PetscCall(TSCreate(sim->comm, &sim->ts));
  PetscCall(TSSetProblemType(sim->ts, TS_NONLINEAR));
  PetscCall(TSSetRHSFunction(sim->ts, NULL, RHSFunction, sim));
  PetscCall(TSSetType(sim->ts, TSRK));
  PetscCall(TSRKSetType(sim->ts, "theta"));
  PetscCall(TSSetMaxTime(sim->ts, 0.175)); // the default dam break to T = t sqrt(2g/a) = 3.2
  PetscCall(TSSetMaxSteps(sim->ts, PETSC_MAX_INT));
  // sph chooses each step (CFL or -sph_dt) and stops exactly at -ts_max_time itself.
  PetscCall(TSSetExactFinalTime(sim->ts, TS_EXACTFINALTIME_STEPOVER));
  PetscCall(TSGetAdapt(sim->ts, &adapt));
  PetscCall(TSAdaptSetType(adapt, TSADAPTNONE));
  PetscCall(TSSetFromOptions(sim->ts));
  PetscCall(TSSPHVerletSetSteps(sim->ts, verlet_steps));
  // A case file's RK options stay in force when the scheme is switched on the command line
  // (-ts_type sphverlet): say they are not used, rather than stopping on them as unknown.
  PetscBool is_rk, has_rk;
  char      rk_type[64];
  TSType    type;
  PetscCall(TSGetType(sim->ts, &type));
  PetscCall(PetscObjectTypeCompare((PetscObject)sim->ts, TSRK, &is_rk));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-ts_rk_type", rk_type, sizeof(rk_type), &has_rk));
  if (!is_rk && has_rk) PetscCall(PetscPrintf(sim->comm, "note: -ts_rk_type %s is not used by -ts_type %s\n", rk_type, type));
  PetscCall(TSSetSolution(sim->ts, sim->U));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SimReadOptions(Sim *sim)
{
  PetscReal dom[6];
  PetscInt  nd = 6;
  PetscBool dom_set;

  PetscFunctionBeginUser;
  sim->hfac     = 1.2;
  sim->cfl      = 0.2;
  sim->dt_fixed = 0;
  sim->cell_split = 1;
  PetscReal skin = 0.4; // in units of h
  PetscInt  threads = 0;
  PetscBool threads_set;
  PetscOptionsBegin(sim->comm, NULL, "SPH options", NULL);
  PetscCall(PetscOptionsReal("-sph_hfac", "Smoothing length h in units of dp (sph prints whether the particle lattice is stable under pressure at this h/dp: e.g. wendland at 1.4 is, cubic at 1.2 is not)", NULL, sim->hfac, &sim->hfac, NULL));
  PetscCall(PetscOptionsReal("-sph_cfl", "CFL number of the time step", NULL, sim->cfl, &sim->cfl, NULL));
  PetscCall(PetscOptionsReal("-sph_dt", "Fixed time step [s] (0: CFL-limited)", NULL, sim->dt_fixed, &sim->dt_fixed, NULL));
  PetscCall(PetscOptionsInt("-sph_cell_split", "Neighbour search: sub-cells per cell along each axis (fewer candidates per particle)", NULL, sim->cell_split, &sim->cell_split, NULL));
  PetscCall(PetscOptionsInt("-sph_threads", "OpenMP threads per rank for the pair loop (default: OMP_NUM_THREADS, else all cores on 1 rank and 1 per rank on several)", NULL, threads, &threads, &threads_set));
  PetscCall(PetscOptionsReal("-sph_skin", "Halo skin in units of h: halo width = kernel support + skin; neighbours are rebuilt once a particle moved skin/2", NULL, skin, &skin, NULL));
  PetscCall(PetscOptionsRealArray("-sph_domain", "Domain xmin,ymin,zmin,xmax,ymax,zmax [m] (default: the particles' box, widened by the kernel support, and by its height above)", NULL, dom, &nd, &dom_set));
  PetscOptionsEnd();
  PetscCheck(sim->hfac >= 1.0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_hfac %g must be at least 1", (double)sim->hfac);
  PetscCheck(sim->cfl > 0 && sim->cfl <= 1, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_cfl %g must be in (0, 1]", (double)sim->cfl);
  PetscCheck(sim->dt_fixed >= 0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_dt %g must not be negative", (double)sim->dt_fixed);
  PetscCheck(sim->cell_split >= 1, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_cell_split %" PetscInt_FMT " must be at least 1", sim->cell_split);
  PetscCheck(!threads_set || threads >= 1, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_threads %" PetscInt_FMT " must be at least 1", threads);
#ifdef _OPENMP
  if (threads_set) omp_set_num_threads((int)threads);
  else if (!getenv("OMP_NUM_THREADS")) {
    // Several ranks usually share a node's cores: one thread each unless asked for more.
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(sim->comm, &size));
    if (size > 1) omp_set_num_threads(1);
  }
#else
  PetscCheck(!threads_set || threads == 1, sim->comm, PETSC_ERR_SUP, "-sph_threads %" PetscInt_FMT ": sph was built without OpenMP", threads);
#endif
  PetscCheck(skin > 0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_skin %g must be positive", (double)skin);
  PetscCheck(!dom_set || nd == 6, sim->comm, PETSC_ERR_ARG_WRONG, "-sph_domain takes 6 values, got %" PetscInt_FMT, nd);

  PetscCall(GeometrySetFromOptions(sim->comm, &sim->geo));
  sim->h    = sim->hfac * sim->geo.dp;
  sim->skin = skin * sim->h;
  PetscCall(PhysicsSetFromOptions(&sim->ph, sim->h, sim->geo.Hmax));
  PetscCall(BoundarySetFromOptions(sim->comm, &sim->bnd));
  PetscCall(InOutSetFromOptions(sim->comm, &sim->geo, sim->ph.kernel.support, &sim->io));
  PetscCall(DomainSetFromOptions(sim->comm, &sim->dom));
  const PetscBool *per = sim->dom.periodic;
  if (!dom_set) { // along a periodic direction the particles' box is the period
    PetscReal       b[6];
    const PetscReal pad = sim->ph.kernel.support;
    for (PetscInt c = 0; c < 6; c++) b[c] = sim->geo.bbox[c];
    InOutWidenBox(&sim->io, b, b + 3);
    for (PetscInt d = 0; d < 3; d++) {
      dom[d]     = b[d] - (per[d] ? 0 : pad);
      dom[d + 3] = b[d + 3] + (per[d] ? 0 : pad);
    }
    if (!per[2]) dom[5] += b[5] - b[2]; // room for splashes above an open tank
  }
  for (PetscInt d = 0; d < 3; d++) {
    if (!per[d]) continue;
    // The lattice must continue across the seam, and a particle must not see two images of another.
    const PetscReal L = dom[d + 3] - dom[d], cells = L / sim->geo.dp, width = sim->ph.kernel.support + sim->skin;
    PetscCheck(std::fabs(cells - std::round(cells)) < 1e-6 * cells, sim->comm, PETSC_ERR_ARG_WRONG, "-sph_periodic %c: the period %g m is not a whole number of particle spacings dp = %g m (%g)", (char)('x' + d), (double)L, (double)sim->geo.dp, (double)cells);
    // (The mdbc halo is wider and may hold two images of a particle: at most one lies within a
    // support. BoundaryCheck asks more of a period a ghost-node offset crosses.)
    PetscCheck(L >= 2 * width, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_periodic %c: the period %g m must be at least twice the halo width (kernel support + skin) %g m", (char)('x' + d), (double)L, (double)width);
  }
  PetscCall(GeometryCheckDomain(sim->comm, &sim->geo, dom, dom + 3));
  PetscCall(InOutCheckDomain(sim->comm, &sim->io, &sim->geo, dom, dom + 3, per));
  PetscCall(DomainCreate(sim->comm, dom, dom + 3, sim->ph.kernel.support, &sim->dom));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SimCreate(MPI_Comm comm, Sim *sim)
{
  RestartInfo ri = {};

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(sim, sizeof(*sim)));
  sim->comm = comm;
  PetscCall(SimReadOptions(sim));
  PetscCall(BodyForceSetFromOptions(comm, &sim->ph, &sim->bf));
  PetscCall(OutputSetFromOptions(comm, &sim->out));
  PetscCall(CheckpointSetFromOptions(comm, sim->out.dir, &sim->ck));
  const PetscBool restart = (PetscBool)(sim->ck.restart[0] != 0);
  PetscCall(ParticlesCreate(comm, &sim->sw));
  if (restart) PetscCall(CheckpointLoad(sim, &ri));
  else {
    PetscCall(GeometryCreateParticles(&sim->geo, &sim->ph, &sim->dom, sim->sw));
    PetscCall(InOutCreateParticles(&sim->io, &sim->geo, &sim->ph, &sim->dom, sim->sw));
  }
  PetscCall(BoundaryCheck(comm, &sim->bnd, sim->sw, &sim->dom, sim->ph.kernel.support, sim->skin));
  PetscCall(HaloCreate(&sim->halo, BoundaryHaloWidth(&sim->bnd, sim->ph.kernel.support, sim->skin)));
  // Layers of cells around the rank's own: the halo, plus the drift of owned particles.
  const PetscReal cmin   = PetscMin(sim->dom.cell[0], PetscMin(sim->dom.cell[1], sim->dom.cell[2]));
  const PetscInt  layers = (PetscInt)std::ceil((sim->halo.width + 0.5 * sim->skin) / cmin) + 1;
  sim->cl_layers = layers;
  PetscCall(CellListCreate(&sim->dom, layers, sim->cell_split, &sim->cl));
  PetscCall(SimRebuild(sim, ri.step, ri.time));
  PetscCall(SimSetUpTS(sim));
  PetscCall(ProbesSetFromOptions(comm, &sim->geo, sim->out.dir, &sim->probes));
  PetscCall(MonitorSetFromOptions(comm, &sim->mon));
  if (restart) { // everything the run would have carried on with
    PetscCall(TSSetTime(sim->ts, ri.time));
    PetscCall(TSSetStepNumber(sim->ts, ri.step));
    PetscCall(TSSetTimeStep(sim->ts, ri.dt));
    sim->amax         = ri.amax;
    sim->cmax         = ri.cmax;
    sim->mumax        = ri.mumax;
    sim->history      = (PetscBool)(ri.history != 0);
    sim->history_dt   = ri.dt;
    sim->mon.dt_first = ri.dt_first;
    sim->dom.removed  = ri.removed;
    sim->probes.next  = ri.probe_next;
    sim->ck.count     = ri.count + 1;
    while (sim->ck.next <= ri.time * (1 + 1e-12)) sim->ck.next += sim->ck.interval;
    PetscCall(OutputRestore(&sim->out, ri.out_count, ri.out_next, ri.snap_times, ri.snap_npoints));
    PetscCall(PetscFree2(ri.snap_times, ri.snap_npoints));
    PetscCall(SimHistoryFromSwarm(sim));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Copies the TS state back into the swarm fields and evaluates the pressure.
PetscErrorCode SimSyncSwarm(Sim *sim)
{
  ParticleFields   f;
  const PetscReal *u;

  PetscFunctionBeginUser;
  if (!sim->U) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(VecGetArrayRead(sim->U, &u));
  PetscCall(ParticlesGetFields(sim->sw, &f));
  for (PetscInt i = 0; i < f.n; i++) {
    for (PetscInt d = 0; d < 3; d++) {
      f.x[3 * i + d] = u[STATE_DOF * i + d];
      f.v[3 * i + d] = u[STATE_DOF * i + 3 + d];
    }
    f.rho[i] = u[STATE_DOF * i + 6];
    f.p[i]   = PhysicsPressure(&sim->ph, f.rho[i]);
  }
  PetscCall(ParticlesRestoreFields(sim->sw, &f));
  PetscCall(VecRestoreArrayRead(sim->U, &u));
  PetscCall(SimHistoryToSwarm(sim));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Puts the owned particles in cell order (ties by global id), for locality in the RHS.
static PetscErrorCode SortParticles(Sim *sim)
{
  ParticleFields f;
  PetscInt       n;

  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  PetscCall(ParticlesGetFields(sim->sw, &f));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt c[3];
    for (PetscInt d = 0; d < 3; d++) c[d] = DomainCellIndex(&sim->dom, d, f.x[3 * i + d]);
    sim->keys[i] = ((PetscInt64)c[2] * sim->dom.n[1] + c[1]) * sim->dom.n[0] + c[0];
    sim->perm[i] = i;
  }
  const PetscInt64 *key = sim->keys, *gid = f.gid;
  std::sort(sim->perm, sim->perm + n, [&](PetscInt a, PetscInt b) { return key[a] != key[b] ? key[a] < key[b] : gid[a] < gid[b]; });
  PetscCall(ParticlesRestoreFields(sim->sw, &f));
  PetscCall(ParticlesPermute(sim->sw, sim->perm, sim->pwork, sim->iwork));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// A new decomposition when the work per rank drifted too far apart (swarm fields current,
// particles on their owners, so the imbalance is the one the next steps would see).
static PetscErrorCode SimBalance(Sim *sim, PetscBool *rebalanced)
{
  ParticleFields f;
  PetscReal      imb;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetFields(sim->sw, &f));
  PetscCall(DomainImbalance(&sim->dom, f.n, f.kind, &imb));
  const PetscBool rebalance = (PetscBool)(sim->dom.balance > 0 && imb > sim->dom.balance);
  if (rebalance) PetscCall(DomainBalance(&sim->dom, f.n, f.x, f.kind));
  PetscCall(ParticlesRestoreFields(sim->sw, &f));
  *rebalanced = rebalance;
  if (!rebalance) PetscFunctionReturn(PETSC_SUCCESS);
  // The rank's cells changed: so does its local cell grid.
  const PetscInt layers = sim->cl_layers;
  PetscCall(CellListDestroy(&sim->cl));
  PetscCall(CellListCreate(&sim->dom, layers, sim->cell_split, &sim->cl));
  PetscCall(PetscFree(sim->work.active));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SimRebuild(Sim *sim, PetscInt step, PetscReal t)
{
  ParticleFields f;
  PetscReal     *u;
  PetscInt       n;

  PetscFunctionBeginUser;
  PetscBool rebalanced;
  PetscCall(PetscLogEventBegin(SPH_Rebuild, 0, 0, 0, 0));
  PetscCall(SimSyncSwarm(sim));
  const PetscInt64 gid_new = sim->io.next_gid; // the particles an inlet makes now get ids from here
  PetscCall(InOutApply(&sim->io, sim->sw, step, t));
  PetscCall(SimHistoryStart(sim, gid_new));
  PetscCall(DomainMigrate(&sim->dom, sim->sw, step, t));
  PetscCall(SimBalance(sim, &rebalanced));
  if (rebalanced) PetscCall(DomainMigrate(&sim->dom, sim->sw, step, t)); // to the new boxes
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  if (n > sim->own_cap) { // grows rarely: when this rank holds more particles than ever before
    PetscCall(PetscFree6(sim->own_gid, sim->own_kind, sim->own_group, sim->own_m, sim->xref, sim->own_x0));
    PetscCall(PetscFree4(sim->perm, sim->keys, sim->pwork, sim->iwork));
    sim->own_cap = (PetscInt)(1.2 * n) + 16;
    PetscCall(PetscMalloc6(sim->own_cap, &sim->own_gid, sim->own_cap, &sim->own_kind, sim->own_cap, &sim->own_group, sim->own_cap, &sim->own_m, 3 * sim->own_cap, &sim->xref, 3 * sim->own_cap, &sim->own_x0));
    PetscCall(PetscMalloc4(sim->own_cap, &sim->perm, sim->own_cap, &sim->keys, 4 * sim->own_cap, &sim->pwork, sim->own_cap, &sim->iwork));
  }
  PetscCall(SortParticles(sim));

  // A new state vector only if some rank's particle count changed.
  PetscInt  nold = -1;
  PetscBool same, same_loc;
  if (sim->U) PetscCall(VecGetLocalSize(sim->U, &nold));
  same_loc = (PetscBool)(nold == STATE_DOF * n);
  PetscCall(MPIU_Allreduce(&same_loc, &same, 1, MPIU_BOOL, MPI_LAND, sim->comm));
  if (!same) {
    PetscCall(VecDestroy(&sim->U));
    PetscCall(VecCreateMPI(sim->comm, STATE_DOF * n, PETSC_DETERMINE, &sim->U));
    PetscCall(PetscObjectSetName((PetscObject)sim->U, "state"));
  }
  PetscCall(VecGetArrayWrite(sim->U, &u));
  PetscCall(ParticlesGetFields(sim->sw, &f));
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt d = 0; d < 3; d++) {
      u[STATE_DOF * i + d]     = f.x[3 * i + d];
      u[STATE_DOF * i + 3 + d] = f.v[3 * i + d];
      sim->xref[3 * i + d]     = f.x[3 * i + d];
      sim->own_x0[3 * i + d]   = f.x0[3 * i + d];
    }
    u[STATE_DOF * i + 6] = f.rho[i];
    sim->own_gid[i]      = f.gid[i];
    sim->own_kind[i]     = f.kind[i];
    sim->own_group[i]    = f.group[i];
    sim->own_m[i]        = f.m[i];
  }
  PetscCall(ParticlesRestoreFields(sim->sw, &f));
  sim->nown = n;
  PetscReal imb; // as it stands until the next rebuild
  PetscCall(DomainImbalance(&sim->dom, n, sim->own_kind, &imb));
  sim->imbalance_max = PetscMax(sim->imbalance_max, imb);
  PetscCall(HaloBuild(&sim->halo, &sim->dom, sim->sw, u));
  PetscCall(BoundaryRebuild(&sim->bnd, sim->sw, sim->halo.n, sim->cl.ncell));
  PetscCall(VecRestoreArrayWrite(sim->U, &u));
  sim->nrebuild++;

  if (sim->ts && !same) { // the TS keeps its time, step and dt; its work vectors are remade at the new size
    PetscReal time, dt;
    PetscInt  steps;
    DM        tsdm;
    PetscCall(TSGetTime(sim->ts, &time));
    PetscCall(TSGetTimeStep(sim->ts, &dt));
    PetscCall(TSGetStepNumber(sim->ts, &steps));
    PetscCall(TSReset(sim->ts));
    PetscCall(TSGetDM(sim->ts, &tsdm));
    PetscCall(DMClearGlobalVectors(tsdm));
    PetscCall(TSSetSolution(sim->ts, sim->U));
    PetscCall(TSSetTime(sim->ts, time));
    PetscCall(TSSetTimeStep(sim->ts, dt));
    PetscCall(TSSetStepNumber(sim->ts, steps));
  }
  if (sim->ts) PetscCall(SimHistoryFromSwarm(sim)); // the particles were reordered
  PetscCall(PetscLogEventEnd(SPH_Rebuild, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Output and probes due at time t.
static PetscErrorCode SimObserve(Sim *sim, PetscInt step, PetscReal t, PetscBool last)
{
  const PetscReal *u;

  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(sim->U, &u));
  PetscCall(ProbesSample(&sim->probes, sim->comm, &sim->ph, &sim->bf, sim->nown, u, sim->own_m, sim->own_kind, step, t, last));
  PetscCall(VecRestoreArrayRead(sim->U, &u));
  if (sim->out.interval >= 0 && (last || t >= sim->out.next - 1e-12)) {
    PetscCall(SimSyncSwarm(sim));
    PetscCall(OutputWrite(&sim->out, sim->sw, t, step));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// User + system CPU time of this process, all its threads [s].
static PetscLogDouble SimCPUTime(void)
{
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// The halo as the run ends, for the scaling model (docs/performance.md): ghosts per rank and
// the ranks each rank receives them from (the messages of every RHS evaluation).
static PetscErrorCode SimHaloSummary(Sim *sim)
{
  PetscInt           nroot, nbr = 0;
  const PetscMPIInt *ranks;
  PetscMPIInt        rank, size;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  PetscCallMPI(MPI_Comm_size(sim->comm, &size));
  PetscCall(PetscSFGetRootRanks(sim->halo.sf, &nroot, &ranks, NULL, NULL, NULL));
  for (PetscInt r = 0; r < nroot; r++) nbr += ranks[r] != rank; // not the periodic images of its own
  PetscInt sum_loc[2] = {sim->halo.n, sim->nown}, sum[2], max_loc[2] = {sim->halo.n, nbr}, max[2];
  PetscCall(MPIU_Allreduce(sum_loc, sum, 2, MPIU_INT, MPI_SUM, sim->comm));
  PetscCall(MPIU_Allreduce(max_loc, max, 2, MPIU_INT, MPI_MAX, sim->comm));
  PetscCall(PetscPrintf(sim->comm, "halo at the end: %.0f ghosts per rank (%" PetscInt_FMT " at most), %.1f %% of the owned particles, received from %" PetscInt_FMT " ranks at most\n", (double)sum[0] / size, max[0], 100.0 * sum[0] / PetscMax(sum[1], 1), max[1]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SimRun(Sim *sim)
{
  PetscReal      t_end, t, dt = 0;
  PetscInt       max_steps, step, step0;
  StepStatus     st;
  PetscLogDouble w0, w1;

  PetscFunctionBeginUser;
  PetscCall(TSGetMaxTime(sim->ts, &t_end));
  PetscCall(TSGetMaxSteps(sim->ts, &max_steps));
  PetscCall(TSGetTime(sim->ts, &t));
  PetscCall(TSGetStepNumber(sim->ts, &step));
  step0 = step;
  PetscCall(PetscTime(&w0));
  const PetscLogDouble cpu0 = SimCPUTime();
  sim->mon.w_start = sim->mon.w_last = w0;
  sim->mon.t_start                   = t;
  sim->mon.step_start                = step;
  const PetscBool restart = (PetscBool)(sim->ck.restart[0] != 0);
  if (!restart) {
    Vec F;
    // One RHS evaluation at t = 0 gives the maxima for the first CFL step (a restart has them).
    PetscCall(VecDuplicate(sim->U, &F));
    PetscCall(SimComputeRHS(sim, t, sim->U, F));
    PetscCall(VecDestroy(&F));
  }
  const PetscInt64 pairs0 = sim->npairs, nrhs0 = sim->nrhs; // the steps' pairs only
  // A checkpoint holds the state before the step's outputs: a restart does them again, as the
  // run it continues did, so snapshots and probes go on without gaps or duplicates.
  if (!restart) PetscCall(OutputClean(sim->comm, &sim->out));
  PetscCall(ProbesOpen(&sim->probes, sim->comm, restart ? step : -1));
  {
    const PetscReal *u;
    PetscCall(VecGetArrayRead(sim->U, &u));
    PetscCall(InOutOpen(&sim->io, sim->comm, sim->out.dir, restart ? step : -1, sim->nown, u, sim->own_m, sim->own_kind));
    PetscCall(VecRestoreArrayRead(sim->U, &u));
  }
  PetscCall(SimObserve(sim, step, t, PETSC_FALSE));
  PetscCall(PetscLogStagePush(SPH_TimeLoop));
  while (t < t_end * (1 - 1e-12) && step < max_steps) {
    if (sim->dt_fixed > 0) dt = sim->dt_fixed;
    else PetscCall(SimStableTimeStep(sim, &dt));
    if (t + dt > t_end) dt = t_end - t;
    sim->amax = sim->cmax = sim->mumax = 0;
    PetscCall(TSSetTimeStep(sim->ts, dt));
    PetscCall(TSStep(sim->ts));
    PetscCall(TSGetTime(sim->ts, &t));
    PetscCall(SimApplyMotion(sim, t));
    step++;
    PetscCall(SimCheckStep(sim, step, t, dt, &st));
    if (st.displacement > 0.5 * sim->skin || sim->io.due) PetscCall(SimRebuild(sim, step, t));
    const PetscBool last = (PetscBool)(st.stop || !(t < t_end * (1 - 1e-12) && step < max_steps));
    if (st.stop || st.checkpoint || (last && sim->ck.final) || t >= sim->ck.next * (1 - 1e-12)) PetscCall(CheckpointWrite(sim, step, t, dt));
    PetscCall(SimObserve(sim, step, t, last));
    if (st.progress_due) PetscCall(SimPrintProgress(sim, step, t, dt, t_end));
    if (st.stop) {
      PetscCall(PetscPrintf(sim->comm, "stopped at step %" PetscInt_FMT ", t = %g s on a signal; continue with -sph_restart latest\n", step, (double)t));
      break;
    }
  }
  PetscCall(PetscLogStagePop());
  PetscCall(PetscTime(&w1));
  PetscLogDouble cpu = SimCPUTime() - cpu0, cpu_sum;
  PetscInt ntot;
  PetscCall(DMSwarmGetSize(sim->sw, &ntot));
  // Peak resident memory, summed over ranks (bytes per particle: what a larger run will need).
  struct rusage  ru;
  PetscLogDouble rss, rss_sum;
  getrusage(RUSAGE_SELF, &ru);
  rss = 1024.0 * ru.ru_maxrss;
  PetscCall(MPIU_Allreduce(&rss, &rss_sum, 1, MPI_DOUBLE, MPI_SUM, sim->comm));
  {
    const PetscReal *u;
    PetscCall(VecGetArrayRead(sim->U, &u));
    PetscCall(InOutSummary(&sim->io, sim->comm, sim->nown, u, sim->own_m, sim->own_kind));
    PetscCall(VecRestoreArrayRead(sim->U, &u));
  }
  PetscCall(SimHaloSummary(sim));
  PetscCall(BoundarySummary(sim->comm, &sim->bnd));
  // CPU time next to wall time: on a shared machine it still measures the cost per core.
  PetscCall(MPIU_Allreduce(&cpu, &cpu_sum, 1, MPI_DOUBLE, MPI_SUM, sim->comm));
  PetscInt64 pairs = sim->npairs - pairs0, pairs_sum;
  PetscCallMPI(MPI_Allreduce(&pairs, &pairs_sum, 1, MPIU_INT64, MPI_SUM, sim->comm));
  PetscMPIInt nranks;
  int         nthreads = 1;
#ifdef _OPENMP
  nthreads = omp_get_max_threads();
#endif
  PetscCallMPI(MPI_Comm_size(sim->comm, &nranks));
  PetscCall(PetscPrintf(sim->comm, "time loop on %d ranks x %d threads: %.2f s wall, %.2f s CPU summed over ranks and threads, %.3g particle-steps per CPU second; %.1f neighbour pairs per particle and RHS evaluation, %.3g pairs per CPU second\n", nranks, nthreads, w1 - w0, cpu_sum, (double)ntot * (step - step0) / PetscMax(cpu_sum, 1e-9),
                        (double)pairs_sum / PetscMax((double)ntot * (sim->nrhs - nrhs0), 1), (double)pairs_sum / PetscMax(cpu_sum, 1e-9)));
  PetscCall(PetscPrintf(sim->comm, "load imbalance (max/mean work per rank, after each rebuild): %.3f at worst, %" PetscInt_FMT " rebalances (-sph_balance %g)\n", (double)sim->imbalance_max, sim->dom.rebalances, (double)sim->dom.balance));
  PetscCall(PetscPrintf(sim->comm, "peak memory %.1f MB in all, %.0f bytes per particle\n", rss_sum / 1048576.0, rss_sum / PetscMax(ntot, 1)));
  PetscCall(PetscPrintf(sim->comm, "done: %" PetscInt_FMT " steps to t = %g s in %.2f s wall, %" PetscInt_FMT " particles, %" PetscInt_FMT " RHS evaluations, %" PetscInt_FMT " rebuilds, %.3g particle-steps/s, %" PetscInt_FMT " snapshots, %" PetscInt_FMT " particles removed\n", step - step0, (double)t, w1 - w0, ntot, sim->nrhs, sim->nrebuild, (double)ntot * (step - step0) / (w1 - w0), sim->out.count, sim->dom.removed));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SimDestroy(Sim *sim)
{
  PetscFunctionBeginUser;
  PetscCall(ProbesDestroy(&sim->probes));
  PetscCall(InOutDestroy(&sim->io));
  PetscCall(OutputDestroy(&sim->out));
  PetscCall(TSDestroy(&sim->ts));
  PetscCall(VecDestroy(&sim->U));
  PetscCall(PetscFree6(sim->own_gid, sim->own_kind, sim->own_group, sim->own_m, sim->xref, sim->own_x0));
  PetscCall(PetscFree4(sim->perm, sim->keys, sim->pwork, sim->iwork));
  PetscCall(PetscFree6(sim->work.v, sim->work.rho, sim->work.p, sim->work.c, sim->work.m, sim->work.kind));
  PetscCall(PetscFree(sim->work.active));
  PetscCall(PetscFree3(sim->work.P, sim->work.V, sim->work.flows));
  PetscCall(NeighbourListsDestroy(&sim->work.lists));
  PetscCall(CellListDestroy(&sim->cl));
  PetscCall(HaloDestroy(&sim->halo));
  PetscCall(BoundaryDestroy(&sim->bnd));
  PetscCall(DMDestroy(&sim->sw));
  PetscCall(DomainDestroy(&sim->dom));
  PetscCall(GeometryDestroy(&sim->geo));
  PetscFunctionReturn(PETSC_SUCCESS);
}
