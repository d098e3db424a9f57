// Inflow and outflow as the run goes (inout.h): the events at rebuilds, inout.csv, the totals.
#include "sph/inout.h"
#include <algorithm>
#include <vector>

static inline bool Crossed(const Inlet *in, const PetscReal x[3])
{
  return in->sign * (x[in->axis] - in->plane) >= 0;
}

static bool InOutlet(const InOut *io, const PetscReal x[3], PetscReal inset)
{
  for (PetscInt k = 0; k < io->noutlet; k++)
    if (InOutInBox(io->outlet[k].zone, x, inset)) return true;
  return false;
}

// What the next event rebuild does with a particle of this kind and group at x.
typedef enum { EVENT_NONE, EVENT_INJECT, EVENT_TO_OUTLET, EVENT_REMOVE } Event;
static Event EventOf(const InOut *io, PetscInt kind, PetscInt group, const PetscReal x[3])
{
  if (kind == KIND_INLET) return Crossed(&io->inlet[group - io->group0], x) ? EVENT_INJECT : EVENT_NONE; // it becomes fluid
  if (kind == KIND_FLUID) return InOutlet(io, x, 0) ? EVENT_TO_OUTLET : EVENT_NONE;
  if (kind == KIND_OUTLET) return InOutlet(io, x, 0) ? EVENT_NONE : EVENT_REMOVE;
  return EVENT_NONE;
}

