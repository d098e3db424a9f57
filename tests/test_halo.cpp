// Halo and neighbour search against brute force on random particles, on any number of ranks,
// any -da_processors_* layout and any -sph_periodic directions:
//  - each rank's ghosts are exactly the other ranks' particles, and the periodic images of all
//    particles, within the halo width of its box, at the right positions;
//  - each owned particle's neighbours from the cell list (owned + ghosts) are exactly those
//    within the kernel support among all particles (nearest periodic image).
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
  PetscCall(DomainSetFromOptions(PETSC_COMM_WORLD, 3, &dom));
  PetscCall(DomainCreate(PETSC_COMM_WORLD, lo, hi, radius, &dom));
  DM sw;
  PetscCall(ParticlesCreate(PETSC_COMM_WORLD, 3, FIELD_FOR_ALL, &sw));
  const StateLayout lay = StateLayoutOf(3);
  std::vector<PetscInt> mine;
  for (PetscInt i = 0; i < N; i++)
    if (DomainOwner(&dom, &X[3 * i]) == rank) mine.push_back(i);
  const PetscInt n = (PetscInt)mine.size();
  PetscCall(DMSwarmSetLocalSizes(sw, n, 16));
  ParticleFields f;
  PetscCall(ParticlesGetFields(sw, &f));
  std::vector<PetscReal>  u(lay.dof * (n + 1)), f_m(n + 1);
  std::vector<PetscInt>   f_kind(n + 1);
  std::vector<PetscInt64> f_gid(n + 1);
  for (PetscInt k = 0; k < n; k++) {
    for (PetscInt d = 0; d < 3; d++) u[lay.dof * k + d] = f.u[lay.dof * k + d] = X[3 * mine[k] + d];
    f.m[k] = f_m[k] = 1;
    f.kind[k] = f_kind[k] = KIND_FLUID;
    f.gid[k] = f_gid[k] = mine[k];
  }
  PetscCall(ParticlesRestoreFields(sw, &f));

  Halo halo;
  PetscCall(HaloCreate(&halo, lay, radius + skin, radius + skin));
  PetscCall(HaloBuild(&halo, &dom, PETSC_COMM_WORLD, n, u.data(), f_m.data(), f_kind.data(), f_kind.data(), f_gid.data(), NULL));
  // Ghosts against brute force: every (particle, shift by whole periods) image within the
  // width of the box, but the rank's own particles unshifted.
  const PetscInt nshift[3] = {dom.periodic[0] ? 3 : 1, dom.periodic[1] ? 3 : 1, dom.periodic[2] ? 3 : 1};
  std::vector<std::vector<PetscReal>> want, got;
  for (PetscInt i = 0; i < N; i++)
    for (PetscInt a = 0; a < nshift[0]; a++)
      for (PetscInt b = 0; b < nshift[1]; b++)
        for (PetscInt c = 0; c < nshift[2]; c++) {
          const PetscInt s[3] = {nshift[0] == 3 ? a - 1 : 0, nshift[1] == 3 ? b - 1 : 0, nshift[2] == 3 ? c - 1 : 0};
          PetscReal      y[3];
          for (PetscInt d = 0; d < 3; d++) y[d] = X[3 * i + d] + s[d] * (hi[d] - lo[d]);
          const PetscBool own = (PetscBool)(DomainOwner(&dom, &X[3 * i]) == rank && !s[0] && !s[1] && !s[2]);
          if (!own && HaloBoxDistance2(dom.box_lo, dom.box_hi, y) <= halo.width * halo.width) want.push_back({(PetscReal)i, y[0], y[1], y[2]});
        }
  for (PetscInt g = 0; g < halo.n; g++) got.push_back({(PetscReal)halo.gid[g], halo.state[lay.dof * g], halo.state[lay.dof * g + 1], halo.state[lay.dof * g + 2]});
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  if (got != want) bad_halo++; // ids and positions, the images' shifts included
  PetscInt nimage = halo.nimage;

  // Neighbours against brute force.
  CellList        cl;
  const PetscInt  layers = (PetscInt)std::ceil(halo.width / PetscMin(dom.cell[0], PetscMin(dom.cell[1], dom.cell[2]))) + 1;
  std::vector<PetscInt64> gown(mine.begin(), mine.end());
  PetscCall(CellListCreate(&dom, layers, split, &cl));
  PetscCall(CellListBuild(&cl, &dom, 3, lay.dof, n, u.data(), gown.data(), halo.n, halo.state, halo.gid));
  const PetscInt         cap = CellListMaxCandidates(&cl);
  std::vector<NeighbourIndex> nb(cap);
  std::vector<PetscReal> dx(cap), dy(cap), dz(cap), r2(cap);
  for (PetscInt c = 0; c < cl.ncell; c++)
    for (PetscInt s = cl.start[c]; s < cl.start[c + 1]; s++) {
      if (cl.order[s] >= n) continue;
      const auto              gid = [&](PetscInt t) { return cl.order[t] < n ? gown[cl.order[t]] : halo.gid[cl.order[t] - n]; };
      const PetscInt64        gi  = gid(s);
      std::vector<PetscInt64> a, b;
      const PetscInt          m = CellListNeighbours(&cl, s, c, radius * radius, nb.data(), dx.data(), dy.data(), dz.data(), r2.data());
      for (PetscInt q = 0; q < m; q++) {
        const PetscInt t = nb[q];
        PetscReal      xs_[3], xt[3];
        CellListPosition(&cl, s, xs_);
        CellListPosition(&cl, t, xt);
        const PetscReal e[3] = {xs_[0] - xt[0], xs_[1] - xt[1], xs_[2] - xt[2]};
        if (e[0] != dx[q] || e[1] != dy[q] || e[2] != dz[q] || e[0] * e[0] + e[1] * e[1] + e[2] * e[2] != r2[q]) bad_nb++; // the offsets it returns
        a.push_back(gid(t));
      }
      for (PetscInt j = 0; j < N; j++) {
        PetscReal r2 = 0;
        for (PetscInt d = 0; d < 3; d++) {
          PetscReal e = X[3 * gi + d] - X[3 * j + d];
          if (dom.periodic[d]) e -= (hi[d] - lo[d]) * std::round(e / (hi[d] - lo[d])); // nearest image
          r2 += e * e;
        }
        if (j != gi && r2 < radius * radius) b.push_back(j);
      }
      npairs += (PetscInt)b.size();
      std::sort(a.begin(), a.end());
      if (a != b) bad_nb++;
    }
  PetscInt loc[5] = {bad_halo, bad_nb, halo.n, npairs, nimage}, glob[5];
  PetscCall(MPIU_Allreduce(loc, glob, 5, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  nghost_total = glob[2];
  PetscCall(DomainView(&dom, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "halo width %g: %" PetscInt_FMT " ghosts in all (%" PetscInt_FMT " periodic images), ranks whose ghost set differs from brute force: %" PetscInt_FMT "  %s\n", (double)halo.width, nghost_total, glob[4], glob[0], glob[0] ? "FAIL" : "ok"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "neighbours within %g: %" PetscInt_FMT " pairs, particles whose list differs from brute force: %" PetscInt_FMT "  %s\n", (double)radius, glob[3], glob[1], glob[1] ? "FAIL" : "ok"));
  PetscCall(CellListDestroy(&cl));
  PetscCall(HaloDestroy(&halo));
  PetscCall(DMDestroy(&sw));
  PetscCall(DomainDestroy(&dom));
  PetscCall(PetscFinalize());
  return glob[0] || glob[1] ? 1 : 0;
}
