#include "sph/output.h"
#include "sph/errors.h"
#include "sph/log.h"
#include <petscviewerhdf5.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#if defined(PETSC_USE_COMPLEX)
  #error "output.cpp writes real Vecs: a complex build would add a trailing dimension to every dataset"
#endif

// Each field becomes dataset /<name> of shape (N, bs), or (N) for bs = 1, as VecView writes and
// VecLoad reads it; the state field becomes three, its parts (StateParts).

// A dataset: bs values per particle (a file row) from offset on in the records of `stride`
// values of swarm field `field`. vdim: 0, or the dimension of a vector the field holds in vdim
// components (2D: x, z) and the file in bs = 3 (y = 0).
typedef struct {
  const char *name, *field;
  PetscInt    bs, offset, stride, vdim;
  int         flags;
} Dataset;

// The field component that file component b holds (-1: none, y of a 2D vector).
static inline PetscInt DatasetComponent(const Dataset &ds, PetscInt b) { return ds.vdim ? StateAxis(ds.vdim, b) : b; }

// The field's value that file component b of row r holds (0 for y of a 2D vector).
template <class T>
static inline T DatasetValue(const Dataset &ds, const T *v, PetscInt64 r, PetscInt b)
{
  const PetscInt c = DatasetComponent(ds, b);
  return c < 0 ? (T)0 : v[ds.stride * r + ds.offset + c];
}

// Calls visit(Dataset, k) for each dataset of the fields marked `where` of a swarm of layout
// lay, the state's parts first (k: the field's index in ParticleFieldList, -1 for a state
// part); returns the first error.
template <class Visit>
static PetscErrorCode ForEachDataset(int where, const StateLayout &lay, Visit visit)
{
  for (const StatePart &sp : StateParts)
    if (sp.flags & where)
      if (PetscErrorCode e = visit(Dataset{sp.name, FIELD_NAME_u, StatePartFileBs(sp), StatePartOffset(sp, lay), lay.dof, sp.part == STATE_PART_RHO ? 0 : lay.dim, sp.flags}, (PetscInt)-1)) return e;
  for (PetscInt k = 0; k < SPH_FIELD_COUNT; k++) {
    const ParticleFieldInfo *fi = &ParticleFieldList[k];
    const PetscInt           bs = FieldBs(fi->bs, lay);
    const bool               vector = fi->bs == FIELD_BS_VECTOR;
    if (fi->flags & where)
      if (PetscErrorCode e = visit(Dataset{fi->name, fi->field, vector ? 3 : bs, 0, bs, vector ? lay.dim : 0, fi->flags}, k)) return e;
  }
  return PETSC_SUCCESS;
}

// Rows r0 .. r0 + rows of dataset ds (of HDF5 memory type mtype) into out as doubles; with eos,
// the pressure of the density there (bs 1).
static void PackRows(const void *data, hid_t mtype, const Dataset &ds, PetscInt64 r0, PetscInt64 rows, const Physics *eos, double *out)
{
  const PetscInt bs   = ds.bs;
  const auto     pack = [&](const auto *v) {
#pragma omp parallel for schedule(static)
    for (PetscInt64 r = 0; r < rows; r++)
      for (PetscInt b = 0; b < bs; b++) out[r * bs + b] = (double)DatasetValue(ds, v, r0 + r, b);
  };
  if (eos) {
    const PetscReal *rho = (const PetscReal *)data;
#pragma omp parallel for schedule(static)
    for (PetscInt64 r = 0; r < rows; r++) out[r] = PhysicsPressure(eos, DatasetValue(ds, rho, r0 + r, 0));
  } else if (H5Tequal(mtype, H5T_NATIVE_DOUBLE) > 0) pack((const double *)data);
  else if (H5Tequal(mtype, H5T_NATIVE_INT) > 0) pack((const int *)data);
  else pack((const long long *)data);
}