PetscErrorCode InOutDue(const InOut *io, const State *st, PetscReal *due)
{
  const PetscReal *u;

  PetscFunctionBeginUser;
  *due = 0;
  if (!io->ninlet && !io->noutlet) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(VecGetArrayRead(st->U, &u));
  for (PetscInt i = 0; i < st->n && !*due; i++) {
    PetscReal x[3];
    StateVecGet(st->lay.dim, &u[st->lay.dof * i], x);
    if (EventOf(io, st->kind[i], st->group[i], x) != EVENT_NONE) *due = 1;
  }
  PetscCall(VecRestoreArrayRead(st->U, &u));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Over the ranks, of n particles: fluid particles, their mass and volume sum m/rho, inlet and
// outlet buffer particles; rho[i stride].
static PetscErrorCode Tally(MPI_Comm comm, PetscInt n, const PetscReal rho[], PetscInt stride, const PetscReal m[], const PetscInt kind[], PetscReal t[5])
{
  PetscFunctionBeginUser;
  for (PetscInt c = 0; c < 5; c++) t[c] = 0;
  for (PetscInt i = 0; i < n; i++) {
    if (kind[i] == KIND_INLET) t[3] += 1;
    if (kind[i] == KIND_OUTLET) t[4] += 1;
    if (!KindIsFluid(kind[i])) continue;
    t[0] += 1;
    t[1] += m[i];
    t[2] += m[i] / rho[stride * i];
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, t, 5, MPIU_REAL, MPIU_SUM, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The tally of the owned particles of st.
static PetscErrorCode TallyState(const State *st, PetscReal t[5])
{
  const PetscReal *u;

  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(st->U, &u));
  PetscCall(Tally(st->comm, st->n, &u[st->lay.rho], st->lay.dof, st->m, st->kind, t));
  PetscCall(VecRestoreArrayRead(st->U, &u));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// One row of inout.csv from the tally t.
static PetscErrorCode WriteRow(InOut *io, PetscInt step, PetscReal time, const PetscReal t[5])
{
  const PetscReal row[7] = {(PetscReal)io->injected, (PetscReal)io->removed, t[0], t[1], t[2], t[3], t[4]};

  PetscFunctionBeginUser;
  PetscCall(CsvRow(&io->csv, step, time, 7, row));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// A new inlet buffer particle: it takes the place of one that crossed the inflow plane.
typedef struct {
  PetscReal  x[3], x0[3], v[3], rho, m;
  PetscInt   group;
  PetscInt64 parent; // the id of the particle that left the buffer
} Spawn;

// The events of the local particles: buffer particles across their plane become fluid and
// leave a successor to spawn, fluid in an outlet becomes outlet buffer, outlet buffer out of
// its box is to go (its indices, ascending).
static PetscErrorCode ClassifyEvents(const InOut *io, DM sw, std::vector<Spawn> &spawn, std::vector<PetscInt> &gone, PetscInt64 *converted)
{
  ParticleFields f;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; i < f.n; i++) {
    const PetscReal *ui = &f.u[f.lay.dof * i];
    PetscReal        x[3], v[3], x0[3] = {0, 0, 0};
    StateVecGet(f.lay.dim, ui, x);
    StateVecGet(f.lay.dim, &ui[f.lay.v], v);
    if (f.x0) StateVecGet(f.lay.dim, &f.x0[f.lay.dim * i], x0);
    const Event event = EventOf(io, f.kind[i], f.group[i], x);
    if (event == EVENT_INJECT) {
      const Inlet *in = &io->inlet[f.group[i] - io->group0];
      // Its successor enters the buffer one buffer depth upstream, on the same law (initial
      // position shifted as well), with its velocity and density.
      Spawn s = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, ui[f.lay.rho], f.m[i], f.group[i], f.gid[i]};
      for (PetscInt d = 0; d < 3; d++) {
        const PetscReal back = d == in->axis ? in->sign * in->shift : 0;
        s.x[d]               = x[d] - back;
        s.x0[d]              = x0[d] - back;
        s.v[d]               = v[d];
      }
      spawn.push_back(s);
      f.kind[i] = KIND_FLUID;
    } else if (event == EVENT_TO_OUTLET) {
      f.kind[i] = KIND_OUTLET; // it keeps its velocity and density
      (*converted)++;
    } else if (event == EVENT_REMOVE) gone.push_back(i);
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// New ids from io->next_gid on, in the order of their parents' ids, so they do not depend on
// which rank holds what; adds the spawned particles to the swarm. *total: spawned on all ranks.
static PetscErrorCode AddSpawned(const InOut *io, DM sw, const std::vector<Spawn> &spawn, PetscInt64 *total)
{
  MPI_Comm       comm;
  PetscMPIInt    rank, size;
  ParticleFields f;
  PetscInt       n0;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscMPIInt              nloc = (PetscMPIInt)spawn.size();
  std::vector<PetscMPIInt> counts(size), displs(size + 1, 0);
  PetscCallMPI(MPI_Allgather(&nloc, 1, MPI_INT, counts.data(), 1, MPI_INT, comm));
  for (PetscMPIInt r = 0; r < size; r++) displs[r + 1] = displs[r] + counts[r];
  std::vector<PetscInt64> mine(nloc), all(displs[size]);
  for (PetscMPIInt s = 0; s < nloc; s++) mine[s] = spawn[s].parent;
  PetscCallMPI(MPI_Allgatherv(mine.data(), nloc, MPIU_INT64, all.data(), counts.data(), displs.data(), MPIU_INT64, comm));
  std::sort(all.begin(), all.end());
  PetscCall(DMSwarmGetLocalSize(sw, &n0));
  PetscCall(DMSwarmAddNPoints(sw, nloc));
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscMPIInt s = 0; s < nloc; s++) {
    const Spawn   &p = spawn[s];
    const PetscInt i = n0 + s;
    ParticlesZero(&f, i);
    PetscReal *ui = &f.u[f.lay.dof * i];
    StateVecSet(f.lay.dim, ui, p.x);
    StateVecSet(f.lay.dim, &ui[f.lay.v], p.v);
    StateVecSet(f.lay.dim, &f.x0[f.lay.dim * i], p.x0);
    ui[f.lay.rho] = p.rho;
    f.m[i]     = p.m;
    f.kind[i]  = KIND_INLET;
    f.group[i] = p.group;
    f.gid[i]   = io->next_gid + (std::lower_bound(all.begin(), all.end(), p.parent) - all.begin());
    f.rank[i]  = rank;
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  *total = (PetscInt64)all.size();
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutApply(InOut *io, DM sw, PetscInt step, PetscReal t)
{
  MPI_Comm              comm;
  std::vector<Spawn>    spawn;
  std::vector<PetscInt> gone;
  PetscInt64            ev[3] = {0, 0, 0}; // injections, conversions to the outlet buffer, removals

  PetscFunctionBeginUser;
  // Only when an event is due: other rebuilds (a restart's among them) leave the particles be.
  if (!io->due) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCall(ClassifyEvents(io, sw, spawn, gone, &ev[1]));
  // Removal moves the last particle into the freed slot: walk backwards.
  for (auto i = gone.rbegin(); i != gone.rend(); ++i) PetscCall(DMSwarmRemovePointAtIndex(sw, *i));
  PetscCall(AddSpawned(io, sw, spawn, &ev[0]));
  ev[2] = (PetscInt64)gone.size();
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &ev[1], 2, MPIU_INT64, MPI_SUM, comm));
  io->next_gid += ev[0];
  io->injected += ev[0];
  io->removed += ev[2];
  if (ev[0] || ev[1] || ev[2]) {
    ParticleFields f;
    PetscReal      tally[5];
    PetscCall(ParticlesGetFields(sw, &f));
    PetscCall(Tally(comm, f.n, &f.u[f.lay.rho], f.lay.dof, f.m, f.kind, tally));
    PetscCall(ParticlesRestoreFields(sw, &f));
    PetscCall(WriteRow(io, step, t, tally));
  }
  io->due = PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutOpen(InOut *io, const char dir[], PetscInt restart_step, const State *st)
{
  PetscReal tally[5];
  char      file[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  if (!io->ninlet && !io->noutlet) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscSNPrintf(file, sizeof(file), "%s/inout.csv", dir));
  // The rows are written at rebuilds, before a checkpoint of the same step: keep that step's.
  PetscCall(CsvOpen(st->comm, &io->csv, file, "step,time,injected,removed,fluid_particles,fluid_mass,fluid_volume,inlet_particles,outlet_particles", restart_step >= 0 ? restart_step + 1 : -1));
  PetscCall(TallyState(st, tally));
  io->first[0] = tally[0];
  io->first[1] = tally[2];
  if (restart_step < 0) PetscCall(WriteRow(io, 0, 0, tally));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutSummary(InOut *io, const State *st)
{
  PetscReal tally[5];

  PetscFunctionBeginUser;
  if (!io->ninlet && !io->noutlet) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(TallyState(st, tally));
  PetscCall(PetscPrintf(st->comm, "inflow and outflow: %" PetscInt64_FMT " particles injected, %" PetscInt64_FMT " removed; fluid particles %.0f -> %.0f, fluid volume %g -> %g m^%" PetscInt_FMT " (%+.3f%%); next id %" PetscInt64_FMT "\n", io->injected, io->removed, (double)io->first[0], (double)tally[0], (double)io->first[1], (double)tally[2], io->dim, (double)(100 * (tally[2] / io->first[1] - 1)), io->next_gid));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutProgress(const InOut *io, char buf[], size_t len)
{
  PetscFunctionBeginUser;
  buf[0] = 0;
  if (io->ninlet || io->noutlet) PetscCall(PetscSNPrintf(buf, len, "  injected %" PetscInt64_FMT "  removed by outlets %" PetscInt64_FMT, io->injected, io->removed));
  PetscFunctionReturn(PETSC_SUCCESS);
}
