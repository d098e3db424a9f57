#include "sph/halo.h"
#include "sph/log.h"
#include <algorithm>
#include <vector>

PetscErrorCode HaloCreate(Halo *halo, const StateLayout &lay, PetscReal width, PetscReal near)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(halo, sizeof(*halo)));
  halo->lay   = lay;
  halo->width = width;
  halo->near  = near;
  PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)lay.dof, MPIU_REAL, &halo->unit));
  PetscCallMPI(MPI_Type_commit(&halo->unit));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode HaloDestroy(Halo *halo)
{
  PetscFunctionBeginUser;
  PetscCall(PetscSFDestroy(&halo->sf));
  if (halo->unit != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&halo->unit));
  PetscCall(PetscFree5(halo->state, halo->m, halo->kind, halo->group, halo->gid));
  PetscCall(PetscFree2(halo->image, halo->shift));
  PetscCall(PetscFree(halo->nodes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Shift codes: sum over d of (s_d + 1) 3^d for a shift of s_d periods along d; NO_SHIFT is none.
#define NO_SHIFT 13
static void ShiftOf(const Domain *dom, PetscInt code, PetscReal shift[3])
{
  for (PetscInt d = 0; d < 3; d++, code /= 3) shift[d] = (code % 3 - 1) * (dom->hi[d] - dom->lo[d]);
}

// The ghosts that are periodic images get their shift added after each broadcast.
static void HaloShiftImages(Halo *halo)
{
  for (PetscInt k = 0; k < halo->nimage; k++)
    for (PetscInt d = 0; d < 3; d++) {
      const PetscInt c = StateAxis(halo->lay.dim, d); // none for y in 2D, which has no period
      if (c >= 0) halo->state[halo->lay.dof * halo->image[k] + c] += halo->shift[3 * k + d];
    }
}

// Box of the process at coordinates p (one along each direction).
static void ProcBox(const Domain *dom, const PetscInt p[3], PetscReal lo[3], PetscReal hi[3])
{
  for (PetscInt d = 0; d < 3; d++) {
    lo[d] = dom->lo[d] + dom->start[d][p[d]] * dom->cell[d];
    hi[d] = p[d] + 1 == dom->P[d] ? dom->hi[d] : dom->lo[d] + dom->start[d][p[d] + 1] * dom->cell[d];
  }
}

// One (destination rank, owned particle, shift code) of the send list.
typedef struct {
  PetscMPIInt rank;
  PetscInt    i, code;
} HaloSend;

// Every (destination rank, owned particle, shift) with the particle's image within `near` of
// the destination's box, or of its ghost-node box for a particle on the fluid side, ordered by
// destination; only processes whose cells the width reaches are tried, and only the images
// across a periodic seam the particle is within the width of.
static void HaloFindSends(const Halo *halo, const Domain *dom, PetscMPIInt rank, PetscInt nown, const PetscReal u[], const PetscInt kind[], std::vector<HaloSend> &sends)
{
  const PetscReal w2 = halo->near * halo->near;
  sends.clear();
  for (PetscInt i = 0; i < nown; i++) {
    PetscReal        x0[3];
    StateVecGet(halo->lay.dim, &u[halo->lay.dof * i], x0);
    PetscInt         smin[3], smax[3], s[3];
    for (PetscInt d = 0; d < 3; d++) {
      smin[d] = dom->periodic[d] && dom->hi[d] - x0[d] < halo->width ? -1 : 0; // image one period down
      smax[d] = dom->periodic[d] && x0[d] - dom->lo[d] < halo->width ? 1 : 0;  // one period up
    }
    for (s[2] = smin[2]; s[2] <= smax[2]; s[2]++)
      for (s[1] = smin[1]; s[1] <= smax[1]; s[1]++)
        for (s[0] = smin[0]; s[0] <= smax[0]; s[0]++) {
          const PetscInt code = (s[0] + 1) + 3 * (s[1] + 1) + 9 * (s[2] + 1);
          PetscReal      x[3], shift[3];
          PetscInt       plo[3], phi[3], p[3];
          ShiftOf(dom, code, shift);
          for (PetscInt d = 0; d < 3; d++) {
            x[d]   = x0[d] + shift[d];
            plo[d] = dom->proc_of[d][DomainCellIndex(dom, d, x[d] - halo->width)];
            phi[d] = dom->proc_of[d][DomainCellIndex(dom, d, x[d] + halo->width)];
          }
          for (p[2] = plo[2]; p[2] <= phi[2]; p[2]++)
            for (p[1] = plo[1]; p[1] <= phi[1]; p[1]++)
              for (p[0] = plo[0]; p[0] <= phi[0]; p[0]++) {
                const PetscMPIInt q = (PetscMPIInt)(p[0] + dom->P[0] * (p[1] + dom->P[1] * p[2]));
                PetscReal         lo[3], hi[3];
                if (q == rank && code == NO_SHIFT) continue;
                ProcBox(dom, p, lo, hi);
                const PetscReal *nq = &halo->nodes[6 * q];
                if (HaloBoxDistance2(lo, hi, x) <= w2 || (KindFluidSide(kind[i]) && nq[0] <= nq[3] && HaloBoxDistance2(nq, nq + 3, x) <= w2)) sends.push_back({q, i, code});
              }
        }
  }
  std::stable_sort(sends.begin(), sends.end(), [](const HaloSend &a, const HaloSend &b) { return a.rank < b.rank; });
}

// Tells each destination how many particles it gets and where they start in the send list;
// returns, per source (of nfrom), its rank and (count, offset) in fromdata, and the ghost count.
static PetscErrorCode HaloExchangeCounts(MPI_Comm comm, const std::vector<HaloSend> &sends, PetscMPIInt *nfrom, PetscMPIInt **fromranks, PetscInt **fromdata, PetscInt *nghost)
{
  std::vector<PetscMPIInt> toranks;
  std::vector<PetscInt>    todata; // (count, offset) per destination
  PetscMPIInt              nto = 0;

  PetscFunctionBeginUser;
  for (size_t k = 0; k < sends.size(); k++) {
    if (k == 0 || sends[k].rank != sends[k - 1].rank) {
      toranks.push_back(sends[k].rank);
      todata.push_back(0);
      todata.push_back((PetscInt)k);
      nto++;
    }
    todata[2 * (nto - 1)]++;
  }
  PetscCall(PetscCommBuildTwoSided(comm, 2, MPIU_INT, nto, toranks.data(), todata.data(), nfrom, fromranks, fromdata));
  *nghost = 0;
  for (PetscMPIInt s = 0; s < *nfrom; s++) *nghost += (*fromdata)[2 * s];
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Ghost slots ordered by source rank. A first SF, whose roots are the send-list entries, tells
// each ghost slot which owned particle of its source it holds and its shift; from that, the
// images among the ghosts and the SF used in every RHS (roots: owned particles).
static PetscErrorCode HaloBuildSF(Halo *halo, MPI_Comm comm, const Domain *dom, PetscInt nown, const std::vector<HaloSend> &sends, PetscMPIInt nfrom, const PetscMPIInt fromranks[], const PetscInt fromdata[], PetscInt nghost)
{
  std::vector<PetscInt> src(nfrom);
  PetscSFNode          *remote0, *remote;
  PetscInt             *sendidx, *rootidx; // (index, shift code) pairs
  PetscSF               sf0;

  PetscFunctionBeginUser;
  for (PetscMPIInt s = 0; s < nfrom; s++) src[s] = s;
  std::sort(src.begin(), src.end(), [&](PetscInt a, PetscInt b) { return fromranks[a] < fromranks[b]; });
  PetscCall(PetscMalloc1(nghost, &remote0));
  PetscCall(PetscMalloc1(nghost, &remote));
  PetscCall(PetscMalloc2(2 * (PetscInt)sends.size(), &sendidx, 2 * nghost, &rootidx));
  for (PetscInt s = 0, g = 0; s < nfrom; s++) {
    const PetscInt k = src[s];
    for (PetscInt j = 0; j < fromdata[2 * k]; j++, g++) {
      remote0[g].rank  = fromranks[k];
      remote0[g].index = fromdata[2 * k + 1] + j;
    }
  }
  for (size_t k = 0; k < sends.size(); k++) {
    sendidx[2 * k]     = sends[k].i;
    sendidx[2 * k + 1] = sends[k].code;
  }
  PetscCall(PetscSFCreate(comm, &sf0));
  PetscCall(PetscSFSetGraph(sf0, (PetscInt)sends.size(), nghost, NULL, PETSC_COPY_VALUES, remote0, PETSC_COPY_VALUES));
  PetscCall(PetscSFBcastBegin(sf0, MPIU_2INT, sendidx, rootidx, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sf0, MPIU_2INT, sendidx, rootidx, MPI_REPLACE));
  PetscCall(PetscSFDestroy(&sf0));

  PetscInt nimage = 0;
  for (PetscInt g = 0; g < nghost; g++) nimage += rootidx[2 * g + 1] != NO_SHIFT;
  PetscInt cap = halo->image_cap;
  if (StateGrow(nimage, &cap)) {
    PetscCall(PetscFree2(halo->image, halo->shift));
    halo->image_cap = cap;
    PetscCall(PetscMalloc2(halo->image_cap, &halo->image, 3 * halo->image_cap, &halo->shift));
  }
  halo->nimage = 0;
  for (PetscInt g = 0; g < nghost; g++)
    if (rootidx[2 * g + 1] != NO_SHIFT) {
      halo->image[halo->nimage] = g;
      ShiftOf(dom, rootidx[2 * g + 1], &halo->shift[3 * halo->nimage++]);
    }
  for (PetscInt g = 0; g < nghost; g++) {
    remote[g].rank  = remote0[g].rank;
    remote[g].index = rootidx[2 * g];
  }
  PetscCall(PetscFree(remote0));
  PetscCall(PetscFree2(sendidx, rootidx));
  PetscCall(PetscSFDestroy(&halo->sf));
  PetscCall(PetscSFCreate(comm, &halo->sf));
  PetscCall(PetscSFSetGraph(halo->sf, nown, nghost, NULL, PETSC_COPY_VALUES, remote, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(halo->sf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The ghosts' state, mass, kind, group and id from their owners.
static PetscErrorCode HaloFill(Halo *halo, PetscInt nghost, const PetscReal u[], const PetscReal m[], const PetscInt kind[], const PetscInt group[], const PetscInt64 gid[])
{
  PetscFunctionBeginUser;
  PetscInt cap = halo->cap;
  if (StateGrow(nghost, &cap)) {
    PetscCall(PetscFree5(halo->state, halo->m, halo->kind, halo->group, halo->gid));
    halo->cap = cap;
    PetscCall(PetscMalloc5(halo->lay.dof * halo->cap, &halo->state, halo->cap, &halo->m, halo->cap, &halo->kind, halo->cap, &halo->group, halo->cap, &halo->gid));
  }
  halo->n = nghost;
  PetscCall(PetscSFBcastBegin(halo->sf, MPIU_REAL, m, halo->m, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(halo->sf, MPIU_INT, kind, halo->kind, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(halo->sf, MPIU_INT, group, halo->group, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(halo->sf, MPIU_INT64, gid, halo->gid, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(halo->sf, halo->unit, u, halo->state, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, MPIU_REAL, m, halo->m, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, MPIU_INT, kind, halo->kind, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, MPIU_INT, group, halo->group, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, MPIU_INT64, gid, halo->gid, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo->sf, halo->unit, u, halo->state, MPI_REPLACE));
  HaloShiftImages(halo);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode HaloBuild(Halo *halo, const Domain *dom, MPI_Comm comm, PetscInt nown, const PetscReal u[], const PetscReal m[], const PetscInt kind[], const PetscInt group[], const PetscInt64 gid[], const PetscReal nodes[6])
{
  PetscMPIInt           rank, size, nfrom, *fromranks;
  PetscInt             *fromdata, nghost = 0;
  std::vector<HaloSend> sends;
  const PetscReal       none[6] = {0, 0, 0, -1, -1, -1};

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_HaloBuild, 0, 0, 0, 0));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  if (size != halo->nrank) {
    PetscCall(PetscFree(halo->nodes));
    PetscCall(PetscMalloc1(6 * size, &halo->nodes));
    halo->nrank = size;
  }
  PetscCallMPI(MPI_Allgather(nodes ? nodes : none, 6, MPIU_REAL, halo->nodes, 6, MPIU_REAL, comm));
  HaloFindSends(halo, dom, rank, nown, u, kind, sends);
  PetscCall(HaloExchangeCounts(comm, sends, &nfrom, &fromranks, &fromdata, &nghost));
  PetscCall(HaloBuildSF(halo, comm, dom, nown, sends, nfrom, fromranks, fromdata, nghost));
  PetscCall(PetscFree(fromranks));
  PetscCall(PetscFree(fromdata));
  PetscCall(HaloFill(halo, nghost, u, m, kind, group, gid));
  PetscCall(PetscLogEventEnd(SPH_HaloBuild, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode HaloUpdateBegin(Halo *halo, const PetscReal u[])
{
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Halo, 0, 0, 0, 0));
  PetscCall(PetscSFBcastBegin(halo->sf, halo->unit, u, halo->state, MPI_REPLACE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode HaloUpdateEnd(Halo *halo, const PetscReal u[])
{
  PetscFunctionBeginUser;
  PetscCall(PetscSFBcastEnd(halo->sf, halo->unit, u, halo->state, MPI_REPLACE));
  HaloShiftImages(halo);
  PetscCall(PetscLogEventEnd(SPH_Halo, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}
