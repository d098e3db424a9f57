// Ordered gathers of records on rank 0 (gather.h).
#include "sph/gather.h"
#include <algorithm>

PetscErrorCode OrderedGatherRun(MPI_Comm comm, const std::vector<PetscReal> &mine, PetscInt nr, OrderedGather *g)
{
  PetscMPIInt size, rank, n = (PetscMPIInt)mine.size();

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  g->counts.resize(size);
  g->displs.assign(size + 1, 0);
  PetscCallMPI(MPI_Gather(&n, 1, MPI_INT, g->counts.data(), 1, MPI_INT, 0, comm));
  for (PetscMPIInt r = 0; r < size; r++) g->displs[r + 1] = g->displs[r] + (rank ? 0 : g->counts[r]);
  g->raw.resize(g->displs[size]);
  PetscCallMPI(MPI_Gatherv(mine.data(), n, MPIU_REAL, g->raw.data(), g->counts.data(), g->displs.data(), MPIU_REAL, 0, comm));
  const std::vector<PetscReal> &raw  = g->raw;
  const size_t                  nrec = raw.size() / nr;
  g->idx.resize(nrec);
  for (size_t q = 0; q < nrec; q++) g->idx[q] = q;
  std::sort(g->idx.begin(), g->idx.end(), [&](size_t a, size_t b) { return raw[a * nr] != raw[b * nr] ? raw[a * nr] < raw[b * nr] : raw[a * nr + 1] < raw[b * nr + 1]; });
  g->all.resize(raw.size());
  for (size_t q = 0; q < nrec; q++)
    for (PetscInt c = 0; c < nr; c++) g->all[q * nr + c] = raw[g->idx[q] * nr + c];
  PetscFunctionReturn(PETSC_SUCCESS);
}
