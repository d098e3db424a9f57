// Halo and neighbour search against brute force on random particles, on any number of ranks
// and any -da_processors_* layout:
//  - each rank's ghosts are exactly the other ranks' particles within the halo width of its box;
//  - each owned particle's neighbours from the cell list (owned + ghosts) are exactly those
//    within the kernel support among all particles.
#include "sph/halo.h"
#include "sph/neighbours.h"
#include <algorithm>
#include <random>
#include <vector>

int main(int argc, char **argv)
{
  PetscMPIInt rank;
  PetscInt    N = 4000, bad_halo = 0, bad_nb = 0, nghost_total = 0, npairs = 0;
  PetscReal   radius = 0.1, skin = 0.03;
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {1.0, 0.7, 0.55};

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &N, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-radius", &radius, NULL));
  PetscInt split = 2;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-split", &split, NULL));
  // The same random set on every rank: global id = index.
  std::mt19937_64                        gen(12345);
  std::uniform_real_distribution<double> U01(0, 1);
  std::vector<PetscReal>                 X(3 * N);
  for (PetscInt i = 0; i < N; i++)
    for (PetscInt d = 0; d < 3; d++) X[3 * i + d] = lo[d] + U01(gen) * (hi[d] - lo[d]);

  Domain dom;
  PetscCall(DomainCreate(PETSC_COMM_WORLD, lo, hi, radius, &dom));
  DM sw;
  PetscCall(ParticlesCreate(PETSC_COMM_WORLD, &sw));
  std::vector<PetscInt> mine;
  for (PetscInt i = 0; i < N; i++)
    if (DomainOwner(&dom, &X[3 * i]) == rank) mine.push_back(i);
  const PetscInt n = (PetscInt)mine.size();
  PetscCall(DMSwarmSetLocalSizes(sw, n, 16));
  ParticleFields f;
  PetscCall(ParticlesGetFields(sw, &f));
  std::vector<PetscReal> u(STATE_DOF * (n + 1));
  for (PetscInt k = 0; k < n; k++) {
    for (PetscInt d = 0; d < 3; d++) u[STATE_DOF * k + d] = f.x[3 * k + d] = X[3 * mine[k] + d];
    f.m[k]    = 1;
    f.kind[k] = KIND_FLUID;
    f.gid[k]  = mine[k];
  }
  PetscCall(ParticlesRestoreFields(sw, &f));

  Halo halo;
  PetscCall(HaloCreate(&halo, radius + skin));
  PetscCall(HaloBuild(&halo, &dom, sw, u.data()));
  // Ghosts against brute force.
  std::vector<PetscInt64> want, got(halo.gid, halo.gid + halo.n);
  for (PetscInt i = 0; i < N; i++)
    if (DomainOwner(&dom, &X[3 * i]) != rank && HaloBoxDistance2(dom.box_lo, dom.box_hi, &X[3 * i]) <= halo.width * halo.width) want.push_back(i);
  std::sort(got.begin(), got.end());
  if (got != want) bad_halo++;
  for (PetscInt g = 0; g < halo.n; g++) // the ghost's state is the owner's
    for (PetscInt d = 0; d < 3; d++)
      if (halo.state[STATE_DOF * g + d] != X[3 * halo.gid[g] + d]) bad_halo++;

  // Neighbours against brute force.
  CellList        cl;
  const PetscInt  layers = (PetscInt)std::ceil(halo.width / PetscMin(dom.cell[0], PetscMin(dom.cell[1], dom.cell[2]))) + 1;
  std::vector<PetscInt64> gown(mine.begin(), mine.end());
  PetscCall(CellListCreate(&dom, layers, split, &cl));
  PetscCall(CellListBuild(&cl, &dom, n, u.data(), gown.data(), halo.n, halo.state, halo.gid, STATE_DOF));
  for (PetscInt c = 0; c < cl.ncell; c++)
    for (PetscInt s = cl.start[c]; s < cl.start[c + 1]; s++) {
      if (cl.order[s] >= n) continue;
      const PetscInt64        gi = cl.gs[s];
      std::vector<PetscInt64> a, b;
      CellListForNeighbours(&cl, s, c, radius * radius, [&](PetscInt t, const PetscReal *, PetscReal) { a.push_back(cl.gs[t]); });
      for (PetscInt j = 0; j < N; j++) {
        PetscReal r2 = 0;
        for (PetscInt d = 0; d < 3; d++) r2 += (X[3 * gi + d] - X[3 * j + d]) * (X[3 * gi + d] - X[3 * j + d]);
        if (j != gi && r2 < radius * radius) b.push_back(j);
      }
      npairs += (PetscInt)b.size();
      std::sort(a.begin(), a.end());
      if (a != b) bad_nb++;
    }
  PetscInt loc[4] = {bad_halo, bad_nb, halo.n, npairs}, glob[4];
  PetscCall(MPIU_Allreduce(loc, glob, 4, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  nghost_total = glob[2];
  PetscCall(DomainView(&dom, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "halo width %g: %" PetscInt_FMT " ghosts in all, ranks whose ghost set differs from brute force: %" PetscInt_FMT "  %s\n", (double)halo.width, nghost_total, glob[0], glob[0] ? "FAIL" : "ok"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "neighbours within %g: %" PetscInt_FMT " pairs, particles whose list differs from brute force: %" PetscInt_FMT "  %s\n", (double)radius, glob[3], glob[1], glob[1] ? "FAIL" : "ok"));
  PetscCall(CellListDestroy(&cl));
  PetscCall(HaloDestroy(&halo));
  PetscCall(DMDestroy(&sw));
  PetscCall(DomainDestroy(&dom));
  PetscCall(PetscFinalize());
  return glob[0] || glob[1] ? 1 : 0;
}
