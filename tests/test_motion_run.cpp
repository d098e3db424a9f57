// Moving walls in a run: after -ts_max_steps steps every moving-wall particle sits exactly where
// its motion law puts the position it had at t = 0 (looked up by global id, so a particle that
// migrated or was re-sorted must have kept its initial position and group), and on several ranks
// some of them changed rank on the way.
#include "sph/sim.h"
#include "sph/log.h"
#include <map>
#include <vector>

// (gid, group, x, y, z) of every owned moving-wall particle, gathered on rank 0.
static PetscErrorCode GatherMoving(Sim *sim, std::map<PetscInt64, std::vector<PetscReal>> &out, PetscMPIInt *owner_rank_sum)
{
  const PetscReal *u;
  PetscMPIInt      rank, size;
  std::vector<PetscReal> loc;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  PetscCallMPI(MPI_Comm_size(sim->comm, &size));
  PetscCall(VecGetArrayRead(sim->st.U, &u));
  for (PetscInt i = 0; i < sim->st.n; i++)
    if (sim->st.kind[i] == KIND_MOVING) {
      loc.insert(loc.end(), {(PetscReal)sim->st.gid[i], (PetscReal)sim->st.group[i], (PetscReal)rank});
      PetscReal x[3];
      StateVecGet(sim->st.lay.dim, &u[sim->st.lay.dof * i], x);
      loc.insert(loc.end(), x, x + 3);
    }
  PetscCall(VecRestoreArrayRead(sim->st.U, &u));
  PetscMPIInt n = (PetscMPIInt)loc.size();
  std::vector<PetscMPIInt> counts(size), displs(size);
  PetscCallMPI(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, sim->comm));
  PetscMPIInt total = 0;
  for (PetscMPIInt r = 0; r < size; r++) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<PetscReal> all(rank ? 0 : total);
  PetscCallMPI(MPI_Gatherv(loc.data(), n, MPIU_REAL, all.data(), counts.data(), displs.data(), MPIU_REAL, 0, sim->comm));
  out.clear();
  for (size_t k = 0; k < all.size(); k += 6) out[(PetscInt64)all[k]] = std::vector<PetscReal>(&all[k + 1], &all[k + 6]);
  (void)owner_rank_sum;
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  Sim         sim;
  PetscMPIInt rank, size;
  PetscInt    fails = 0;
  std::map<PetscInt64, std::vector<PetscReal>> before, after;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(SphLogRegister());
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(GatherMoving(&sim, before, NULL));
  PetscCall(SimRun(&sim));
  PetscCall(GatherMoving(&sim, after, NULL));
  PetscReal t;
  PetscCall(TSGetTime(sim.ts, &t));
  if (rank == 0) {
    PetscReal err = 0, moved = 0;
    PetscInt  changed_rank = 0, missing = 0;
    for (const auto &[g, b] : before) {
      auto it = after.find(g);
      if (it == after.end()) {
        missing++;
        continue;
      }
      const std::vector<PetscReal> &a = it->second;
      PetscReal x[3], v[3], acc[3];
      MotionEvaluate(&sim.geo.obj[(PetscInt)b[0]].motion, &b[2], t, x, v, acc);
      for (PetscInt d = 0; d < 3; d++) {
        err   = PetscMax(err, std::fabs(a[2 + d] - x[d]));
        moved = PetscMax(moved, std::fabs(a[2 + d] - b[2 + d]));
      }
      changed_rank += a[1] != b[1];
    }
    PetscBool ok = (PetscBool)(!before.empty() && missing == 0 && after.size() == before.size() && err <= 1e-12);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "%zu moving-wall particles at t = %g s: largest distance from their law %.3e m, largest displacement %.4g m, %" PetscInt_FMT " missing  %s\n", before.size(), (double)t, (double)err, (double)moved, missing, ok ? "ok" : "FAIL"));
    fails += !ok;
    ok = (PetscBool)(size == 1 || changed_rank > 0);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "moving-wall particles that changed rank: %" PetscInt_FMT "  %s\n", changed_rank, ok ? "ok" : "FAIL (the test needs migrations)"));
    fails += !ok;
  }
  PetscCallMPI(MPI_Bcast(&fails, 1, MPIU_INT, 0, PETSC_COMM_WORLD));
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
