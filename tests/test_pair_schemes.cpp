// The pair terms of the low-noise schemes and of the loads, against their formulas:
//   1. the Riemann solver's dissipation [17]: zero for receding pairs, du min(eta du, c)/rho_ij for
//      approaching ones (the limiter's two branches), opposite pair forces;
//   2. the particle shifting [18] on a lattice: no shift and div r = 3 inside it, a displaced
//      particle shifted back towards its site, a surface particle shifted only normal to grad C;
//   3. PairLoad: its pressure and viscous parts add up to the momentum of PairInteraction;
//   4. the wall friction factor [26]: Pi_ij against a wall without the tangential part of v_ij at
//      f = 0, half of it at f = 1/2 (beta = 0), the normal approach whole, and the wall's PairLoad
//      opposite to the fluid particle's force.
#include "sph/physics.h"
#include <cmath>
#include <vector>

static PetscInt fails = 0;

static PetscErrorCode Report(PetscBool ok, const char *what)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  %-110s %s\n", what, ok ? "ok" : "FAIL"));
  fails += !ok;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SetUp(Physics *ph, DissipationType dis, PetscReal dp, PetscReal hdp, PetscReal shift)
{
  PetscFunctionBeginUser;
  PhysicsDefaults(ph);
  ph->kernel.type = KERNEL_WENDLAND;
  ph->dissipation = dis;
  ph->shift_coef  = shift;
  ph->c0          = 10;
  PetscCall(PhysicsSetUp(PETSC_COMM_SELF, ph, hdp * dp, dp, 1.0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// 1. Two particles at rest density, approaching or receding along their line of centres.
static PetscErrorCode TestRiemann(void)
{
  Physics         ph;
  const PetscReal dp = 0.01, rho = 1000, m = rho * dp * dp * dp, dx[3] = {0.6 * dp, 0.8 * dp, 0}, r = dp, e[3] = {0.6, 0.8, 0};
  char            msg[256];

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Riemann dissipation (-sph_dissipation riemann, eta %g), a pair 1 dp apart, c0 = 10 m/s:\n", 3.0));
  PetscCall(SetUp(&ph, DISSIPATION_RIEMANN, dp, 1.4, 0));
  const PairParticle a = PairParticleOf(rho, 0, ph.c0, m), b = a;
  // acc = -m (P_i + P_j + Pi) F dx with p = 0: Pi = -acc / (m F dx)
  const PetscReal F = KernelF(&ph.kernel, r);
  for (PetscReal du : {-0.5, 0.05, 0.5, 5.0}) { // along -e: approaching for du > 0
    const PetscReal dv[3] = {-du * e[0], -du * e[1], -du * e[2]};
    PairSum         s     = PairSum{};
    PairInteractionOf<KERNEL_WENDLAND, false, PAIR_RIEMANN>(&ph, dx, r, dv, a, b, PairNoNormal, PETSC_TRUE, &s);
    const PetscReal pi   = -s.acc[0] / (m * F * dx[0]);
    const PetscReal dur  = du * r * r / (r * r + ph.eta2); // regularised as mu
    const PetscReal want = du > 0 ? dur * PetscMin(ph.riemann_eta * dur, ph.c0) / rho : 0;
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "approach speed %+5.2f m/s: Pi = %.6e, du min(eta du, c)/rho = %.6e", (double)du, (double)pi, (double)want));
    PetscCall(Report((PetscBool)(std::fabs(pi - want) <= 1e-12 * PetscMax(std::fabs(want), 1e-12)), msg));
  }
  // Opposite forces for unequal particles.
  const PetscReal dv[3] = {-0.3, -0.1, 0.2}, dxm[3] = {-dx[0], -dx[1], -dx[2]}, dvm[3] = {0.3, 0.1, -0.2};
  const PairParticle ai = PairParticleOf(1003, 40, 10.1, 1.1 * m), bj = PairParticleOf(995, -20, 9.9, 0.9 * m);
  PairSum            si = PairSum{}, sj = PairSum{};
  PairInteractionOf<KERNEL_WENDLAND, false, PAIR_RIEMANN>(&ph, dx, r, dv, ai, bj, PairNoNormal, PETSC_TRUE, &si);
  PairInteractionOf<KERNEL_WENDLAND, false, PAIR_RIEMANN>(&ph, dxm, r, dvm, bj, ai, PairNoNormal, PETSC_TRUE, &sj);
  PetscReal err = 0, mag = 0;
  for (PetscInt d = 0; d < 3; d++) {
    err = PetscMax(err, std::fabs(ai.m * si.acc[d] + bj.m * sj.acc[d]));
    mag = PetscMax(mag, std::fabs(ai.m * si.acc[d]));
  }
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "pair forces opposite (rho_i != rho_j, m_i != m_j): |m_i a_i + m_j a_j| / |m_i a_i| = %.1e", (double)(err / mag)));
  PetscCall(Report((PetscBool)(err / mag < 1e-14), msg));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The shifting sums of a particle at x over a lattice of n^3 sites of spacing dp from the origin
