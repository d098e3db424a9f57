#include "sph/sim.h"
#include "sph/log.h"
#include <petscviewerhdf5.h>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <vector>
#include <filesystem>
#include <string>

PetscErrorCode CheckpointSetFromOptions(MPI_Comm comm, const char dir[], Checkpoint *ck)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(ck, sizeof(*ck)));
  ck->final = PETSC_TRUE;
  ck->keep  = 2;
  ck->crash = -1;
  PetscCall(PetscStrncpy(ck->dir, dir, sizeof(ck->dir)));
  PetscOptionsBegin(comm, NULL, "Checkpoint and restart options", NULL);
  PetscCall(PetscOptionsReal("-sph_checkpoint_interval", "Physical time between checkpoints [s] (0: none)", NULL, ck->interval, &ck->interval, NULL));
  PetscCall(PetscOptionsReal("-sph_checkpoint_walltime", "Wall-clock time between checkpoints [s] (0: none)", NULL, ck->walltime, &ck->walltime, NULL));
  PetscCall(PetscOptionsBool("-sph_checkpoint_final", "Write a checkpoint at the end of the run (and on SIGTERM/SIGUSR1)", NULL, ck->final, &ck->final, NULL));
  PetscCall(PetscOptionsInt("-sph_checkpoint_keep", "Number of checkpoints kept (older ones are deleted)", NULL, ck->keep, &ck->keep, NULL));
  PetscCall(PetscOptionsInt("-sph_checkpoint_crash", "Testing only: kill the run (SIGKILL) while it writes checkpoint number N", NULL, ck->crash, &ck->crash, NULL));
  PetscCall(PetscOptionsString("-sph_restart", "Restart from this checkpoint file, or 'latest' in the output folder", NULL, ck->restart, ck->restart, sizeof(ck->restart), NULL));
  PetscOptionsEnd();
  PetscCheck(ck->interval >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_checkpoint_interval %g must not be negative", (double)ck->interval);
  PetscCheck(ck->walltime >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_checkpoint_walltime %g must not be negative", (double)ck->walltime);
  PetscCheck(ck->keep >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_checkpoint_keep %" PetscInt_FMT " must be at least 1", ck->keep);
  ck->next = ck->interval > 0 ? ck->interval : PETSC_MAX_REAL;
  PetscCall(PetscTime(&ck->w_last));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode CheckpointName(const Checkpoint *ck, PetscInt number, char name[], size_t len)
{
  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(name, len, "%s/checkpoint_%06" PetscInt_FMT ".h5", ck->dir, number));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Writes a small array held by rank 0 as a dataset.
static PetscErrorCode WriteRootArray(MPI_Comm comm, PetscViewer viewer, const char *name, PetscInt n, const PetscReal *a)
{
  PetscMPIInt rank;
  Vec         v;
  PetscScalar *va;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(VecCreateMPI(comm, rank ? 0 : PetscMax(n, 1), PETSC_DETERMINE, &v));
  PetscCall(PetscObjectSetName((PetscObject)v, name));
  PetscCall(VecGetArray(v, &va));
  for (PetscInt i = 0; i < (rank ? 0 : n); i++) va[i] = a[i];
  if (!rank && n == 0) va[0] = 0; // HDF5 datasets cannot be empty here; the count says how many are real
  PetscCall(VecRestoreArray(v, &va));
  PetscCall(VecView(v, viewer));
  PetscCall(VecDestroy(&v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CheckpointWrite(Sim *sim, PetscInt step, PetscReal t, PetscReal dt)
{
  Checkpoint *ck = &sim->ck;
  PetscMPIInt rank;
  PetscViewer viewer;
  char        name[PETSC_MAX_PATH_LEN], tmp[PETSC_MAX_PATH_LEN + 4];
  int         err = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Output, 0, 0, 0, 0));
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  PetscCall(SimSyncSwarm(sim));
  PetscCall(CheckpointName(ck, ck->count, name, sizeof(name)));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", name));
  PetscCall(PetscViewerHDF5Open(sim->comm, tmp, FILE_MODE_WRITE, &viewer));
  PetscCall(OutputWriteState(&sim->out, sim->sw, viewer));
  if (ck->count == ck->crash) {
    PetscCall(PetscViewerFlush(viewer));
    raise(SIGKILL); // -sph_checkpoint_crash: the test of a crash in the middle of a checkpoint
  }
  const PetscInt  ivals[] = {step, sim->out.count, sim->dom.removed, ck->count};
  const char     *inames[] = {"step", "output_count", "removed", "checkpoint"};
  // The step's maxima are per rank (SimStableTimeStep reduces them): store the global ones,
  // or a restart on other ranks takes rank 0's and chooses another dt.
  PetscReal maxima[3] = {sim->amax, sim->cmax, sim->mumax};
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, maxima, 3, MPIU_REAL, MPIU_MAX, sim->comm));
  const PetscReal rvals[] = {t, dt, maxima[0], maxima[1], maxima[2], sim->mon.dt_first, sim->out.next, sim->probes.next};
  const char     *rnames[] = {"time", "dt", "amax", "cmax", "mumax", "dt_first", "output_next", "probe_next"};
  for (size_t k = 0; k < sizeof(ivals) / sizeof(ivals[0]); k++) PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", inames[k], PETSC_INT, &ivals[k]));
  for (size_t k = 0; k < sizeof(rvals) / sizeof(rvals[0]); k++) PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", rnames[k], PETSC_REAL, &rvals[k]));
  std::vector<PetscReal> npts(sim->out.npoints, sim->out.npoints + sim->out.count);
  PetscCall(InOutCheckpointWrite(&sim->io, viewer));
  PetscCall(WriteRootArray(sim->comm, viewer, "snapshot_times", sim->out.count, sim->out.times));
  PetscCall(WriteRootArray(sim->comm, viewer, "snapshot_npoints", sim->out.count, npts.data()));
  PetscCall(PetscViewerDestroy(&viewer));
  // The rename makes the checkpoint visible only once it is complete.
  if (rank == 0) {
    if (std::rename(tmp, name)) err = errno;
    char old[PETSC_MAX_PATH_LEN];
    PetscCall(CheckpointName(ck, ck->count - ck->keep, old, sizeof(old)));
    if (!err && ck->count >= ck->keep) std::remove(old);
  }
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, sim->comm));
  PetscCheck(!err, sim->comm, PETSC_ERR_FILE_WRITE, "cannot rename checkpoint %s to %s: %s", tmp, name, std::strerror(err));
  PetscCall(PetscPrintf(sim->comm, "checkpoint %" PetscInt_FMT ": t = %g s, step %" PetscInt_FMT " -> %s\n", ck->count, (double)t, step, name));
  ck->count++;
  while (ck->next <= t * (1 + 1e-12)) ck->next += ck->interval;
  PetscCall(PetscTime(&ck->w_last));
  PetscCall(PetscLogEventEnd(SPH_Output, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0: the checkpoint with the highest number in dir ("" if none).
static std::string LatestCheckpoint(const char *dir)
{
  std::string     best;
  long long       nbest = -1;
  std::error_code ec;
  for (const auto &e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    long long         n;
    char              tail[8];
    if (std::sscanf(f.c_str(), "checkpoint_%lld.%7s", &n, tail) == 2 && std::string(tail) == "h5" && n > nbest) {
      nbest = n;
      best  = e.path().string();
    }
  }
  return best;
}

static PetscErrorCode ReadRootArray(MPI_Comm comm, PetscViewer viewer, const char *name, PetscInt n, PetscReal *a)
{
  Vec                v;
  const PetscScalar *va;
  PetscInt           nv;

  PetscFunctionBeginUser;
  PetscCall(VecCreate(comm, &v));
  PetscCall(PetscObjectSetName((PetscObject)v, name));
  PetscCall(VecLoad(v, viewer));
  PetscCall(VecGetSize(v, &nv));
  PetscCheck(nv >= n, comm, PETSC_ERR_FILE_UNEXPECTED, "checkpoint dataset %s has %" PetscInt_FMT " values, expected %" PetscInt_FMT, name, nv, n);
  // Every rank needs the whole (short) array: gather it.
  Vec        all;
  VecScatter sc;
  PetscCall(VecScatterCreateToAll(v, &sc, &all));
  PetscCall(VecScatterBegin(sc, v, all, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(sc, v, all, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(all, &va));
  for (PetscInt i = 0; i < n; i++) a[i] = PetscRealPart(va[i]);
  PetscCall(VecRestoreArrayRead(all, &va));
  PetscCall(VecScatterDestroy(&sc));
  PetscCall(VecDestroy(&all));
  PetscCall(VecDestroy(&v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode CheckpointLoad(Sim *sim, RestartInfo *ri)
{
  Checkpoint *ck = &sim->ck;
  PetscMPIInt rank;
  PetscViewer viewer;
  char        file[PETSC_MAX_PATH_LEN];
  PetscBool   latest, exists = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  PetscCall(PetscStrcmp(ck->restart, "latest", &latest));
  if (latest) {
    std::string f;
    if (rank == 0) f = LatestCheckpoint(ck->dir);
    PetscCall(PetscStrncpy(file, f.c_str(), sizeof(file)));
    PetscCallMPI(MPI_Bcast(file, sizeof(file), MPI_CHAR, 0, sim->comm));
    PetscCheck(file[0], sim->comm, PETSC_ERR_FILE_OPEN, "-sph_restart latest: no checkpoint_NNNNNN.h5 in %s", ck->dir);
  } else PetscCall(PetscStrncpy(file, ck->restart, sizeof(file)));
  PetscCall(PetscTestFile(file, 'r', &exists));
  PetscCheck(exists, sim->comm, PETSC_ERR_FILE_OPEN, "-sph_restart %s: cannot read the file", file);
  PetscCall(PetscViewerHDF5Open(sim->comm, file, FILE_MODE_READ, &viewer));
  PetscCall(OutputReadState(sim->sw, viewer));
  PetscInt  *iv[]     = {&ri->step, &ri->out_count, &ri->removed, &ri->count};
  const char *inames[] = {"step", "output_count", "removed", "checkpoint"};
  PetscReal *rv[]     = {&ri->time, &ri->dt, &ri->amax, &ri->cmax, &ri->mumax, &ri->dt_first, &ri->out_next, &ri->probe_next};
  const char *rnames[] = {"time", "dt", "amax", "cmax", "mumax", "dt_first", "output_next", "probe_next"};
  for (size_t k = 0; k < sizeof(iv) / sizeof(iv[0]); k++) PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", inames[k], PETSC_INT, NULL, iv[k]));
  for (size_t k = 0; k < sizeof(rv) / sizeof(rv[0]); k++) PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", rnames[k], PETSC_REAL, NULL, rv[k]));
  PetscCall(InOutCheckpointRead(&sim->io, sim->sw, viewer));
  PetscCall(PetscMalloc2(ri->out_count, &ri->snap_times, ri->out_count, &ri->snap_npoints));
  std::vector<PetscReal> npts(ri->out_count);
  PetscCall(ReadRootArray(sim->comm, viewer, "snapshot_times", ri->out_count, ri->snap_times));
  PetscCall(ReadRootArray(sim->comm, viewer, "snapshot_npoints", ri->out_count, npts.data()));
  for (PetscInt s = 0; s < ri->out_count; s++) ri->snap_npoints[s] = (PetscInt)npts[s];
  PetscCall(PetscViewerDestroy(&viewer));
  PetscCall(PetscPrintf(sim->comm, "restart from %s: t = %g s, step %" PetscInt_FMT "\n", file, (double)ri->time, ri->step));
  PetscFunctionReturn(PETSC_SUCCESS);
}
