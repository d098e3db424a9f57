#pragma once
// The two-stage Runge-Kutta scheme of docs/model.md [15] as a PETSc TS type, -ts_type sphrk2
// (the default): with theta = -sph_rk_theta,
//
//   V* = V + dt/(2 theta) F(V),   V' = V + dt ((1 - theta) F(V) + theta F(V*))
//
// held in two state vectors where TS RK holds five: the solution V and one that holds F(V), then
// V* (V takes its first-stage share (1 - theta) dt F(V) as V* is formed), then F(V*). The RHS
// function is called in place for F(V*), so it must read all of its input before it writes its
// output (sph's gathers the state into its own arrays first). The scheme is that of
// -ts_type rk -ts_rk_type theta, to round-off.
#include <petscts.h>
#include "sph/compat.h"

#define TSSPHRK2 "sphrk2"

PetscErrorCode TSRegisterSPHRK2(void);
// theta in [1/2, 1]: 1/2 Heun's method, 1 the midpoint method.
PetscErrorCode TSSPHRK2SetTheta(TS ts, PetscReal theta);
