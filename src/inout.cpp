// Inflow and outflow (inout.h): the inlets and outlets from options, their checks and buffer
// particles, their part of a checkpoint. The events as the run goes: inout_events.cpp.
#include "sph/inout.h"
#include "sph/errors.h"
#include <petscviewerhdf5.h>
#include <algorithm>
#include <cmath>
#include <vector>

static bool BoxesOverlap(const PetscReal a[6], const PetscReal b[6])
{
  for (PetscInt d = 0; d < 3; d++)
    if (a[d + 3] <= b[d] || b[d + 3] <= a[d]) return false;
  return true;
}

// Checks the n names of list (given to option opt: -sph_inlets, -sph_outlets), each new among
// the objects, the inlets already read and the list, and copies them to names (freeing list's).
static PetscErrorCode CheckNames(MPI_Comm comm, const char opt[], char *list[], PetscInt n, const Geometry *geo, const InOut *io, char names[][OBJECT_NAME_LEN])
{
  PetscFunctionBeginUser;
  PetscCheck(n <= INOUT_MAX, comm, SPH_ERR_INPUT, "%s lists more than %d names", opt, INOUT_MAX);
  for (PetscInt k = 0; k < n; k++) {
    PetscBool same = PETSC_FALSE;
    PetscCall(ObjectCheckName(comm, opt, list[k]));
    for (PetscInt g = 0; g < geo->nobj && !same; g++) PetscCall(PetscStrcmp(geo->obj[g].name, list[k], &same));
    for (PetscInt j = 0; j < io->ninlet && !same; j++) PetscCall(PetscStrcmp(io->inlet[j].name, list[k], &same));
    for (PetscInt j = 0; j < k && !same; j++) PetscCall(PetscStrcmp(names[j], list[k], &same));
    PetscCheck(!same, comm, SPH_ERR_INPUT, "%s: the name %s is already taken by an object, an inlet or an outlet", opt, list[k]);
    PetscCall(PetscStrncpy(names[k], list[k], OBJECT_NAME_LEN));
    PetscCall(PetscFree(list[k]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode CheckBox(MPI_Comm comm, const char name[], const PetscReal b[6])
{
  PetscFunctionBeginUser;
  for (PetscInt d = 0; d < 3; d++) PetscCheck(b[d + 3] > b[d], comm, SPH_ERR_INPUT, "%s: -%s_box is empty along %c: [%g, %g]", name, name, (char)('x' + d), (double)b[d], (double)b[d + 3]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutSetFromOptions(MPI_Comm comm, const Geometry *geo, PetscReal support, InOut *io)
{
  char      names[INOUT_MAX][OBJECT_NAME_LEN], *inl[INOUT_MAX + 1], *outl[INOUT_MAX + 1];
  PetscInt  nin = INOUT_MAX + 1, nout = INOUT_MAX + 1;
  PetscBool in_set, out_set;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(io, sizeof(*io)));
  io->group0  = geo->nobj;
  io->dp      = geo->dp;
  io->dim     = geo->dim;
  io->support = support;
  // One block: -help prints a block's title only once, and skips a later block of that title.
  PetscOptionsBegin(comm, NULL, "Inflow and outflow options", NULL);
  PetscCall(PetscOptionsStringArray("-sph_inlets", "Inlets NAME1,NAME2,...; each reads -NAME_box, -NAME_velocity, -NAME_ramp (default: none)", NULL, inl, &nin, &in_set));
  PetscCall(PetscOptionsStringArray("-sph_outlets", "Outlets NAME1,NAME2,...; each reads -NAME_box (default: none)", NULL, outl, &nout, &out_set));
  PetscOptionsEnd();
  if (!in_set) nin = 0;
  if (!out_set) nout = 0;
  PetscCall(CheckNames(comm, "-sph_inlets", inl, nin, geo, io, names));
  io->ninlet = nin;
  for (PetscInt k = 0; k < io->ninlet; k++) {
    Inlet    *in = &io->inlet[k];
    char      prefix[OBJECT_NAME_LEN + 1];
    PetscReal *v = in->motion.velocity;
    PetscInt  nonzero = 0, lo[3], hi[3];

    PetscCall(PetscStrncpy(in->name, names[k], OBJECT_NAME_LEN));
    PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", in->name));
    in->motion.type = MOTION_VELOCITY;
    PetscOptionsBegin(comm, prefix, "Inlet options", NULL);
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-box", "Buffer zone xmin,ymin,zmin,xmax,ymax,zmax [m], faces best on lattice planes; its face the velocity points at is the inflow plane (required)", geo->dim, SPACE_BOX, in->box, PETSC_TRUE, PETSC_FALSE, NULL));
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-velocity", "Inflow velocity vx,vy,vz [m/s], along x, y or z (required)", geo->dim, SPACE_POINTS, v, PETSC_TRUE, PETSC_FALSE, NULL));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-ramp", "Smooth start: the inflow velocity grows as (1 - cos(pi t/ramp))/2 over this time [s] (default 0: none)", &in->motion.ramp, PETSC_FALSE, OBJECT_REAL_NONNEGATIVE));
    PetscOptionsEnd();
    PetscCall(CheckBox(comm, in->name, in->box));
    for (PetscInt d = 0; d < 3; d++)
      if (v[d] != 0) {
        nonzero++;
        in->axis = d;
      }
    PetscCheck(nonzero == 1, comm, SPH_ERR_INPUT, "inlet %s: -%s_velocity (%g, %g, %g) must be along x, y or z (one non-zero component)", in->name, in->name, (double)v[0], (double)v[1], (double)v[2]);
    in->sign  = v[in->axis] > 0 ? 1 : -1;
    in->plane = in->sign > 0 ? in->box[in->axis + 3] : in->box[in->axis];
    in->count = 1;
    for (PetscInt d = 0; d < 3; d++) {
      GeometrySiteRange(geo, d, in->box[d], in->box[d + 3], &lo[d], &hi[d]);
      PetscCheck(hi[d] >= lo[d], comm, SPH_ERR_INPUT, "inlet %s: -%s_box holds no lattice site along %c", in->name, in->name, (char)('x' + d));
      in->count *= hi[d] - lo[d] + 1;
    }
    in->shift = (hi[in->axis] - lo[in->axis] + 1) * geo->dp;
    // A fluid particle at the plane must find buffer particles across its whole kernel support.
    PetscCheck(in->shift >= support * (1 - 1e-12), comm, SPH_ERR_INPUT, "inlet %s: its buffer is %" PetscInt_FMT " lattice layers (%g m) deep along %c, less than the kernel support %g m: deepen -%s_box", in->name, hi[in->axis] - lo[in->axis] + 1, (double)in->shift, (char)('x' + in->axis), (double)support, in->name);
  }
  PetscCall(CheckNames(comm, "-sph_outlets", outl, nout, geo, io, names));
  io->noutlet = nout;
  for (PetscInt k = 0; k < io->noutlet; k++) {
    Outlet *out = &io->outlet[k];
    char    prefix[OBJECT_NAME_LEN + 1];

    PetscCall(PetscStrncpy(out->name, names[k], OBJECT_NAME_LEN));
    PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", out->name));
    PetscOptionsBegin(comm, prefix, "Outlet options", NULL);
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-box", "Region xmin,ymin,zmin,xmax,ymax,zmax [m], at least kernel support + dp thick: fluid particles that enter it flow on as outlet buffer, and are removed once they leave it (required)", geo->dim, SPACE_BOX, out->box, PETSC_TRUE, PETSC_FALSE, NULL));
    PetscOptionsEnd();
    PetscCall(CheckBox(comm, out->name, out->box));
    // Fluid just short of the outlet must find outlet buffer particles across its kernel support.
    for (PetscInt d = 0; d < 3; d++) PetscCheck(out->box[d + 3] - out->box[d] >= support + geo->dp, comm, SPH_ERR_INPUT, "outlet %s: -%s_box is %g m thick along %c, less than the kernel support plus dp, %g m", out->name, out->name, (double)(out->box[d + 3] - out->box[d]), (char)('x' + d), (double)(support + geo->dp));
    for (PetscInt j = 0; j < io->ninlet; j++) PetscCheck(!BoxesOverlap(out->box, io->inlet[j].box), comm, SPH_ERR_INPUT, "outlet %s overlaps inlet %s", out->name, io->inlet[j].name);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

void InOutWidenBox(const InOut *io, PetscReal lo[3], PetscReal hi[3])
{
  for (PetscInt k = 0; k < io->ninlet; k++)
    for (PetscInt d = 0; d < 3; d++) {
      lo[d] = PetscMin(lo[d], io->inlet[k].box[d]);
      hi[d] = PetscMax(hi[d], io->inlet[k].box[d + 3]);
    }
}

// Along a periodic direction a box must span the period; its zone is then unbounded there.
static PetscErrorCode SetZone(MPI_Comm comm, const char what[], const char name[], const PetscReal box[6], const PetscReal lo[3], const PetscReal hi[3], const PetscBool periodic[3], PetscReal zone[6])
{
  PetscFunctionBeginUser;
  for (PetscInt d = 0; d < 6; d++) zone[d] = box[d];
  for (PetscInt d = 0; d < 3; d++) {
    if (!periodic[d]) continue;
    const PetscReal tol = 1e-9 * (hi[d] - lo[d]);
    PetscCheck(box[d] <= lo[d] + tol && box[d + 3] >= hi[d] - tol, comm, SPH_ERR_INPUT, "%s %s: -%s_box spans [%g, %g] along %c, a periodic direction: it must span the whole period [%g, %g]", what, name, name, (double)box[d], (double)box[d + 3], (char)('x' + d), (double)lo[d], (double)hi[d]);
    zone[d]     = PETSC_MIN_REAL;
    zone[d + 3] = PETSC_MAX_REAL;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutCheckDomain(MPI_Comm comm, InOut *io, const Geometry *geo, const PetscReal lo[3], const PetscReal hi[3], const PetscBool periodic[3])
{
  PetscBool fluid = PETSC_FALSE;

  PetscFunctionBeginUser;
  for (PetscInt g = 0; g < geo->nobj; g++) fluid = (PetscBool)(fluid || geo->obj[g].kind == KIND_FLUID);
  for (PetscInt k = 0; k < io->ninlet; k++) {
    Inlet           *in = &io->inlet[k];
    const PetscReal *b  = in->box;
    const PetscInt   a  = in->axis;
    const char       c  = (char)('x' + a);
    for (PetscInt d = 0; d < 3; d++) PetscCheck(b[d] >= lo[d] && b[d + 3] <= hi[d], comm, SPH_ERR_INPUT, "inlet %s: its box [%g, %g] along %c is not inside -sph_domain [%g, %g]", in->name, (double)b[d], (double)b[d + 3], (char)('x' + d), (double)lo[d], (double)hi[d]);
    PetscCheck(!periodic[a], comm, SPH_ERR_INPUT, "inlet %s: its flow is along %c, a periodic direction (-sph_periodic): fluid would come back through the inlet", in->name, c);
    PetscCall(SetZone(comm, "inlet", in->name, b, lo, hi, periodic, io->inlet[k].zone));
    // Downstream of the plane there must be room for the fluid, and the case's fluid, if any.
    const PetscReal room = in->sign > 0 ? hi[a] - in->plane : in->plane - lo[a];
    PetscCheck(room >= in->shift, comm, SPH_ERR_INPUT, "inlet %s: -%s_velocity points along %c%c, but only %g m of the domain lie downstream of its inflow plane %c = %g (at least the buffer depth %g m needed): is the velocity backwards?", in->name, in->name, in->sign > 0 ? '+' : '-', c, (double)room, c, (double)in->plane, (double)in->shift);
    if (fluid) {
      const PetscReal down = in->sign > 0 ? geo->fluid_bbox[a + 3] - in->plane : in->plane - geo->fluid_bbox[a];
      PetscCheck(down > 0, comm, SPH_ERR_INPUT, "inlet %s: -%s_velocity points along %c%c, away from the fluid (its particles span [%g, %g] along %c, upstream of the inflow plane %c = %g): is the velocity backwards?", in->name, in->name, in->sign > 0 ? '+' : '-', c, (double)geo->fluid_bbox[a], (double)geo->fluid_bbox[a + 3], c, c, (double)in->plane);
    }
  }
  for (PetscInt k = 0; k < io->noutlet; k++) {
    const PetscReal *b       = io->outlet[k].box;
    bool             outside = false;
    for (PetscInt d = 0; d < 3; d++) outside = outside || b[d + 3] <= lo[d] || b[d] >= hi[d];
    PetscCheck(!outside, comm, SPH_ERR_INPUT, "outlet %s: its box [%g, %g] x [%g, %g] x [%g, %g] lies entirely outside -sph_domain [%g, %g] x [%g, %g] x [%g, %g]: no particle would ever be removed by it", io->outlet[k].name, (double)b[0], (double)b[3], (double)b[1], (double)b[4], (double)b[2], (double)b[5], (double)lo[0], (double)hi[0], (double)lo[1], (double)hi[1], (double)lo[2], (double)hi[2]);
    PetscCall(SetZone(comm, "outlet", io->outlet[k].name, b, lo, hi, periodic, io->outlet[k].zone));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutView(const InOut *io, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < io->ninlet; k++) {
    const Inlet     *in = &io->inlet[k];
    const PetscReal *b = in->box, *v = in->motion.velocity;
    PetscCall(PetscViewerASCIIPrintf(viewer, "inlet %s (group %" PetscInt_FMT "): buffer [%g, %g] x [%g, %g] x [%g, %g], %g m deep, velocity (%g, %g, %g) m/s, ramp %g s, inflow plane %c = %g: %" PetscInt64_FMT " buffer particles\n", in->name, io->group0 + k, (double)b[0], (double)b[3], (double)b[1], (double)b[4], (double)b[2], (double)b[5], (double)in->shift, (double)v[0], (double)v[1], (double)v[2], (double)in->motion.ramp, (char)('x' + in->axis), (double)in->plane, in->count));
  }
  for (PetscInt k = 0; k < io->noutlet; k++) {
    const PetscReal *b = io->outlet[k].box;
    PetscCall(PetscViewerASCIIPrintf(viewer, "outlet %s: fluid particles in [%g, %g] x [%g, %g] x [%g, %g] become outlet buffer, removed once they leave it\n", io->outlet[k].name, (double)b[0], (double)b[3], (double)b[1], (double)b[4], (double)b[2], (double)b[5]));
  }
  if (io->ninlet || io->noutlet) PetscCall(PetscViewerASCIIPrintf(viewer, "inflow and outflow counts -> inout.csv in the output directory\n"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutCreateParticles(InOut *io, const Geometry *geo, const Physics *ph, const Domain *dom, DM sw)
{
  MPI_Comm       comm;
  PetscMPIInt    rank;
  ParticleFields f;
  PetscInt64     gid = geo->count;
  struct Site {
    PetscReal  x[3];
    PetscInt   k;
    PetscInt64 gid;
  };
  std::vector<Site> mine;

  PetscFunctionBeginUser;
  io->next_gid = gid;
  if (!io->ninlet) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  // The buffers take their boxes' sites: an object's particle there would sit on one.
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt k = 0; k < io->ninlet; k++) {
    PetscInt inside = 0;
    for (PetscInt i = 0; i < f.n; i++) {
      PetscReal x[3];
      StateVecGet(f.lay.dim, &f.u[f.lay.dof * i], x);
      inside += InOutInBox(io->inlet[k].box, x, -SHAPE_SITE_TOL * geo->dp);
    }
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &inside, 1, MPIU_INT, MPI_SUM, comm));
    PetscCheck(!inside, comm, SPH_ERR_INPUT, "inlet %s: %" PetscInt_FMT " particles of the case's objects lie in its box, where its buffer goes", io->inlet[k].name, inside);
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  // Every rank enumerates every buffer site (few), so ids do not depend on the ranks.
  for (PetscInt k = 0; k < io->ninlet; k++) {
    const Inlet *in = &io->inlet[k];
    PetscInt     lo[3], hi[3];
    for (PetscInt d = 0; d < 3; d++) GeometrySiteRange(geo, d, in->box[d], in->box[d + 3], &lo[d], &hi[d]);
    for (PetscInt c = lo[2]; c <= hi[2]; c++)
      for (PetscInt b = lo[1]; b <= hi[1]; b++)
        for (PetscInt a = lo[0]; a <= hi[0]; a++) {
          const PetscInt  idx[3] = {a, b, c};
          Site            s      = {{0, 0, 0}, k, gid++};
          for (PetscInt d = 0; d < 3; d++) s.x[d] = geo->origin[d] + (idx[d] + 0.5) * geo->dp;
          if (DomainInside(dom, s.x) && DomainOwner(dom, s.x) == rank) mine.push_back(s);
        }
  }
  io->next_gid = gid;
  PetscInt n0;
  PetscCall(DMSwarmGetLocalSize(sw, &n0));
  PetscCall(DMSwarmAddNPoints(sw, (PetscInt)mine.size()));
  PetscCall(ParticlesGetFields(sw, &f));
  for (size_t s = 0; s < mine.size(); s++) {
    const PetscInt i = n0 + (PetscInt)s;
    const Inlet   *in = &io->inlet[mine[s].k];
    PetscReal      x[3], v[3], a[3];
    ParticlesZero(&f, i);
    PetscReal *ui = &f.u[f.lay.dof * i];
    MotionEvaluate(&in->motion, mine[s].x, 0, x, v, a);
    StateVecSet(f.lay.dim, ui, mine[s].x);
    StateVecSet(f.lay.dim, &ui[f.lay.v], v);
    StateVecSet(f.lay.dim, &f.x0[f.lay.dim * i], mine[s].x);
    // Hydrostatic below the buffer's top, as a fluid object is below its own.
    ui[f.lay.rho] = PhysicsDensity(ph, PetscMax(0, -ph->rho0 * ph->g[2] * (in->box[5] - mine[s].x[2])));
    f.m[i]     = PhysicsParticleMass(ph, ui[f.lay.rho], geo->dp);
    f.kind[i]  = KIND_INLET;
    f.group[i] = io->group0 + mine[s].k;
    f.gid[i]   = mine[s].gid;
    f.rank[i]  = rank;
  }
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// PETSc 3.18 writes no 64-bit integer attribute type but PETSC_LONG (64 bits on the platforms built for).
static const char *const ckpt_names[] = {"inout_next_id", "inout_injected", "inout_removed"};

PetscErrorCode InOutCheckpointWrite(const InOut *io, PetscViewer viewer)
{
  const long v[3] = {(long)io->next_gid, (long)io->injected, (long)io->removed};

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < 3; k++) PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", ckpt_names[k], PETSC_LONG, &v[k]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutCheckpointRead(InOut *io, DM sw, PetscViewer viewer)
{
  MPI_Comm       comm;
  ParticleFields f;
  const long     zero = 0;
  long           v[3];
  PetscInt64     max = -1;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  // Checkpoints without these (no inlets, or older): the ids then continue after the largest one present.
  for (PetscInt k = 0; k < 3; k++) PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", ckpt_names[k], PETSC_LONG, &zero, &v[k]));
  io->injected = v[1];
  io->removed  = v[2];
  PetscCall(ParticlesGetFields(sw, &f));
  for (PetscInt i = 0; i < f.n; i++) max = PetscMax(max, f.gid[i]);
  PetscCall(ParticlesRestoreFields(sw, &f));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &max, 1, MPIU_INT64, MPI_MAX, comm));
  io->next_gid = PetscMax((PetscInt64)v[0], max + 1);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode InOutDestroy(InOut *io)
{
  PetscFunctionBeginUser;
  PetscCall(CsvClose(&io->csv));
  PetscFunctionReturn(PETSC_SUCCESS);
}
