// Health checks of the state after each step, and the progress line.
#include "sph/sim.h"
#include <csignal>

PetscErrorCode MonitorSetFromOptions(MPI_Comm comm, Monitor *mon)
{
  PetscFunctionBeginUser;
  mon->max_density_change = 0.5;
  mon->max_speed          = 1.0;
  mon->min_dt_factor      = 1e-3;
  mon->interval           = 5.0;
  PetscOptionsBegin(comm, NULL, "Run monitoring options", NULL);
  PetscCall(PetscOptionsReal("-sph_max_density_change", "Stop when a particle's |rho/rho0 - 1| exceeds this", NULL, mon->max_density_change, &mon->max_density_change, NULL));
  PetscCall(PetscOptionsReal("-sph_max_speed", "Stop when a particle is faster than this many c0", NULL, mon->max_speed, &mon->max_speed, NULL));
  PetscCall(PetscOptionsReal("-sph_min_dt", "Stop when the CFL step falls below this fraction of the first step", NULL, mon->min_dt_factor, &mon->min_dt_factor, NULL));
  PetscCall(PetscOptionsReal("-sph_monitor", "Seconds of wall time between progress lines (0: none)", NULL, mon->interval, &mon->interval, NULL));
  PetscOptionsEnd();
  PetscCheck(mon->max_density_change > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_max_density_change %g must be positive", (double)mon->max_density_change);
  PetscCheck(mon->max_speed > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_max_speed %g must be positive", (double)mon->max_speed);
  PetscCheck(mon->min_dt_factor >= 0 && mon->min_dt_factor < 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_min_dt %g must be in [0, 1)", (double)mon->min_dt_factor);
  PetscCheck(mon->interval >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_monitor %g must not be negative", (double)mon->interval);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static volatile sig_atomic_t stop_signal = 0;
static void OnSignal(int sig) { stop_signal = sig; }

PetscErrorCode MonitorInstallSignalHandlers(void)
{
  PetscFunctionBeginUser;
  // Batch schedulers send SIGTERM (or a chosen SIGUSR1) some time before killing a job.
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGUSR1, OnSignal);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Why a particle's state is unacceptable (0: it is fine).
static int BadState(const Sim *sim, const PetscReal *ui)
{
  const Physics  *ph = &sim->ph;
  const PetscReal v2 = ui[3] * ui[3] + ui[4] * ui[4] + ui[5] * ui[5];
  for (PetscInt c = 0; c < STATE_DOF; c++)
    if (!std::isfinite(ui[c])) return 1;
  if (std::fabs(ui[6] / ph->rho0 - 1) > sim->mon.max_density_change) return 2;
  if (v2 > sim->mon.max_speed * sim->mon.max_speed * ph->c0 * ph->c0) return 3;
  return 0;
}

PetscErrorCode SimCheckStep(Sim *sim, PetscInt step, PetscReal t, PetscReal dt, StepStatus *st)
{
  static const char *const why[] = {"", "a non-finite value", "a density out of bounds (-sph_max_density_change)", "a speed above the limit (-sph_max_speed)"};
  const PetscReal         *u;
  PetscMPIInt              rank, size;
  PetscLogDouble           now;
  PetscInt                 bad = -1;
  int                      reason = 0;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  PetscCallMPI(MPI_Comm_size(sim->comm, &size));
  PetscCall(PetscTime(&now));
  PetscReal loc[6] = {0, 0, 0, (PetscReal)stop_signal, 0, 0}, glob[6];
  PetscCall(VecGetArrayRead(sim->U, &u));
  loc[5] = InOutDue(&sim->io, sim->nown, u, sim->own_kind, sim->own_group);
  for (PetscInt i = 0; i < sim->nown; i++) {
    const PetscReal *ui = &u[STATE_DOF * i];
    PetscReal        d2 = 0;
    for (PetscInt d = 0; d < 3; d++) d2 += (ui[d] - sim->xref[3 * i + d]) * (ui[d] - sim->xref[3 * i + d]);
    loc[0] = PetscMax(loc[0], d2);
    if (bad < 0 && (reason = BadState(sim, ui))) bad = i;
  }
  if (bad >= 0) loc[1] = size - rank; // the lowest rank with a bad particle reports it
  if (rank == 0) {
    loc[2] = now - sim->mon.w_last;
    loc[4] = now - sim->ck.w_last;
  }
  PetscCall(MPIU_Allreduce(loc, glob, 6, MPIU_REAL, MPI_MAX, sim->comm));
  if (glob[1] > 0) {
    char              msg[512];
    const PetscMPIInt who = size - (PetscMPIInt)glob[1];
    if (rank == who) {
      const PetscReal *ui = &u[STATE_DOF * bad];
      PetscCall(PetscSNPrintf(msg, sizeof(msg), "the run failed at step %" PetscInt_FMT ", t = %g s: particle %" PetscInt64_FMT " (kind %" PetscInt_FMT ") has %s: position (%g, %g, %g), velocity (%g, %g, %g), density %g", step, (double)t, sim->own_gid[bad], sim->own_kind[bad], why[reason], (double)ui[0], (double)ui[1], (double)ui[2], (double)ui[3], (double)ui[4], (double)ui[5], (double)ui[6]));
    }
    PetscCall(VecRestoreArrayRead(sim->U, &u));
    PetscCallMPI(MPI_Bcast(msg, sizeof(msg), MPI_CHAR, who, sim->comm));
    PetscCall(PetscPrintf(sim->comm, "%s\nwriting the state for inspection:\n", msg));
    PetscCall(SimSyncSwarm(sim));
    PetscCall(OutputWrite(&sim->out, sim->sw, t, step));
    SETERRQ(sim->comm, PETSC_ERR_FP, "%s; try a smaller -sph_cfl or -sph_dt", msg);
  }
  PetscCall(VecRestoreArrayRead(sim->U, &u));
  if (sim->dt_fixed == 0) {
    if (sim->mon.dt_first == 0) sim->mon.dt_first = dt;
    if (dt < sim->mon.min_dt_factor * sim->mon.dt_first) {
      PetscCall(PetscPrintf(sim->comm, "the time step collapsed at step %" PetscInt_FMT ", t = %g s: dt = %g s, below %g of the first step %g s (max acceleration %g m/s^2, max sound speed %g m/s, max |mu| %g m/s)\nwriting the state for inspection:\n", step, (double)t, (double)dt, (double)sim->mon.min_dt_factor, (double)sim->mon.dt_first, (double)sim->amax, (double)sim->cmax, (double)sim->mumax));
      PetscCall(SimSyncSwarm(sim));
      PetscCall(OutputWrite(&sim->out, sim->sw, t, step));
      SETERRQ(sim->comm, PETSC_ERR_FP, "the time step collapsed at step %" PetscInt_FMT ", t = %g s: dt = %g s (-sph_min_dt %g)", step, (double)t, (double)dt, (double)sim->mon.min_dt_factor);
    }
  }
  st->displacement = std::sqrt(glob[0]);
  st->progress_due = (PetscBool)(sim->mon.interval > 0 && glob[2] >= sim->mon.interval);
  st->stop         = (PetscBool)(glob[3] != 0);
  st->checkpoint   = (PetscBool)(sim->ck.walltime > 0 && glob[4] >= sim->ck.walltime);
  sim->io.due      = (PetscBool)(glob[5] > 0);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SimPrintProgress(Sim *sim, PetscInt step, PetscReal t, PetscReal dt, PetscReal t_end)
{
  PetscLogDouble now;
  PetscInt       n;

  PetscFunctionBeginUser;
  PetscCall(PetscTime(&now));
  PetscCall(DMSwarmGetSize(sim->sw, &n));
  const PetscReal elapsed = now - sim->mon.w_start, rate = (step - sim->mon.step_start) / elapsed;
  const PetscReal eta     = t > sim->mon.t_start ? (t_end - t) * elapsed / (t - sim->mon.t_start) : 0;
  char inout[96] = "";
  if (sim->io.ninlet || sim->io.noutlet) PetscCall(PetscSNPrintf(inout, sizeof(inout), "  injected %" PetscInt64_FMT "  removed by outlets %" PetscInt64_FMT, sim->io.injected, sim->io.removed));
  PetscCall(PetscPrintf(sim->comm, "step %" PetscInt_FMT "  t = %.6g / %.6g s (%.1f%%)  dt = %.3e s  %" PetscInt_FMT " particles  %.3e particle-steps/s  elapsed %.1f s  ETA %.1f s%s\n", step, (double)t, (double)t_end, (double)(100 * t / t_end), (double)dt, n, (double)(rate * n), (double)elapsed, (double)eta, inout));
  sim->mon.w_last = now;
  PetscFunctionReturn(PETSC_SUCCESS);
}
