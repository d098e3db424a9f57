#pragma once
// Floating bodies (docs/model.md, "Floating bodies"; options in floating.h): wall objects that
// move as rigid bodies under gravity and the force and moment of the fluid and of the walls
// on their particles. A body's state is its particles': in each RHS evaluation (each stage of
// the time scheme) its rigid motion is fitted to its particles' positions and velocities
// (centroid, Horn's rotation, angular velocity), the Newton-Euler equations give its
// accelerations, and each particle's rates are those of the rigid motion at its place. So the
// bodies are integrated in the same stages as the fluid, and checkpoints carry them.
// Every sum is over the body's particles in global-id order on rank 0: the same on any rank count.
//   body_NAME.csv  step,time,x,y,z,q0,q1,q2,q3,roll,pitch,yaw,vx,vy,vz,wx,wy,wz,fx,fy,fz,mx,my,mz
//                  every -sph_probe_interval: centre of mass [m], orientation from t = 0
//                  (unit quaternion, and roll, pitch, yaw [rad] of R = Rz Ry Rx), velocity
//                  [m/s], angular velocity [rad/s], the force on it without gravity [N] and its
//                  moment about the centre of mass [N m] (2D: per unit width).
#include "sph/bodyforce.h"
#include "sph/csv.h"
#include "sph/domain.h"
#include "sph/geometry.h"
#include "sph/halo.h"
#include "sph/rhswork.h"

typedef struct {
  char           name[OBJECT_NAME_LEN];
  PetscInt       group;
  FloatingParams par;
  PetscInt64     count;    // its particles
  PetscReal      mass;     // [kg] (2D: per unit width)
  PetscReal      c0[3];    // centroid of its particles at t = 0 [m]
  PetscReal      I0[9];    // inertia about the centre of mass at t = 0 [kg m^2]
  RigidMotion    rm;       // at the last RHS evaluation
  PetscReal      F[3], T[3]; // force on it (without gravity) and moment about its centre of mass, same evaluation
  PetscReal      deform;   // largest distance of a particle from its place in the fitted rigid motion, so far [m]
  CsvFile        csv;
} Body;

struct BodiesWork; // the gathers' buffers

typedef struct {
  PetscInt               n;
  Body                   body[GEOMETRY_MAX_OBJECTS];
  PetscInt               of_group[GEOMETRY_MAX_OBJECTS]; // group -> body, or -1
  PetscInt               dim;
  const Domain          *dom;
  const Physics         *ph;
  const BodyForceParams *bf;
  struct BodiesWork     *work;
  PetscBool              pending; // a row is due at the next RHS evaluation
  PetscInt               step;
  PetscReal              t;
} Bodies;

// The floating objects of geo, their mass, centre of mass and inertia from the particles of sw
// at t = 0 (or the options); each object's motion then follows its body. Unless restarted,
// the particles get the bodies' initial velocities.
PetscErrorCode BodiesSetUp(MPI_Comm comm, Geometry *geo, const Physics *ph, const BodyForceParams *bf, const Domain *dom, DM sw, PetscBool restarted, Bodies *bo);
PetscErrorCode BodiesView(const Bodies *bo, PetscViewer viewer);
// Opens the CSVs in dir (restart_step >= 0 keeps the rows before it).
PetscErrorCode BodiesOpen(Bodies *bo, MPI_Comm comm, const char dir[], PetscInt restart_step);
// The bodies' rigid motions fitted to the owned particles of st at state u (collective).
PetscErrorCode BodiesKinematics(Bodies *bo, const State *st, const PetscReal u[]);
// The force and moment on each body from the RHS arrays w (cell list cl), its accelerations,
// and the CSV rows if due (collective).
PetscErrorCode BodiesDynamics(Bodies *bo, const State *st, const Halo *halo, const RhsWork *w, const CellList *cl, PetscReal t);
// The rates of the owned particles of the bodies into f (st->lay.dof each): those of the rigid motions.
void BodiesRates(const Bodies *bo, const State *st, PetscReal f[]);
// A row of body_NAME.csv at (step, t), from the next RHS evaluation.
static inline void BodiesRequest(Bodies *bo, PetscInt step, PetscReal t)
{
  bo->pending = PETSC_TRUE;
  bo->step    = step;
  bo->t       = t;
}
// At the run's end: each body's place and its largest deviation from rigid motion.
PetscErrorCode BodiesSummary(const Bodies *bo, MPI_Comm comm);
PetscErrorCode BodiesDestroy(Bodies *bo);
