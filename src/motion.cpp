// Prescribed motion laws. With s = t - start (at rest at x0 for s < 0) and the ramp
// r(s) = (1 - cos(pi s/ramp))/2 for s < ramp, 1 after (r = 1 when ramp = 0):
//   velocity       v = velocity r(s),                    x = x0 + velocity R(s), R(s) = int_0^s r
//   sine           x = x0 + direction amplitude r(s) (sin(2 pi s/period + phase) - sin(phase))
//   rotation       angular velocity omega r(s) about axis through center, angle omega R(s)
//                  (in 2D the axis is +y: a positive angle turns +z towards +x)
//   rotation_sine  angle theta = r(s) (omega period/(2 pi)) (sin(2 pi s/period + phase) - sin(phase)):
//                  the angular velocity is omega cos(2 pi s/period + phase) once the ramp is over.
//                  The ramp multiplies the angle, not the angular velocity, so theta stays a
//                  closed form (as the sine law's ramp multiplies the displacement).
// The sine laws subtract sin(phase) so that x = x0 at s = 0. At s = 0 every law is at x0 with
// its starting velocity (0 with a ramp). Positions, velocities and accelerations are exact
// derivatives of each other.
#include "sph/motion.h"
#include "sph/errors.h"
#include "sph/object_options.h"
#include <petscviewer.h>
#include <cmath>

const char *const MotionTypes[] = {"none", "velocity", "sine", "rotation", "rotation_sine", "floating", "MotionType", "MOTION_", NULL};

