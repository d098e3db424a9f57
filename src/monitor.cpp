// Health checks of the state after each step, and the progress line (monitor.h).
#include "sph/monitor.h"
#include "sph/errors.h"
#include <csignal>

PetscErrorCode MonitorSetFromOptions(MPI_Comm comm, Monitor *mon)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(mon, sizeof(*mon)));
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
  PetscCheck(mon->max_density_change > 0, comm, SPH_ERR_INPUT, "-sph_max_density_change %g must be positive", (double)mon->max_density_change);
  PetscCheck(mon->max_speed > 0, comm, SPH_ERR_INPUT, "-sph_max_speed %g must be positive", (double)mon->max_speed);
  PetscCheck(mon->min_dt_factor >= 0 && mon->min_dt_factor < 1, comm, SPH_ERR_INPUT, "-sph_min_dt %g must be in [0, 1)", (double)mon->min_dt_factor);
  PetscCheck(mon->interval >= 0, comm, SPH_ERR_INPUT, "-sph_monitor %g must not be negative", (double)mon->interval);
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

PetscErrorCode MonitorStart(Monitor *mon, PetscInt step, PetscReal t)
{
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&mon->w_start));
  mon->w_last     = mon->w_start;
  mon->t_start    = t;
  mon->step_start = step;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Why a particle's state is unacceptable (0: it is fine).
static int BadState(const Monitor *mon, const Physics *ph, const StateLayout &lay, const PetscReal *ui)
{
  PetscReal v2 = 0;
  for (PetscInt d = 0; d < lay.dim; d++) v2 += ui[lay.v + d] * ui[lay.v + d];
  for (PetscInt c = 0; c < lay.dof; c++)
    if (!std::isfinite(ui[c])) return 1;
  if (std::fabs(ui[lay.rho] / ph->rho0 - 1) > mon->max_density_change) return 2;
  if (v2 > mon->max_speed * mon->max_speed * ph->c0 * ph->c0) return 3;
  return 0;
}

// The message of the lowest rank with a bad particle (bad_rank = size - that rank), on every rank.
static PetscErrorCode BadParticleMessage(const State *st, const StepInfo *info, PetscInt bad, int reason, PetscMPIInt who, const PetscReal u[], char msg[], size_t len)
{
  static const char *const why[] = {"", "a non-finite value", "a density out of bounds (-sph_max_density_change)", "a speed above the limit (-sph_max_speed)"};
  PetscMPIInt              rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(st->comm, &rank));
  if (rank == who) {
    const StateLayout lay = st->lay;
    PetscReal         x[3], v[3];
    StateVecGet(lay.dim, &u[lay.dof * bad], x);
    StateVecGet(lay.dim, &u[lay.dof * bad + lay.v], v);
    PetscCall(PetscSNPrintf(msg, len, "the run failed at step %" PetscInt_FMT ", t = %g s: particle %" PetscInt64_FMT " (kind %" PetscInt_FMT ") has %s: position (%g, %g, %g), velocity (%g, %g, %g), density %g; try a smaller -sph_cfl or -sph_dt", info->step, (double)info->t, st->gid[bad], st->kind[bad], why[reason], (double)x[0], (double)x[1], (double)x[2], (double)v[0], (double)v[1], (double)v[2], (double)u[lay.dof * bad + lay.rho]));
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)len, MPI_CHAR, who, st->comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MonitorCheckStep(Monitor *mon, const State *st, const Physics *ph, const StepInfo *info, StepStatus *ss)
{
  const PetscReal *u;
  PetscMPIInt      rank, size;
  PetscLogDouble   now;
  PetscInt         bad = -1;
  int              reason = 0;
  StepReduction    loc = {0, 0, 0, (PetscReal)stop_signal, 0, info->event}, glob;
  static_assert(sizeof(StepReduction) % sizeof(PetscReal) == 0, "StepReduction holds reals only");

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(st->comm, &rank));
  PetscCallMPI(MPI_Comm_size(st->comm, &size));
  PetscCall(PetscTime(&now));
  PetscCall(VecGetArrayRead(st->U, &u));
  for (PetscInt i = 0; i < st->n; i++) {
    const PetscReal *ui = &u[st->lay.dof * i];
    PetscReal        d2 = 0;
    for (PetscInt d = 0; d < st->lay.dim; d++) {
      const PetscReal e = ui[d] - (PetscReal)st->xref[st->lay.dim * i + d];
      d2 += e * e;
    }
    loc.displacement2 = PetscMax(loc.displacement2, d2);
    if (bad < 0 && (reason = BadState(mon, ph, st->lay, ui))) bad = i;
  }
  if (bad >= 0) loc.bad_rank = size - rank; // the lowest rank with a bad particle reports it
  if (rank == 0) {
    loc.since_progress   = now - mon->w_last;
    loc.since_checkpoint = now - info->checkpoint_wtime;
  }
  PetscCall(MPIU_Allreduce(&loc, &glob, (PetscMPIInt)(sizeof(StepReduction) / sizeof(PetscReal)), MPIU_REAL, MPI_MAX, st->comm));
  ss->failed = PETSC_FALSE;
  if (glob.bad_rank > 0) {
    ss->failed = PETSC_TRUE;
    PetscCall(BadParticleMessage(st, info, bad, reason, size - (PetscMPIInt)glob.bad_rank, u, ss->message, sizeof(ss->message)));
  }
  PetscCall(VecRestoreArrayRead(st->U, &u));
  if (!ss->failed && info->cfl) {
    if (mon->dt_first == 0) mon->dt_first = info->dt;
    if (info->dt < mon->min_dt_factor * mon->dt_first) {
      ss->failed = PETSC_TRUE;
      PetscCall(PetscSNPrintf(ss->message, sizeof(ss->message), "the time step collapsed at step %" PetscInt_FMT ", t = %g s: dt = %g s, below %g of the first step %g s (-sph_min_dt; max acceleration %g m/s^2, max sound speed %g m/s, max |mu| %g m/s)", info->step, (double)info->t, (double)info->dt, (double)mon->min_dt_factor, (double)mon->dt_first, (double)info->maxima[0], (double)info->maxima[1], (double)info->maxima[2]));
    }
  }
  ss->displacement = std::sqrt(glob.displacement2);
  ss->progress_due = (PetscBool)(mon->interval > 0 && glob.since_progress >= mon->interval);
  ss->stop         = (PetscBool)(glob.signal != 0);
  ss->checkpoint   = (PetscBool)(info->checkpoint_period > 0 && glob.since_checkpoint >= info->checkpoint_period);
  ss->event        = (PetscBool)(glob.event > 0);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MonitorPrintProgress(Monitor *mon, MPI_Comm comm, PetscInt step, PetscReal t, PetscReal dt, PetscReal t_end, PetscInt n, const char extra[])
{
  PetscLogDouble now;

  PetscFunctionBeginUser;
  PetscCall(PetscTime(&now));
  const PetscReal elapsed = now - mon->w_start, rate = (step - mon->step_start) / elapsed;
  const PetscReal eta     = t > mon->t_start ? (t_end - t) * elapsed / (t - mon->t_start) : 0;
  PetscCall(PetscPrintf(comm, "step %" PetscInt_FMT "  t = %.6g / %.6g s (%.1f%%)  dt = %.3e s  %" PetscInt_FMT " particles  %.3e particle-steps/s  elapsed %.1f s  ETA %.1f s%s\n", step, (double)t, (double)t_end, (double)(100 * t / t_end), (double)dt, n, (double)(rate * n), (double)elapsed, (double)eta, extra));
  mon->w_last = now;
  PetscFunctionReturn(PETSC_SUCCESS);
}
