// The same simulation on this communicator (with -test_threads n OpenMP threads per rank) and on rank 0 alone (one thread) must agree:
//  1. the RHS of a perturbed state (random velocities, densities and displacements) on every
//     owned particle equals the 1-rank RHS;
//  2. after -ts_max_steps steps from that state (a dam break with migrations) the particle count, the total
//     mass and the set of global ids are unchanged, and the state equals the 1-rank state.
// Prints the largest relative differences and whether they are bitwise zero.
#include "sph/sim.h"
#include "sph/log.h"
#include <map>
#ifdef _OPENMP
  #include <omp.h>
#endif
#include <random>
#include <vector>

// (gid -> dof values) of an array over the owned particles, gathered on rank 0.
static PetscErrorCode Gather(Sim *sim, const PetscReal *v, PetscMPIInt dof, std::map<PetscInt64, std::vector<PetscReal>> &out)
{
  PetscMPIInt size, rank;
  PetscInt    n = sim->st.n;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(sim->comm, &size));
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  std::vector<PetscMPIInt> counts(size), displs(size), counts7(size), displs7(size);
  PetscMPIInt              nn = (PetscMPIInt)n;
  PetscCallMPI(MPI_Gather(&nn, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, sim->comm));
  PetscMPIInt total = 0;
  for (PetscMPIInt r = 0; r < size; r++) {
    displs[r]  = total;
    counts7[r] = dof * counts[r];
    displs7[r] = dof * total;
    total += counts[r];
  }
  std::vector<PetscInt64> gids(rank ? 0 : total);
  std::vector<PetscReal>  vals(rank ? 0 : dof * total);
  PetscCallMPI(MPI_Gatherv(sim->st.gid, nn, MPIU_INT64, gids.data(), counts.data(), displs.data(), MPIU_INT64, 0, sim->comm));
  PetscCallMPI(MPI_Gatherv(v, dof * nn, MPIU_REAL, vals.data(), counts7.data(), displs7.data(), MPIU_REAL, 0, sim->comm));
  out.clear();
  for (PetscMPIInt i = 0; i < (rank ? 0 : total); i++) out[gids[i]] = std::vector<PetscReal>(&vals[dof * i], &vals[dof * (i + 1)]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Largest difference of each of position, velocity and density, relative to the largest value.
static void Compare(const std::map<PetscInt64, std::vector<PetscReal>> &a, const std::map<PetscInt64, std::vector<PetscReal>> &b, PetscReal rel[3], PetscBool *same_ids)
{
  PetscReal diff[3] = {0, 0, 0}, scale[3] = {0, 0, 0};
  *same_ids         = (PetscBool)(a.size() == b.size());
  for (const auto &[g, va] : a) {
    auto it = b.find(g);
    if (it == b.end()) {
      *same_ids = PETSC_FALSE;
      continue;
    }
    const StateLayout lay = StateLayoutOf(((PetscInt)va.size() - 1) / 2);
    for (PetscInt c = 0; c < lay.dof; c++) {
      const PetscInt q = c < lay.v ? 0 : (c < lay.rho ? 1 : 2);
      diff[q]          = PetscMax(diff[q], std::fabs(va[c] - it->second[c]));
      scale[q]         = PetscMax(scale[q], std::fabs(va[c]));
    }
  }
  for (PetscInt q = 0; q < 3; q++) rel[q] = scale[q] > 0 ? diff[q] / scale[q] : diff[q];
}

// Random velocity (up to -test_speed, default 0.5 m/s), density and displacement drawn from the
// global id, so every layout gets the same.
static PetscErrorCode Perturb(Sim *sim)
{
  PetscReal *u, speed = 0.5;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-test_speed", &speed, NULL));
  PetscCall(VecGetArray(sim->st.U, &u));
  for (PetscInt i = 0; i < sim->st.n; i++) {
    if (sim->st.kind[i] != KIND_FLUID) continue;
    std::mt19937_64                        gen((unsigned long long)sim->st.gid[i] * 7919ULL + 17ULL);
    std::uniform_real_distribution<double> U(-1, 1);
    const StateLayout lay = sim->st.lay;
    PetscReal        *ui  = &u[lay.dof * i], x[3], v[3];
    StateVecGet(lay.dim, ui, x);
    for (PetscInt d = 0; d < 3; d++) x[d] += 0.2 * sim->geo.dp * U(gen);
    for (PetscInt d = 0; d < 3; d++) v[d] = speed * U(gen);
    StateVecSet(lay.dim, ui, x); // in 2D in the x-z plane
    StateVecSet(lay.dim, &ui[lay.v], v);
    ui[lay.rho] *= 1 + 0.01 * U(gen);
  }
  PetscCall(VecRestoreArray(sim->st.U, &u));
  PetscCall(SimRebuild(sim, 0, 0.0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

typedef struct {
  std::map<PetscInt64, std::vector<PetscReal>> rhs, state;
  PetscInt                                     n0, n1, migrated;
  PetscReal                                    m0, m1;
} Result;

// Particle count and total mass, summed on rank 0 in global-id order so that the sum does
// not depend on where the particles are.
static PetscErrorCode TotalMass(Sim *sim, PetscInt *n, PetscReal *m)
{
  std::map<PetscInt64, std::vector<PetscReal>> mass;

  PetscFunctionBeginUser;
  PetscCall(Gather(sim, sim->st.m, 1, mass));
  *m = 0;
  for (const auto &[g, v] : mass) *m += v[0];
  PetscCall(DMSwarmGetSize(sim->st.sw, n));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode GatherVec(Sim *sim, Vec V, std::map<PetscInt64, std::vector<PetscReal>> &out)
{
  const PetscReal *v;

  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(V, &v));
  PetscCall(Gather(sim, v, sim->st.lay.dof, out));
  PetscCall(VecRestoreArrayRead(V, &v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode RunCase(MPI_Comm comm, const char *outdir, Result *res)
{
  Sim         sim;
  Vec         F;
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(PetscOptionsSetValue(NULL, "-sph_output_dir", outdir));
  // 1. RHS of a perturbed state.
  PetscCall(SimCreate(comm, &sim));
  PetscCall(Perturb(&sim));
  PetscCall(VecDuplicate(sim.st.U, &F));
  PetscCall(SimComputeRHS(&sim, 0.0, sim.st.U, F));
  PetscCall(GatherVec(&sim, F, res->rhs));
  PetscCall(VecDestroy(&F));
  PetscCall(SimDestroy(&sim));
  // 2. A run from the perturbed state: particles cross rank borders in every layout.
  PetscCall(SimCreate(comm, &sim));
  PetscCall(Perturb(&sim));
  PetscCall(TotalMass(&sim, &res->n0, &res->m0));
  std::map<PetscInt64, PetscMPIInt> owner0;
  for (PetscInt i = 0; i < sim.st.n; i++) owner0[sim.st.gid[i]] = rank;
  PetscCall(SimRun(&sim));
  PetscCall(TotalMass(&sim, &res->n1, &res->m1));
  PetscInt moved = 0;
  for (PetscInt i = 0; i < sim.st.n; i++) moved += owner0.count(sim.st.gid[i]) ? 0 : 1; // arrived from another rank
  PetscCall(MPIU_Allreduce(&moved, &res->migrated, 1, MPIU_INT, MPI_SUM, comm));
  PetscCall(GatherVec(&sim, sim.st.U, res->state));
  PetscCall(SimDestroy(&sim));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscMPIInt size, rank;
  Result      par, ser;
  PetscInt    fails = 0;
  char        dir[PETSC_MAX_PATH_LEN] = "test_parallel_output";

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(SphLogRegister());
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test_dir", dir, sizeof(dir), NULL));
  // -test_threads n: the run on this communicator uses n OpenMP threads per rank, the reference 1.
  PetscInt  threads = 1;
  PetscBool threads_set;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-test_threads", &threads, &threads_set));
#ifdef _OPENMP
  omp_set_num_threads((int)threads);
#else
  PetscCheck(!threads_set || threads == 1, PETSC_COMM_WORLD, PETSC_ERR_SUP, "-test_threads %" PetscInt_FMT ": built without OpenMP", threads);
#endif
  char pdir[PETSC_MAX_PATH_LEN + 8], sdir[PETSC_MAX_PATH_LEN + 8];
  PetscCall(PetscSNPrintf(pdir, sizeof(pdir), "%s/ranks", dir));
  PetscCall(PetscSNPrintf(sdir, sizeof(sdir), "%s/serial", dir));
  PetscCall(RunCase(PETSC_COMM_WORLD, pdir, &par));
  if (rank == 0) {
    // The reference: the same case on one rank, default layout.
    PetscCall(PetscOptionsClearValue(NULL, "-da_processors_x"));
    PetscCall(PetscOptionsClearValue(NULL, "-da_processors_y"));
    PetscCall(PetscOptionsClearValue(NULL, "-da_processors_z"));
#ifdef _OPENMP
    omp_set_num_threads(1);
#endif
    PetscCall(RunCase(PETSC_COMM_SELF, sdir, &ser));
    PetscReal rel[3];
    PetscBool ids;
    Compare(ser.rhs, par.rhs, rel, &ids);
    PetscBool ok = (PetscBool)(ids && rel[0] <= 1e-12 && rel[1] <= 1e-12 && rel[2] <= 1e-12);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "RHS on %d ranks x %d threads vs 1 rank x 1 thread, max relative difference: dx/dt %.3e, dv/dt %.3e, drho/dt %.3e (%s)  %s\n", size, (int)threads, (double)rel[0], (double)rel[1], (double)rel[2], rel[0] + rel[1] + rel[2] == 0 ? "bitwise equal" : "not bitwise", ok ? "ok" : "FAIL"));
    fails += !ok;
    Compare(ser.state, par.state, rel, &ids);
    ok = (PetscBool)(ids && rel[0] <= 1e-10 && rel[1] <= 1e-10 && rel[2] <= 1e-10);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "state after the run on %d ranks vs 1 rank, max relative difference: position %.3e, velocity %.3e, density %.3e (%s)  %s\n", size, (double)rel[0], (double)rel[1], (double)rel[2], rel[0] + rel[1] + rel[2] == 0 ? "bitwise equal" : "not bitwise", ok ? "ok" : "FAIL"));
    fails += !ok;
    ok = (PetscBool)(par.n0 == par.n1 && par.m0 == par.m1 && ids && (PetscInt)par.state.size() == par.n0);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "conservation on %d ranks: particles %" PetscInt_FMT " -> %" PetscInt_FMT ", mass %.17g -> %.17g kg, global ids %s  %s\n", size, par.n0, par.n1, (double)par.m0, (double)par.m1, ids ? "unchanged" : "CHANGED", ok ? "ok" : "FAIL"));
    fails += !ok;
    ok = (PetscBool)(size == 1 || par.migrated > 0);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "particles that changed rank during the run: %" PetscInt_FMT "  %s\n", par.migrated, ok ? "ok" : "FAIL (the test needs migrations)"));
    fails += !ok;
  }
  PetscCallMPI(MPI_Bcast(&fails, 1, MPIU_INT, 0, PETSC_COMM_WORLD));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