// Writes the n local records of dataset ds (of memory type mtype at data; with eos, the pressure
// of the density there) as this rank's rows, in rank order, of the new dataset /name of the
// viewer's file: doubles (integers exact below 2^53), stored contiguous.
// Written in blocks of WRITE_BLOCK rows packed by PackRows, so that the buffers stay that small.
// Not VecView: it makes each dataset a single chunk of the whole array, which HDF5 copies into a
// buffer of its own while it writes (at 1e6 particles 52 bytes per particle at the memory's peak).
static PetscErrorCode WriteDataset(MPI_Comm comm, PetscViewer viewer, const Dataset &ds, PetscInt n, hid_t mtype, const void *data, const Physics *eos)
{
  const char    *name = ds.name;
  const PetscInt bs   = ds.bs;
  enum { WRITE_BLOCK = 1 << 16 };
  hid_t      file;
  PetscInt64 nl = n, off = 0, N = 0, nmax = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5GetFileId(viewer, &file));
  PetscCallMPI(MPI_Exscan(&nl, &off, 1, MPIU_INT64, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&nl, &N, 1, MPIU_INT64, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&nl, &nmax, 1, MPIU_INT64, MPI_MAX, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) off = 0; // MPI_Exscan leaves rank 0's result undefined
  const int     dim      = bs > 1 ? 2 : 1;
  const hsize_t dims[2]  = {(hsize_t)N, (hsize_t)bs}, mdims[2] = {(hsize_t)WRITE_BLOCK, (hsize_t)bs};
  const hid_t   fspace   = H5Screate_simple(dim, dims, NULL);
  const hid_t   mspace   = H5Screate_simple(2, mdims, NULL);
  const hid_t   dset     = fspace < 0 ? -1 : H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t   xfer     = H5Pcreate(H5P_DATASET_XFER);
  std::vector<double> buf((size_t)WRITE_BLOCK * bs);
  herr_t        err      = fspace < 0 || mspace < 0 || dset < 0 || xfer < 0 ? -1 : 0;
  if (!err) err = H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  // Each block's rows are packed into doubles here: HDF5's own gather of a strided selection and
  // its integer conversion took most of a snapshot's time. Every rank takes part in each block's
  // collective write, with no rows once its own are out.
  for (PetscInt64 r0 = 0; !err && N > 0 && r0 < nmax; r0 += WRITE_BLOCK) { // an empty dataset has no storage to write to
    const PetscInt64 rows     = PetscMax(PetscMin((PetscInt64)n - r0, (PetscInt64)WRITE_BLOCK), 0);
    const hsize_t    start[2] = {(hsize_t)(off + r0), 0}, zero[2] = {0, 0}, count[2] = {(hsize_t)rows, (hsize_t)bs};
    PackRows(data, mtype, ds, r0, rows, eos, buf.data());
    err = rows > 0 ? H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, NULL, count, NULL) : H5Sselect_none(fspace);
    if (!err) err = rows > 0 ? H5Sselect_hyperslab(mspace, H5S_SELECT_SET, zero, NULL, count, NULL) : H5Sselect_none(mspace);
    if (!err) err = H5Dwrite(dset, H5T_NATIVE_DOUBLE, mspace, fspace, xfer, buf.data());
  }
  if (xfer >= 0) H5Pclose(xfer);
  if (dset >= 0) H5Dclose(dset);
  if (mspace >= 0) H5Sclose(mspace);
  if (fspace >= 0) H5Sclose(fspace);
  PetscCheck(err >= 0, PETSC_COMM_SELF, SPH_ERR_RUN, "HDF5 could not write dataset %s (%lld particles)", name, (long long)N);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0 only: creates dir and its parents and checks a file can be made in it.
// Returns 0 or an errno value.
static int MakeWritableDir(const char *dir)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return ec.value();
  const std::string probe = std::string(dir) + "/.sph_write_probe";
  std::FILE        *fp    = std::fopen(probe.c_str(), "w");
  if (!fp) return errno;
  if (std::fclose(fp) || std::remove(probe.c_str())) return errno;
  return 0;
}