// (z <= ztop only) but its own site, (n/2, n/2, n/2) dp.
static PairSum ShiftSums(const Physics *ph, PetscReal dp, PetscInt n, PetscReal ztop, const PetscReal x[3])
{
  PairSum            s = PairSum{};
  const PairParticle a = PairParticleOf(1000, 0, ph->c0, 1000 * dp * dp * dp);
  for (PetscInt k = 0; k < n; k++)
    for (PetscInt j = 0; j < n; j++)
      for (PetscInt i = 0; i < n; i++) {
        const PetscReal y[3] = {i * dp, j * dp, k * dp}, dx[3] = {x[0] - y[0], x[1] - y[1], x[2] - y[2]}, dv[3] = {0, 0, 0};
        const PetscReal r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
        if (y[2] > ztop || (i == n / 2 && j == n / 2 && k == n / 2) || r >= ph->kernel.support) continue;
        PairInteractionOf<KERNEL_WENDLAND, false, PAIR_SHIFT>(ph, dx, r, dv, a, a, PairNoNormal, PETSC_TRUE, &s);
      }
  return s;
}

// 2. Shifting: u = 1 m/s, A = 2, a lattice 15 dp wide.
static PetscErrorCode TestShifting(void)
{
  Physics         ph;
  const PetscReal dp = 0.01, mid = 7 * dp;
  const PetscInt  n = 15;
  PetscReal       du[3];
  char            msg[256];

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particle shifting (-sph_shifting 2, Wendland C2 at h = 1.4 dp), flow speed 1 m/s:\n"));
  PetscCall(SetUp(&ph, DISSIPATION_MONAGHAN, dp, 1.4, 2));
  const PetscReal site[3] = {mid, mid, mid};
  PairSum         s       = ShiftSums(&ph, dp, n, 1, site);
  PhysicsShiftingVelocity(&ph, 1.0, s, du);
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "at a lattice site inside: |du| = %.1e m/s, div r = %.4f (3 in the continuum)", (double)std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]), (double)s.divr));
  PetscCall(Report((PetscBool)(std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]) < 1e-12 && std::fabs(s.divr - 3) < 0.03), msg));
  const PetscReal off[3] = {mid + 0.1 * dp, mid, mid};
  s                      = ShiftSums(&ph, dp, n, 1, off);
  PhysicsShiftingVelocity(&ph, 1.0, s, du);
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "displaced by 0.1 dp along x: du = (%.3e, %.1e, %.1e) m/s, back towards its site", (double)du[0], (double)du[1], (double)du[2]));
  PetscCall(Report((PetscBool)(du[0] < 0 && std::fabs(du[1]) < 1e-12 && std::fabs(du[2]) < 1e-12), msg));
  const PetscReal top[3] = {mid + 0.1 * dp, mid, mid}; // in the top layer of a lattice cut at z = mid
  s                      = ShiftSums(&ph, dp, n, mid + 1e-9, top);
  PhysicsShiftingVelocity(&ph, 1.0, s, du);
  const PetscReal gl = std::sqrt(s.gradc[0] * s.gradc[0] + s.gradc[1] * s.gradc[1] + s.gradc[2] * s.gradc[2]);
  const PetscReal un = -ph.shift_coef * ph.kernel.h * (s.shift[0] * s.gradc[0] + s.shift[1] * s.gradc[1] + s.shift[2] * s.gradc[2]) / gl; // unprojected, along grad C
  const PetscReal dn = (du[0] * s.gradc[0] + du[1] * s.gradc[1] + du[2] * s.gradc[2]) / gl;
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "in the surface layer, displaced along x: div r = %.3f, du = (%.3e, %.1e, %.1e) m/s; along grad C %.1e (unprojected %.3e)", (double)s.divr, (double)du[0], (double)du[1], (double)du[2], (double)dn, (double)un));
  PetscCall(Report((PetscBool)(s.divr > 1 && s.divr < 2.5 && du[0] < 0 && std::fabs(dn) < 1e-12 * std::fabs(un) + 1e-15), msg));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// 3. PairLoad against PairInteraction, for both dissipations and the laminar viscosity.
static PetscErrorCode TestLoad(void)
{
  const PetscReal dp = 0.01, dx[3] = {0.4 * dp, -0.7 * dp, 0.5 * dp}, dv[3] = {-0.4, 0.2, 0.3};
  const PetscReal r  = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
  char            msg[256];

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "PairLoad (the loads on walls) against the momentum of the pair interaction:\n"));
  for (DissipationType dis : {DISSIPATION_MONAGHAN, DISSIPATION_RIEMANN}) {
    Physics ph;
    PetscCall(SetUp(&ph, dis, dp, 1.4, 0));
    ph.nu4 = 4e-6;
    PairSum   s = PairSum{};
    PetscReal pres[3] = {0, 0, 0}, visc[3] = {0, 0, 0}, err = 0, mag = 0;
    PairInteraction(&ph, dx, r, dv, 1002, 998, 30, -10, 10.1, 9.9, 1.1e-3, PETSC_TRUE, &s);
    PairLoad(&ph, dx, r, dv, PairParticleOf(1002, 30, 10.1, 0), PairParticleOf(998, -10, 9.9, 1.1e-3), PairNoNormal, pres, visc);
    for (PetscInt d = 0; d < 3; d++) {
      err = PetscMax(err, std::fabs(pres[d] + visc[d] - s.acc[d]));
      mag = PetscMax(mag, std::fabs(s.acc[d]));
    }
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "%s: |pressure + viscous - acc| / |acc| = %.1e, viscous part %.3e of it", DissipationTypes[dis], (double)(err / mag), (double)(std::sqrt(visc[0] * visc[0] + visc[1] * visc[1] + visc[2] * visc[2]) / mag)));
    PetscCall(Report((PetscBool)(err / mag < 1e-13 && visc[0] != 0), msg));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// 4. A fluid particle i at x_j + dx over a floor particle j of normal n = +z, both at p = 0 so
