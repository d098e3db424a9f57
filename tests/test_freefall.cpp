// A cube of fluid in free fall (no walls): internal forces cancel, so its centre of mass must
// follow z0 - g t^2/2. With the central gravity on and every particle inside its r_min, the
// body force is linear, g - omega^2 (x - c) with omega^2 = G/r_min^3, and the centre of mass,
// from rest, follows z_e + (z0 - z_e) cos(omega t), z_e = c_z + g_z/omega^2 (a smooth problem
// that no scheme here integrates exactly). With a damping zone and every particle where its
// rate is sigma_max (bodyforce.h), the drag is -sigma v and the centre of mass, from rest, falls
// |g|/sigma (t - (1 - exp(-sigma t))/sigma) (smooth too). Runs with -sph_dt dt and dt/2 under the
// TS chosen on the command line.
//   -test_exact: the scheme integrates constant acceleration exactly (two-stage RK, Verlet):
//                the error must be at round-off level (below 1e-10 of the drop);
//   otherwise:   the fitted order log2(err(dt)/err(dt/2)) must be -test_order within 0.1.
#include "sph/sim.h"
#include "sph/log.h"

// The centre of mass' z, the largest distance of a particle from the central point and the
// least damping rate on a particle.
static PetscErrorCode CentreOfMassZ(Sim *sim, PetscReal *zc, PetscReal *rmax, PetscReal *sigmin)
{
  const PetscReal *u;
  PetscReal        loc[2] = {0, 0}, glob[2], r2 = 0, sig = PETSC_MAX_REAL;

  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(sim->st.U, &u));
  for (PetscInt i = 0; i < sim->st.n; i++)
    if (sim->st.kind[i] == KIND_FLUID) {
      PetscReal x[3];
      StateVecGet(sim->st.lay.dim, &u[sim->st.lay.dof * i], x);
      loc[0] += sim->st.m[i] * x[2];
      loc[1] += sim->st.m[i];
      PetscReal d2 = 0;
      for (PetscInt d = 0; d < 3; d++) d2 += PetscSqr(x[d] - sim->bf.c[d]);
      r2  = PetscMax(r2, d2);
      sig = PetscMin(sig, BodyForceDamping(&sim->bf, x));
    }
  PetscCall(VecRestoreArrayRead(sim->st.U, &u));
  PetscCall(MPIU_Allreduce(loc, glob, 2, MPIU_REAL, MPI_SUM, sim->comm));
  PetscCall(MPIU_Allreduce(&r2, rmax, 1, MPIU_REAL, MPI_MAX, sim->comm));
  PetscCall(MPIU_Allreduce(&sig, sigmin, 1, MPIU_REAL, MPI_MIN, sim->comm));
  *rmax = std::sqrt(*rmax);
  *zc   = glob[0] / glob[1];
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The damping rate along the zone, from the option's two points: 0 before x0, sigma_max s^2 at
// s = 1/2 (a quarter), sigma_max at x1 and beyond.
static PetscErrorCode CheckDampingProfile(const BodyForceParams *bf, PetscBool *ok)
{
  PetscReal zone[6], x[3];
  PetscInt  n = 6;
  const PetscReal s[] = {-1, 0, 0.5, 1, 2}, expect[] = {0, 0, 0.25, 1, 1};

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-sph_damping_zone", zone, &n, NULL));
  *ok = PETSC_TRUE;
  for (PetscInt j = 0; j < 5; j++) {
    for (PetscInt d = 0; d < 3; d++) x[d] = zone[d] + s[j] * (zone[3 + d] - zone[d]);
    const PetscReal sg = BodyForceDamping(bf, x);
    const PetscBool good = (PetscBool)(std::fabs(sg - expect[j] * bf->damp_rate) <= 1e-12 * bf->damp_rate);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "damping rate at s = %g along the zone: %g 1/s, expected %g  %s\n", (double)s[j], (double)sg, (double)(expect[j] * bf->damp_rate), good ? "ok" : "FAIL"));
    *ok = (PetscBool)(*ok && good);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscReal dt = 1e-4, order = 1, err[2], drop = 0;
  PetscBool exact = PETSC_FALSE, linear = PETSC_TRUE, profile = PETSC_TRUE;
  char      buf[64];

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(SphLogRegister());
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-test_dt", &dt, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-test_order", &order, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-test_exact", &exact, NULL));
  for (PetscInt k = 0; k < 2; k++) {
    Sim       sim;
    PetscReal z0, z1, t, r0, r1, s0, s1;
    PetscCall(PetscSNPrintf(buf, sizeof(buf), "%.17g", (double)(dt / (1 << k))));
    PetscCall(PetscOptionsSetValue(NULL, "-sph_dt", buf));
    PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
    if (k == 0 && sim.bf.damp_rate > 0) PetscCall(CheckDampingProfile(&sim.bf, &profile));
    PetscCall(CentreOfMassZ(&sim, &z0, &r0, &s0));
    PetscCall(SimRun(&sim));
    PetscCall(CentreOfMassZ(&sim, &z1, &r1, &s1));
    PetscCall(TSGetTime(sim.ts, &t));
    if (sim.bf.G > 0) {
      const PetscReal w2 = sim.bf.G / PetscPowRealInt(sim.bf.rmin, 3), ze = sim.bf.c[2] + sim.ph.g[2] / w2;
      drop   = z0 - (ze + (z0 - ze) * std::cos(std::sqrt(w2) * t));
      linear = (PetscBool)(linear && PetscMax(r0, r1) < sim.bf.rmin); // checked at both ends of the run
    } else if (sim.bf.damp_rate > 0) {
      const PetscReal sg = sim.bf.damp_rate;
      drop   = -sim.ph.g[2] / sg * (t - (1 - std::exp(-sg * t)) / sg);
      linear = (PetscBool)(linear && PetscMin(s0, s1) == sg); // every particle at the full rate
    } else drop = -0.5 * sim.ph.g[2] * t * t;
    err[k] = std::fabs(z1 - (z0 - drop));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dt = %s s: centre of mass fell %.12g m in %g s, exact %.12g m, error %.3e m\n", buf, (double)(z0 - z1), (double)t, (double)drop, (double)err[k]));
    PetscCall(SimDestroy(&sim));
  }
  PetscBool ok;
  if (!profile) ok = PETSC_FALSE;
  else if (!linear) {
    ok = PETSC_FALSE;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "a particle is outside r_min, where the central gravity is not linear, or short of the damping zone's full rate  FAIL\n"));
  } else if (exact) {
    ok = (PetscBool)(err[0] < 1e-10 * drop && err[1] < 1e-10 * drop);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "error relative to the drop: %.3e, %.3e (round-off level expected)  %s\n", (double)(err[0] / drop), (double)(err[1] / drop), ok ? "ok" : "FAIL"));
  } else {
    const PetscReal p = std::log2(err[0] / err[1]);
    ok                = (PetscBool)(std::fabs(p - order) < 0.1);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "fitted order %.4f (expected %g)  %s\n", (double)p, (double)order, ok ? "ok" : "FAIL"));
  }
  PetscCall(PetscFinalize());
  return ok ? 0 : 1;
}