PetscErrorCode MotionSetFromOptions(MPI_Comm comm, const char prefix[], PetscInt dim, Motion *mo)
{
  PetscInt type = MOTION_NONE;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(mo, sizeof(*mo)));
  mo->axis[2] = 1;
  PetscOptionsBegin(comm, prefix, "Prescribed motion of a wall object", NULL);
  PetscCall(ObjectOptionsChoice(PetscOptionsObject, "-motion", "Motion: none, velocity, sine, rotation, rotation_sine, or floating (a rigid body that the fluid moves: -NAME_density ...) (default none: fixed)", MotionTypes, MOTION_FLOATING + 1, &type, PETSC_FALSE));
  mo->type = (MotionType)type;
  // Each law reads only its own parameters, so a parameter of another law is an unknown option.
  switch (mo->type) {
  case MOTION_NONE:
  case MOTION_FLOATING: // the body's options: floating.h
    break;
  case MOTION_VELOCITY:
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-velocity", "Velocity vx,vy,vz [m/s] (required)", dim, SPACE_POINTS, mo->velocity, PETSC_TRUE, PETSC_FALSE, NULL));
    break;
  case MOTION_SINE:
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-direction", "Direction of the stroke x,y,z, normalised (required)", dim, SPACE_POINTS, mo->direction, PETSC_TRUE, PETSC_TRUE, NULL));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-amplitude", "Displacement amplitude [m] (required)", &mo->amplitude, PETSC_TRUE, OBJECT_REAL_POSITIVE));
    break;
  case MOTION_ROTATION:
  case MOTION_ROTATION_SINE:
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-center", "A point of the rotation axis x,y,z [m] (required)", dim, SPACE_POINTS, mo->center, PETSC_TRUE, PETSC_FALSE, NULL));
    if (dim == 3) PetscCall(ObjectOptionsVector(PetscOptionsObject, "-axis", "Rotation axis x,y,z, normalised, right-handed (default 0,0,1)", dim, SPACE_POINTS, mo->axis, PETSC_FALSE, PETSC_TRUE, NULL));
    else {
      PetscCall(SpaceCheckNot2D(comm, dim, prefix, "-axis", "rotations in the x-z plane are about the y axis"));
      mo->axis[1] = 1, mo->axis[2] = 0;
    }
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-omega", mo->type == MOTION_ROTATION ? "Angular velocity [rad/s] (required)" : "Amplitude of the angular velocity [rad/s] (required)", &mo->omega, PETSC_TRUE, OBJECT_REAL_ANY));
    break;
  }
  if (mo->type == MOTION_SINE || mo->type == MOTION_ROTATION_SINE) {
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-period", "Period of the oscillation [s] (required)", &mo->period, PETSC_TRUE, OBJECT_REAL_POSITIVE));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-phase", "Phase of the oscillation [rad] (default 0)", &mo->phase, PETSC_FALSE, OBJECT_REAL_ANY));
  }
  if (mo->type != MOTION_NONE && mo->type != MOTION_FLOATING) {
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-ramp", "Smooth start: the motion grows as (1 - cos(pi s/ramp))/2 over this time [s] (default 0: none)", &mo->ramp, PETSC_FALSE, OBJECT_REAL_NONNEGATIVE));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-start", "Time the motion begins [s], not negative: the particles are made at x0; at rest before (default 0)", &mo->start, PETSC_FALSE, OBJECT_REAL_NONNEGATIVE));
  }
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MotionView(const Motion *mo, PetscViewer viewer)
{
  const PetscReal *c = mo->center, *k = mo->axis;

  PetscFunctionBeginUser;
  switch (mo->type) {
  case MOTION_NONE:
    PetscCall(PetscViewerASCIIPrintf(viewer, "motion: none (fixed)\n"));
    PetscFunctionReturn(PETSC_SUCCESS);
  case MOTION_FLOATING:
    PetscCall(PetscViewerASCIIPrintf(viewer, "motion: floating\n"));
    PetscFunctionReturn(PETSC_SUCCESS);
  case MOTION_VELOCITY:
    PetscCall(PetscViewerASCIIPrintf(viewer, "motion: velocity (%g, %g, %g) m/s\n", (double)mo->velocity[0], (double)mo->velocity[1], (double)mo->velocity[2]));
    break;
  case MOTION_SINE:
    PetscCall(PetscViewerASCIIPrintf(viewer, "motion: sine along (%g, %g, %g), amplitude %g m, period %g s, phase %g rad\n", (double)mo->direction[0], (double)mo->direction[1], (double)mo->direction[2], (double)mo->amplitude, (double)mo->period, (double)mo->phase));
    break;
  case MOTION_ROTATION:
    PetscCall(PetscViewerASCIIPrintf(viewer, "motion: rotation about (%g, %g, %g) through (%g, %g, %g) m, omega %g rad/s\n", (double)k[0], (double)k[1], (double)k[2], (double)c[0], (double)c[1], (double)c[2], (double)mo->omega));
    break;
  case MOTION_ROTATION_SINE:
    PetscCall(PetscViewerASCIIPrintf(viewer, "motion: rotation_sine about (%g, %g, %g) through (%g, %g, %g) m, omega amplitude %g rad/s, period %g s, phase %g rad\n", (double)k[0], (double)k[1], (double)k[2], (double)c[0], (double)c[1], (double)c[2], (double)mo->omega, (double)mo->period, (double)mo->phase));
    break;
  }
  PetscCall(PetscViewerASCIIPrintf(viewer, "        from t = %g s, ramp %g s\n", (double)mo->start, (double)mo->ramp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The law's scalar progress q(s) and its derivatives q' and q'' (see the top of the file):
// velocity and rotation: q = R(s), the integral of the ramp; the sine laws:
// q = r(s) (sin(w s + phase) - sin(phase)). Displacement or angle = a constant times q.
static void Progress(const Motion *mo, PetscReal s, PetscReal q[3])
{
  PetscReal r[3] = {1, 0, 0}, R = s - 0.5 * mo->ramp; // after the ramp: int_0^s r = s - ramp/2
  if (s < mo->ramp) {
    const PetscReal w = PETSC_PI / mo->ramp, sn = std::sin(0.5 * w * s);
    r[0] = sn * sn; // (1 - cos(w s))/2 without the cancellation near s = 0
    r[1] = 0.5 * w * std::sin(w * s);
    r[2] = 0.5 * w * w * std::cos(w * s);
    R    = 0.5 * (s - std::sin(w * s) / w);
  }
  if (mo->type == MOTION_VELOCITY || mo->type == MOTION_ROTATION) {
    q[0] = R;
    q[1] = r[0];
    q[2] = r[1];
  } else {
    const PetscReal w = 2 * PETSC_PI / mo->period, ph = w * s + mo->phase;
    const PetscReal S[3] = {std::sin(ph) - std::sin(mo->phase), w * std::cos(ph), -w * w * std::sin(ph)};
    q[0]                 = r[0] * S[0];
    q[1]                 = r[1] * S[0] + r[0] * S[1];
    q[2]                 = r[2] * S[0] + 2 * r[1] * S[1] + r[0] * S[2];
  }
}

void MotionEvaluate(const Motion *mo, const PetscReal x0[3], PetscReal t, PetscReal x[3], PetscReal v[3], PetscReal a[3])
{
  const PetscReal s = t - mo->start;
  PetscReal       q[3];

  for (PetscInt d = 0; d < 3; d++) {
    x[d] = x0[d];
    v[d] = a[d] = 0;
  }
  if (mo->type == MOTION_FLOATING) {
    if (mo->rigid) RigidEvaluate(mo->rigid, x0, x, v, a);
    return;
  }
  if (mo->type == MOTION_NONE || s < 0) return;
  Progress(mo, s, q);
  if (mo->type == MOTION_VELOCITY || mo->type == MOTION_SINE) {
    const PetscReal *D = mo->type == MOTION_VELOCITY ? mo->velocity : mo->direction;
    const PetscReal  A = mo->type == MOTION_VELOCITY ? 1 : mo->amplitude;
    for (PetscInt d = 0; d < 3; d++) {
      x[d] = x0[d] + A * D[d] * q[0];
      v[d] = A * D[d] * q[1];
      a[d] = A * D[d] * q[2];
    }
    return;
  }
  // Rodrigues: x0 - c = par + perp (along and across the axis k) turns by theta into
  // par + cos(theta) perp + sin(theta) k x perp; v = theta' k x (x - c) and
  // a = theta'' k x (x - c) - theta'^2 (the part of x - c across the axis). x is x0 plus the
  // displacement, with cos(theta) - 1 = -2 sin^2(theta/2), so that x = x0 exactly at theta = 0.
  const PetscReal  K = mo->type == MOTION_ROTATION ? mo->omega : mo->omega * mo->period / (2 * PETSC_PI);
  const PetscReal  th = K * q[0], w = K * q[1], alpha = K * q[2], c = std::cos(th), sn = std::sin(th), sh = std::sin(0.5 * th), cm1 = -2 * sh * sh;
  const PetscReal *k = mo->axis;
  PetscReal        r0[3], kx[3], perp[3];
  for (PetscInt d = 0; d < 3; d++) r0[d] = x0[d] - mo->center[d];
  const PetscReal along = k[0] * r0[0] + k[1] * r0[1] + k[2] * r0[2];
  kx[0]                 = k[1] * r0[2] - k[2] * r0[1];
  kx[1]                 = k[2] * r0[0] - k[0] * r0[2];
  kx[2]                 = k[0] * r0[1] - k[1] * r0[0];
  for (PetscInt d = 0; d < 3; d++) perp[d] = r0[d] - along * k[d];
  for (PetscInt d = 0; d < 3; d++) {
    const PetscReal across = c * perp[d] + sn * kx[d]; // turned perp
    const PetscReal tang   = c * kx[d] - sn * perp[d]; // k x turned perp
    x[d]                   = x0[d] + cm1 * perp[d] + sn * kx[d];
    v[d]                   = w * tang;
    a[d]                   = alpha * tang - w * w * across;
  }
}