// that the pair force is Pi_ij's alone.
static PetscErrorCode TestWallFriction(void)
{
  const PetscReal dp = 0.01, rho = 1000, m = rho * dp * dp * dp, dx[3] = {0.6 * dp, 0, 0.8 * dp}, r = dp, n[3] = {0, 0, 1};
  const PetscReal dxm[3] = {-dx[0], -dx[1], -dx[2]};
  char            msg[256];
  Physics         ph;

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Wall friction (-sph_wall_friction f): a fluid particle 1 dp from a floor particle, p = 0:\n"));
  PetscCall(SetUp(&ph, DISSIPATION_MONAGHAN, dp, 1.4, 0));
  const PairParticle a = PairParticleOf(rho, 0, ph.c0, 0), b = PairParticleOf(rho, 0, ph.c0, m);
  const PetscReal    slide[3] = {-1, 0, 0}, fall[3] = {0, 0, -1};
  PairSum            full = PairSum{}, fullfall = PairSum{};
  PairInteractionOf<KERNEL_WENDLAND, false, 0>(&ph, dx, r, slide, a, b, PairNoNormal, PETSC_FALSE, &full);
  PairInteractionOf<KERNEL_WENDLAND, false, 0>(&ph, dx, r, fall, a, b, PairNoNormal, PETSC_FALSE, &fullfall);
  for (PetscReal f : {0.0, 0.5}) {
    ph.wall_friction = f;
    PairSum sl = PairSum{}, fa = PairSum{};
    PairInteractionOf<KERNEL_WENDLAND, false, PAIR_WALL_SLIP>(&ph, dx, r, slide, a, b, n, PETSC_FALSE, &sl);
    PairInteractionOf<KERNEL_WENDLAND, false, PAIR_WALL_SLIP>(&ph, dx, r, fall, a, b, n, PETSC_FALSE, &fa);
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "f = %.1f, sliding along the floor: a_x = %.6e, f times that at f = 1 %.6e", (double)f, (double)sl.acc[0], (double)(f * full.acc[0])));
    PetscCall(Report((PetscBool)(full.acc[0] != 0 && std::fabs(sl.acc[0] - f * full.acc[0]) <= 1e-14 * std::fabs(full.acc[0])), msg));
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "f = %.1f, falling onto the floor: a_z = %.6e, as at f = 1 %.6e", (double)f, (double)fa.acc[2], (double)fullfall.acc[2]));
    PetscCall(Report((PetscBool)(fullfall.acc[2] != 0 && fa.acc[2] == fullfall.acc[2] && sl.drho == full.drho), msg));
    // The floor particle's load from the fluid particle (its own normal), against the fluid's force.
    const PetscReal dv[3] = {-0.7, 0.2, -0.4}, dvm[3] = {0.7, -0.2, 0.4};
    const PairParticle wi = PairParticleOf(1004, 50, 10.2, 1.2 * m), fj = PairParticleOf(997, -15, 9.8, 0.9 * m);
    PairSum   fl = PairSum{};
    PetscReal pres[3] = {0, 0, 0}, visc[3] = {0, 0, 0}, err = 0, mag = 0;
    PairInteractionOf<KERNEL_WENDLAND, false, PAIR_WALL_SLIP>(&ph, dx, r, dv, fj, wi, n, PETSC_FALSE, &fl);
    PairLoad(&ph, dxm, r, dvm, wi, fj, n, pres, visc);
    for (PetscInt d = 0; d < 3; d++) {
      err = PetscMax(err, std::fabs(fj.m * fl.acc[d] + wi.m * (pres[d] + visc[d])));
      mag = PetscMax(mag, std::fabs(fj.m * fl.acc[d]));
    }
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "f = %.1f: the wall's load opposite to the fluid particle's force, |m_i a_i + m_j a_j| / |m_i a_i| = %.1e", (double)f, (double)(err / mag)));
    PetscCall(Report((PetscBool)(err / mag < 1e-14), msg));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(TestRiemann());
  PetscCall(TestShifting());
  PetscCall(TestLoad());
  PetscCall(TestWallFriction());
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", fails ? "FAILED" : "all checks passed"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
