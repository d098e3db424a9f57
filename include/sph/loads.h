#pragma once
// Loads on walls (docs/output.md), every -sph_probe_interval, from the RHS evaluation at the
// state of the sample time (the first evaluation of the step that follows it; at the run's end
// one of their own):
//   force_NAME.csv      step,time,fx,fy,fz,fx_pressure,fy_pressure,fz_pressure,fx_viscous,
//                       fy_viscous,fz_viscous,mx,my,mz for each wall object with -NAME_force true:
//                       the force the fluid exerts on it [N], its pressure and viscous parts, and
//                       its moment about -NAME_force_point [N m],
//                         F = sum_b m_b sum_j f_bj,   M = sum_b (x_b - c) x m_b sum_j f_bj,
//                       over its particles b and their fluid neighbours j (also inlet and outlet
//                       buffers), f_bj the force per unit mass of [4] (PairLoad): minus the force
//                       the wall exerts on the fluid;
//   gauge_pressure.csv  with -sph_gauge_pressure_method wall (mDBC): at each gauge y the
//                       Shepard average of the wall particles' pressure within a kernel support,
//                       sum_b V_b p_b W(y - x_b) / sum_b V_b W(y - x_b), V_b = m_b/rho_b.
// Both are summed on rank 0 in global-id order, so the record is the same on any rank count.
#include "sph/gather.h"
#include "sph/geometry.h"
#include "sph/probes.h"
#include "sph/rhs.h"

typedef struct {
  PetscInt  nforce;                            // wall objects with -NAME_force true
  PetscInt  group[GEOMETRY_MAX_OBJECTS];       // their groups
  PetscInt  of_group[GEOMETRY_MAX_OBJECTS];    // group -> index in these lists (-1: no force output)
  PetscReal point[GEOMETRY_MAX_OBJECTS][3];    // the moments' points [m]
  char      name[GEOMETRY_MAX_OBJECTS][OBJECT_NAME_LEN];
  CsvFile   csv[GEOMETRY_MAX_OBJECTS];
  Probes   *gauges;                            // the pressure gauges of the wall method (else NULL)
  PetscBool pending;                           // a sample is due at the next RHS evaluation
  PetscInt  step;                              // of the sample
  PetscReal t;
  OrderedGather *gather; // buffers of the sums (new in LoadsSetUp)
} Loads;

// The force objects of geo and, with -sph_gauge_pressure_method wall, the gauges of pr (which
// need -sph_boundary mdbc: an error otherwise).
PetscErrorCode LoadsSetUp(MPI_Comm comm, const Geometry *geo, const Boundary *bnd, Probes *pr, Loads *ld);
static inline PetscBool LoadsAny(const Loads *ld) { return (PetscBool)(ld->nforce > 0 || ld->gauges); }
// Opens the CSVs in dir when the run starts (restart_step >= 0 keeps the rows before it).
PetscErrorCode LoadsOpen(Loads *ld, MPI_Comm comm, const char dir[], PetscInt restart_step);
// The loads are to be sampled at (step, t), from the next RHS evaluation.
static inline void LoadsRequest(Loads *ld, PetscInt step, PetscReal t)
{
  ld->pending = PETSC_TRUE;
  ld->step    = step;
  ld->t       = t;
}
// If a sample is pending: the loads from the arrays of the RHS evaluation at time t that just
// ended (rhs, with its cell list cl over the owned particles of st and the ghosts); writes the rows.
PetscErrorCode LoadsSample(Loads *ld, Rhs *rhs, const State *st, const CellList *cl, PetscReal t);
PetscErrorCode LoadsDestroy(Loads *ld);