PetscErrorCode OutputSetFromOptions(MPI_Comm comm, Output *out)
{
  PetscMPIInt rank;
  int         err = 0;

  PetscFunctionBeginUser;
  *out = Output{}; // count 0 and next 0: the first snapshot is at t = 0
  PetscCall(PetscStrncpy(out->dir, "output", sizeof(out->dir)));
  out->interval = 0.01;
  PetscOptionsBegin(comm, NULL, "Output options", NULL);
  PetscCall(PetscOptionsString("-sph_output_dir", "Folder for the snapshots and particles.xdmf, created with its parents (default output)", "OutputSetFromOptions", out->dir, out->dir, sizeof(out->dir), NULL));
  PetscCall(PetscOptionsReal("-sph_output_interval", "Time between snapshots [s] (0: first and last only; < 0: none; default 0.01)", "OutputSetFromOptions", out->interval, &out->interval, NULL));
  PetscOptionsEnd();
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) err = MakeWritableDir(out->dir);
  // Every rank must fail, not only rank 0, or the others would hang in the first collective.
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
  PetscCheck(!err, comm, SPH_ERR_INPUT, "cannot write output folder %s: %s", out->dir, std::strerror(err));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Writes the datasets of the fields marked `where` (FIELD_SNAPSHOT, FIELD_CHECKPOINT) of the
