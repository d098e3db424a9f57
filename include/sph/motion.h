#pragma once
// Prescribed motion of a group of boundary particles. Positions follow the law from time
// (x = X(x0, t), not integrated), velocities are the law's, so the fluid sees the wall move.
#include <petscsys.h>
#include "sph/compat.h"
#include "sph/rigid.h"

typedef enum { MOTION_NONE = 0, MOTION_VELOCITY, MOTION_SINE, MOTION_ROTATION, MOTION_ROTATION_SINE, MOTION_FLOATING } MotionType;
extern const char *const MotionTypes[];

typedef struct {
  MotionType type;
  PetscReal  velocity[3];  // MOTION_VELOCITY: constant velocity [m/s]
  PetscReal  direction[3]; // MOTION_SINE: unit direction of the stroke
  PetscReal  amplitude;    // MOTION_SINE: displacement amplitude [m] (stroke S = 2 amplitude)
  PetscReal  period;       // MOTION_SINE, MOTION_ROTATION_SINE: period [s]
  PetscReal  phase;        // MOTION_SINE, MOTION_ROTATION_SINE: phase [rad]
  PetscReal  center[3];    // rotations: a point on the axis [m]
  PetscReal  axis[3];      // rotations: unit axis direction
  PetscReal  omega;        // MOTION_ROTATION: angular velocity [rad/s]; MOTION_ROTATION_SINE: its amplitude
  PetscReal  ramp;         // smooth start over this time [s] (0: none)
  PetscReal  start;        // the motion begins at this time [s]; before it the wall is at rest
  const RigidMotion *rigid; // MOTION_FLOATING: the body's motion at the last RHS evaluation (bodies.h), NULL before
} Motion;

// Reads the motion of one object from options with the given prefix, e.g. prefix "paddle_"
// reads -paddle_motion sine -paddle_amplitude 0.05 ... (see MotionSetFromOptions in motion.cpp).
PetscErrorCode MotionSetFromOptions(MPI_Comm comm, const char prefix[], PetscInt dim, Motion *mo);
PetscErrorCode MotionView(const Motion *mo, PetscViewer viewer);
// Position, velocity and acceleration at time t of the particle that was at x0 at t = 0 (a
// floating body: by its rigid motion of the last RHS evaluation, whatever t).
void MotionEvaluate(const Motion *mo, const PetscReal x0[3], PetscReal t, PetscReal x[3], PetscReal v[3], PetscReal a[3]);

// The laws of the particle groups, by group: the geometry objects', then the inlets' (their
// buffers move by a law too). Fixed groups have a law of type MOTION_NONE.
#define MOTION_MAX_GROUPS 32
typedef struct {
  PetscInt      n;
  const Motion *law[MOTION_MAX_GROUPS];
} MotionTable;
