#pragma once
// Inflow and outflow (docs/model.md, "Inflow and outflow"): named inlets and outlets.
//   -sph_inlets in1,...   inlet NAME reads
//       -NAME_box xmin,ymin,zmin,xmax,ymax,zmax  its buffer zone (required), on the lattice
//       -NAME_velocity U,V,W                     inflow velocity, along x, y or z (required)
//       -NAME_ramp T                             the velocity grows as (1 - cos(pi t/T))/2 (default 0)
//   -sph_outlets out1,... outlet NAME reads
//       -NAME_box xmin,ymin,zmin,xmax,ymax,zmax  its buffer zone (required)
// Buffer method: the inlet's box is filled with buffer particles (KIND_INLET) on the lattice,
// moved by the inlet's velocity law like a moving wall, at their initial density. The box face
// the velocity points at is the inflow plane: a buffer particle that crosses it becomes a fluid
// particle, and a new buffer particle, with a new id, takes its place one buffer depth
// upstream, so the buffer stays a regular lattice. A fluid particle in an outlet's box becomes
// an outlet buffer particle (KIND_OUTLET), which flows on as fluid but is not counted as fluid,
// and is removed once it has left the box.
// These events are handled at rebuilds (the state vector is remade there), and a rebuild is
// forced after any step at whose end a buffer particle has crossed its plane, a fluid particle
// is inside an outlet, or an outlet particle has left its box: so when a particle
// is injected or removed depends on the state alone, not on the ranks nor on a restart.
// Counts go to <output dir>/inout.csv at every such event and into the run's summary.
#include "sph/csv.h"
#include "sph/geometry.h"

#define INOUT_MAX 16

typedef struct {
  char       name[OBJECT_NAME_LEN];
  PetscReal  box[6];  // the buffer zone [m]
  PetscReal  zone[6]; // box, unbounded along periodic directions (positions drift past the period between rebuilds)
  Motion     motion;  // MOTION_VELOCITY with the ramp: the buffer's law
  PetscInt   axis;    // flow along sign * e_axis
  PetscReal  sign;
  PetscReal  plane;   // the inflow plane: the box's downstream face along axis [m]
  PetscReal  shift;   // buffer depth: lattice layers in the box times dp [m]
  PetscInt64 count;   // buffer particles
} Inlet;

typedef struct {
  char      name[OBJECT_NAME_LEN];
  PetscReal box[6], zone[6]; // as an inlet's
} Outlet;

typedef struct {
  PetscInt   ninlet, noutlet;
  Inlet      inlet[INOUT_MAX];  // inlet k makes particles of group group0 + k
  Outlet     outlet[INOUT_MAX];
  PetscInt   group0;            // the number of geometry objects
  PetscReal  dp, support;       // lattice spacing, kernel support [m]
  PetscInt   dim;               // -sph_dim: volumes are areas per unit width in 2D
  PetscInt64 next_gid;          // the next new particle's id: ids are never reused
  PetscInt64 injected, removed; // totals since t = 0
  PetscBool  due;               // an event is due at the next rebuild
  PetscReal  first[2];          // fluid particles and volume at the run's start
  CsvFile    csv;               // inout.csv
} InOut;

// Reads -sph_inlets, -sph_outlets and their options; support: the kernel's (a buffer must be
// at least that deep).
PetscErrorCode InOutSetFromOptions(MPI_Comm comm, const Geometry *geo, PetscReal support, InOut *io);
// Widens [lo, hi] to hold every inlet box (the default domain).
void InOutWidenBox(const InOut *io, PetscReal lo[3], PetscReal hi[3]);
// Inlet boxes inside the domain, flow not along a periodic direction and towards the fluid;
// outlets not outside the domain; along periodic directions, boxes that span the period. Sets the zones.
PetscErrorCode InOutCheckDomain(MPI_Comm comm, InOut *io, const Geometry *geo, const PetscReal lo[3], const PetscReal hi[3], const PetscBool periodic[3]);
PetscErrorCode InOutView(const InOut *io, PetscViewer viewer);
// A fresh run: the inlets' buffer particles, after the geometry's (ids from geo->count on).
PetscErrorCode InOutCreateParticles(InOut *io, const Geometry *geo, const Physics *ph, const Domain *dom, DM sw);
static inline bool InOutInBox(const PetscReal b[6], const PetscReal x[3], PetscReal inset)
{
  for (PetscInt d = 0; d < 3; d++)
    if (!(x[d] >= b[d] + inset && x[d] <= b[d + 3] - inset)) return false;
  return true;
}
// Within a kernel support of an inlet's or an outlet's box. A wall particle there keeps its
// density: the flow's particles end on one side of it (the inlet buffer's upstream end, the
// outlet buffer's far end), and the continuity equation would drive its density away from
// rho0 without bound.
static inline bool InOutZone(const InOut *io, const PetscReal x[3])
{
  for (PetscInt k = 0; k < io->ninlet; k++)
    if (InOutInBox(io->inlet[k].zone, x, -io->support)) return true;
  for (PetscInt k = 0; k < io->noutlet; k++)
    if (InOutInBox(io->outlet[k].zone, x, -io->support)) return true;
  return false;
}
// After a step, from the owned state: *due = 1 if this rank has an event due (a buffer particle
// across its plane, a fluid particle inside an outlet, an outlet particle out of its box), else
// 0. The monitor reduces it over the ranks into io->due.
PetscErrorCode InOutDue(const InOut *io, const State *st, PetscReal *due);
// At a rebuild, with the swarm's fields current: if an event is due (io->due), injects,
// converts and removes particles (new ones may lie in another rank's cells: the migration that
// follows moves them) and writes a row of inout.csv.
PetscErrorCode InOutApply(InOut *io, DM sw, PetscInt step, PetscReal t);
// Opens inout.csv in dir when the run starts (restart_step >= 0: keeps the rows up to that
// step) and, on a fresh run, writes the row of step 0 from the owned state.
PetscErrorCode InOutOpen(InOut *io, const char dir[], PetscInt restart_step, const State *st);
// A checkpoint's part (checkpoint.h): the next id and the totals; read after the particles.
PetscErrorCode InOutCheckpointWrite(const InOut *io, PetscViewer viewer);
PetscErrorCode InOutCheckpointRead(InOut *io, DM sw, PetscViewer viewer);
// The totals and the fluid's count and volume, at the start and now, in one line.
PetscErrorCode InOutSummary(InOut *io, const State *st);
// The totals for the progress line ("" without inlets and outlets).
PetscErrorCode InOutProgress(const InOut *io, char buf[], size_t len);
PetscErrorCode InOutDestroy(InOut *io);