// local particles into the open file, the pressure by ph's EOS.
static PetscErrorCode OutputWriteFields(DM sw, const Physics *ph, PetscViewer viewer, int where)
{
  MPI_Comm    comm;
  PetscInt    n;
  StateLayout lay;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCall(DMSwarmGetLocalSize(sw, &n));
  PetscCall(ParticlesLayout(sw, &lay));
  PetscCall(ForEachDataset(where, lay, [&](const Dataset &ds, PetscInt k) -> PetscErrorCode {
    PetscInt      bs;
    PetscDataType type;
    void         *data;
    PetscBool     used = PETSC_TRUE;

    PetscFunctionBeginUser;
    if (k >= 0) PetscCall(ParticlesHasField(sw, k, &used));
    if (!used) PetscFunctionReturn(PETSC_SUCCESS);
    PetscCall(DMSwarmGetField(sw, ds.field, &bs, &type, &data));
    PetscCheck(bs == ds.stride, PETSC_COMM_SELF, PETSC_ERR_PLIB, "field %s has block size %" PetscInt_FMT ", output expects %" PetscInt_FMT, ds.field, bs, ds.stride);
    static_assert(sizeof(PetscInt) == sizeof(int) && sizeof(PetscInt64) == sizeof(long long), "the HDF5 memory types below");
    PetscCheck(type == PETSC_REAL || type == PETSC_INT || type == PETSC_INT64, PETSC_COMM_SELF, PETSC_ERR_SUP, "field %s has a type output cannot write", ds.field);
    const hid_t mtype = type == PETSC_REAL ? H5T_NATIVE_DOUBLE : (type == PETSC_INT ? H5T_NATIVE_INT : H5T_NATIVE_LLONG);
    PetscCall(WriteDataset(comm, viewer, ds, n, mtype, data, ds.flags & FIELD_EOS ? ph : NULL));
    PetscCall(DMSwarmRestoreField(sw, ds.field, &bs, &type, &data));
    PetscFunctionReturn(PETSC_SUCCESS);
  }));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Rank 0 only: writes the XDMF index of the first nsnap snapshots to a temporary file and
// renames it over the old one, so a crash never leaves a half-written index. Returns 0 or an
// errno value. The Polyvertex topology has no connectivity array: XDMF 2 readers number the
// vertices themselves, so the files need not store one.
static int WriteXdmf(const Output *out, const StateLayout &lay, PetscInt nsnap)
{
  const std::string path = std::string(out->dir) + "/particles.xdmf";
  const std::string tmp  = path + ".tmp";
  std::FILE        *fp   = std::fopen(tmp.c_str(), "w");

  if (!fp) return errno;
  std::fprintf(fp, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n  <Domain>\n");
  std::fprintf(fp, "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (PetscInt s = 0; s < nsnap; s++) {
    const long long N = (long long)out->npoints[s];
    char            file[48];

    std::snprintf(file, sizeof(file), "particles_%06lld.h5", (long long)s);
    std::fprintf(fp, "      <Grid Name=\"particles\" GridType=\"Uniform\">\n");
    std::fprintf(fp, "        <Time Value=\"%.16g\"/>\n", (double)out->times[s]);
    std::fprintf(fp, "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lld\" NodesPerElement=\"1\"/>\n", N);
    std::fprintf(fp, "        <Geometry GeometryType=\"XYZ\">\n");
    std::fprintf(fp, "          <DataItem Dimensions=\"%lld 3\" NumberType=\"Float\" Precision=\"%d\" Format=\"HDF\">%s:/%s</DataItem>\n", N, (int)sizeof(PetscScalar), file, FIELD_NAME_x);
    std::fprintf(fp, "        </Geometry>\n");
    const auto attribute = [&](const char *name, PetscInt bs) {
      const bool vector = bs == 3;
      char       dims[48];
      if (vector) std::snprintf(dims, sizeof(dims), "%lld 3", N);
      else std::snprintf(dims, sizeof(dims), "%lld", N);
      std::fprintf(fp, "        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", name, vector ? "Vector" : "Scalar");
      std::fprintf(fp, "          <DataItem Dimensions=\"%s\" NumberType=\"Float\" Precision=\"%d\" Format=\"HDF\">%s:/%s</DataItem>\n", dims, (int)sizeof(PetscScalar), file, name);
      std::fprintf(fp, "        </Attribute>\n");
    };
    (void)ForEachDataset(FIELD_SNAPSHOT, lay, [&](const Dataset &ds, PetscInt) { // cannot fail
      attribute(ds.name, ds.bs);
      return PETSC_SUCCESS;
    });
    std::fprintf(fp, "      </Grid>\n");
  }
  std::fprintf(fp, "    </Grid>\n  </Domain>\n</Xdmf>\n");
  // fclose flushes, so it reports write errors (a full disk) that fprintf buffered.
  const bool failed = std::ferror(fp);
  if (std::fclose(fp) || failed) return errno ? errno : EIO;
  if (std::rename(tmp.c_str(), path.c_str())) return errno;
  return 0;
}

PetscErrorCode OutputWrite(Output *out, DM sw, const Physics *ph, PetscReal t, PetscInt step)
{
  MPI_Comm    comm;
  PetscMPIInt rank;
  PetscInt    N;
  PetscViewer viewer;
  char        name[PETSC_MAX_PATH_LEN];
  int         err = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SPH_Output, sw, 0, 0, 0));
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(DMSwarmGetSize(sw, &N));

  PetscCall(PetscSNPrintf(name, sizeof(name), "%s/particles_%06" PetscInt_FMT ".h5", out->dir, out->count));
  PetscCall(PetscViewerHDF5Open(comm, name, FILE_MODE_WRITE, &viewer));
  PetscCall(OutputWriteFields(sw, ph, viewer, FIELD_SNAPSHOT));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "time", PETSC_REAL, &t));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "step", PETSC_INT, &step));
  PetscCall(PetscViewerDestroy(&viewer));

  if (out->count == out->cap) {
    out->cap = out->cap ? 2 * out->cap : 16;
    PetscCall(PetscRealloc(sizeof(PetscReal) * out->cap, &out->times));
    PetscCall(PetscRealloc(sizeof(PetscInt) * out->cap, &out->npoints));
  }
  out->times[out->count]   = t;
  out->npoints[out->count] = N;
  StateLayout lay;
  PetscCall(ParticlesLayout(sw, &lay));
  if (rank == 0) err = WriteXdmf(out, lay, out->count + 1);
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
  PetscCheck(!err, comm, SPH_ERR_RUN, "cannot write %s/particles.xdmf: %s", out->dir, std::strerror(err));
  PetscCall(PetscPrintf(comm, "output %" PetscInt_FMT ": t = %f s, step %" PetscInt_FMT ", %" PetscInt_FMT " particles -> %s\n", out->count, (double)t, step, N, name));

  out->count++;
  // Skip output times the step overshot entirely rather than writing a burst to catch up.
  if (out->interval > 0) {
    do out->next += out->interval;
    while (out->next <= t);
  } else out->next = PETSC_MAX_REAL; // the last snapshot is forced by the caller
  PetscCall(PetscLogEventEnd(SPH_Output, sw, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Writes a small array held by rank 0 as a dataset.
static PetscErrorCode WriteRootArray(MPI_Comm comm, PetscViewer viewer, const char *name, PetscInt n, const PetscReal *a)
{
  PetscMPIInt  rank;
  Vec          v;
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

// Reads the first n values of a dataset that WriteRootArray wrote, on every rank.
static PetscErrorCode ReadRootArray(MPI_Comm comm, PetscViewer viewer, const char *name, PetscInt n, PetscReal *a)
{
  Vec                v, all;
  VecScatter         sc;
  const PetscScalar *va;
  PetscInt           nv;

  PetscFunctionBeginUser;
  PetscCall(VecCreate(comm, &v));
  PetscCall(PetscObjectSetName((PetscObject)v, name));
  PetscCall(VecLoad(v, viewer));
  PetscCall(VecGetSize(v, &nv));
  PetscCheck(nv >= n, comm, SPH_ERR_INPUT, "checkpoint dataset %s has %" PetscInt_FMT " values, expected %" PetscInt_FMT, name, nv, n);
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

PetscErrorCode OutputCheckpointWrite(Output *out, DM sw, PetscViewer viewer)
{
  MPI_Comm    comm;
  StateLayout lay = {};

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCall(ParticlesLayout(sw, &lay));
  PetscCall(OutputWriteFields(sw, NULL, viewer, FIELD_CHECKPOINT));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "dim", PETSC_INT, &lay.dim));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "output_count", PETSC_INT, &out->count));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "output_next", PETSC_REAL, &out->next));
  std::vector<PetscReal> npts(out->npoints, out->npoints + out->count);
  PetscCall(WriteRootArray(comm, viewer, "snapshot_times", out->count, out->times));
  PetscCall(WriteRootArray(comm, viewer, "snapshot_npoints", out->count, npts.data()));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The particle fields of a checkpoint into the swarm, spread evenly over the ranks (a migration
// then sends them home). A checkpoint of the other dimension is an error (one without the
// attribute is older, and read as it is).
static PetscErrorCode ReadFields(DM sw, PetscViewer viewer)
{
  MPI_Comm    comm;
  PetscInt    n = -1, dim = 0;
  StateLayout lay = {};
  PetscBool   has_dim;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCall(ParticlesLayout(sw, &lay));
  PetscCall(PetscViewerHDF5HasAttribute(viewer, "/", "dim", &has_dim));
  if (has_dim) PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", "dim", PETSC_INT, NULL, &dim));
  PetscCheck(!has_dim || dim == lay.dim, comm, SPH_ERR_INPUT, "-sph_restart: the checkpoint was written by a run with -sph_dim %" PetscInt_FMT ", this run has -sph_dim %" PetscInt_FMT, dim, lay.dim);
  PetscCall(ForEachDataset(FIELD_CHECKPOINT, lay, [&](const Dataset &ds, PetscInt k) -> PetscErrorCode {
    Vec                v;
    const PetscScalar *a;
    PetscInt           bs, nv;
    PetscDataType      type;
    void              *data;
    PetscBool          has = PETSC_TRUE, used = PETSC_TRUE;

    PetscFunctionBeginUser;
    if (k >= 0) PetscCall(ParticlesHasField(sw, k, &used));
    if (!used) PetscFunctionReturn(PETSC_SUCCESS); // this run does without it
    if (ds.flags & (FIELD_OPTIONAL | FIELD_FOR_ALL)) PetscCall(PetscViewerHDF5HasDataset(viewer, ds.name, &has));
    PetscCheck(has || (ds.flags & FIELD_OPTIONAL), comm, SPH_ERR_INPUT, "the checkpoint has no dataset %s: it was written by a run without moving, floating or inflow particles, and this case has some", ds.name);
    if (!has) { // zeros (BoundaryCheck stops an mdbc run without ghost nodes)
      PetscCall(DMSwarmGetField(sw, ds.field, &bs, &type, &data));
      PetscCall(PetscMemzero(data, n * ds.stride * sizeof(PetscReal)));
      PetscCall(DMSwarmRestoreField(sw, ds.field, &bs, &type, &data));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    PetscCall(VecCreate(comm, &v));
    PetscCall(PetscObjectSetName((PetscObject)v, ds.name));
    PetscCall(VecSetBlockSize(v, ds.bs));
    PetscCall(VecLoad(v, viewer));
    PetscCall(VecGetLocalSize(v, &nv));
    if (n < 0) {
      n = nv / ds.bs;
      PetscCall(DMSwarmSetLocalSizes(sw, n, 1024));
    }
    PetscCheck(nv == n * ds.bs, PETSC_COMM_SELF, SPH_ERR_INPUT, "checkpoint dataset %s holds %" PetscInt_FMT " values on this rank, expected %" PetscInt_FMT, ds.name, nv, n * ds.bs);
    PetscCall(VecGetArrayRead(v, &a));
    PetscCall(DMSwarmGetField(sw, ds.field, &bs, &type, &data));
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt b = 0; b < ds.bs; b++) {
        const PetscInt c = DatasetComponent(ds, b);
        if (c < 0) continue; // y of a 2D vector
        const PetscInt  to = ds.stride * i + ds.offset + c;
        const PetscReal x  = PetscRealPart(a[ds.bs * i + b]);
        if (type == PETSC_REAL) ((PetscReal *)data)[to] = x;
        else if (type == PETSC_INT) ((PetscInt *)data)[to] = (PetscInt)x;
        else ((PetscInt64 *)data)[to] = (PetscInt64)x;
      }
    PetscCall(DMSwarmRestoreField(sw, ds.field, &bs, &type, &data));
    PetscCall(VecRestoreArrayRead(v, &a));
    PetscCall(VecDestroy(&v));
    PetscFunctionReturn(PETSC_SUCCESS);
  }));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode OutputCheckpointRead(Output *out, DM sw, PetscViewer viewer)
{
  MPI_Comm comm;
  PetscInt count;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCall(ReadFields(sw, viewer));
  PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", "output_count", PETSC_INT, NULL, &count));
  PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", "output_next", PETSC_REAL, NULL, &out->next));
  out->cap = PetscMax(16, 2 * count);
  PetscCall(PetscRealloc(sizeof(PetscReal) * out->cap, &out->times));
  PetscCall(PetscRealloc(sizeof(PetscInt) * out->cap, &out->npoints));
  std::vector<PetscReal> npts(count);
  PetscCall(ReadRootArray(comm, viewer, "snapshot_times", count, out->times));
  PetscCall(ReadRootArray(comm, viewer, "snapshot_npoints", count, npts.data()));
  for (PetscInt s = 0; s < count; s++) out->npoints[s] = (PetscInt)npts[s];
  out->count = count;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode OutputClean(MPI_Comm comm, const Output *out)
{
  PetscMPIInt rank;
  PetscInt    removed = 0;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    std::error_code ec;
    for (const auto &e : std::filesystem::directory_iterator(out->dir, ec)) {
      const std::string f = e.path().filename().string();
      const bool        ours = (f.rfind("particles_", 0) == 0 || f.rfind("checkpoint_", 0) == 0) && (f.size() > 3 && (f.compare(f.size() - 3, 3, ".h5") == 0 || f.compare(f.size() - 7, 7, ".h5.tmp") == 0));
      if (ours && std::filesystem::remove(e.path(), ec)) removed++;
    }
  }
  PetscCallMPI(MPI_Bcast(&removed, 1, MPIU_INT, 0, comm));
  if (removed) PetscCall(PetscPrintf(comm, "removed %" PetscInt_FMT " snapshot and checkpoint files of an earlier run from %s\n", removed, out->dir));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode OutputDestroy(Output *out)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(out->times));
  PetscCall(PetscFree(out->npoints));
  out->cap = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}
