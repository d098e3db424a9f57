#pragma once
// Sums that do not depend on the rank count: every rank's records gathered on rank 0 and
// ordered there by their first two entries (what they sum into, then the particle's global id).
#include <petscsys.h>
#include <vector>
#include "sph/compat.h"

// The gather's buffers, kept between calls: no allocation once they are large enough.
typedef struct {
  std::vector<PetscMPIInt> counts, displs;
  std::vector<PetscReal>   raw;
  std::vector<size_t>      idx;
  std::vector<PetscReal>   all; // rank 0: the records of every rank in order; elsewhere empty
} OrderedGather;

// Records of nr reals each, mine from this rank, into g->all on rank 0.
PetscErrorCode OrderedGatherRun(MPI_Comm comm, const std::vector<PetscReal> &mine, PetscInt nr, OrderedGather *g);
