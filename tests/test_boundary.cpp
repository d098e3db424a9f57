// mDBC's corrected interpolation (boundary.h) against exact values, for each kernel:
//  1. first-order consistency: a linear density rho = a + b.x on fluid particles of a cube of
//     fluid (an irregular lattice: sites moved by up to 0.2 dp), is reproduced at wall particles
//     below a face, an edge and a corner of the cube (ghost nodes with one-, two- and
//     three-sided supports, offsets normal and diagonal) to round-off;
//  2. the Shepard fallback: with 3 fluid particles in reach of the ghost node the 4x4 system is
//     singular and the density is sum m W / sum V W, computed here by brute force;
//  3. with no fluid particle in reach, rho0.
//  4. the ghost-node offsets of the geometry (GeometryGhostOffset) at chosen wall points of a
//     hollow box with a lid (face, edge, corner), a solid box, a hollow cylinder (side, bottom,
//     rim), a solid sphere and a sloping bed, against the mirror images by hand (also with y
//     periodic: a box's y faces are then no surfaces); the offset of
//     a rotating wall turns with it, that of a translating one does not change.
// Prints the largest errors; exits non-zero if one is above its tolerance.
#include "sph/boundary.h"
#include "sph/geometry.h"
#include <random>
#include <vector>

struct Cloud {
  std::vector<PetscReal>  x, rho, m;
  std::vector<PetscInt>   kind;
  std::vector<PetscInt64> gid;
  void Add(const PetscReal p[3], PetscReal r, PetscReal mass, PetscInt k)
  {
    x.insert(x.end(), p, p + 3);
    rho.push_back(r);
    m.push_back(mass);
    kind.push_back(k);
    gid.push_back((PetscInt64)gid.size());
  }
};

// Sorted arrays and candidate lists for BoundaryExtrapolate.
struct Sorted {
  std::vector<PetscReal>      rho, V, dx, dy, dz, r2; // V = m/rho
  std::vector<KindCode>       kind;
  std::vector<NeighbourIndex> nb;
};

// The cloud binned; its rho, m/rho and kind in the cell list's order, room for the candidates.
static PetscErrorCode Bin(const Cloud &c, const Domain *dom, CellList *cl, Sorted &o)
{
  PetscFunctionBeginUser;
  const PetscInt n = (PetscInt)c.m.size();
  PetscCall(CellListBuild(cl, dom, 3, 3, n, c.x.data(), c.gid.data(), 0, NULL, NULL));
  const size_t nc = (size_t)CellListMaxCandidates(cl);
  o.nb.resize(nc);
  o.dx.resize(nc);
  o.dy.resize(nc);
  o.dz.resize(nc);
  o.r2.resize(nc);
  std::vector<PetscReal> &rho = o.rho, &V = o.V;
  std::vector<KindCode>  &kind = o.kind;
  rho.resize(n);
  V.resize(n);
  kind.resize(n);
  for (PetscInt s = 0; s < n; s++) {
    rho[s]  = c.rho[cl->order[s]];
    V[s]    = c.m[cl->order[s]] / rho[s];
    kind[s] = (KindCode)c.kind[cl->order[s]];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static BoundaryFit Extrapolate(const Physics *ph, const CellList *cl, const Domain *dom, Sorted &o, const PetscReal xb[3], const PetscReal off[3], PetscReal *rho_b)
{
  return BoundaryExtrapolate(ph, cl, dom, o.rho.data(), o.V.data(), o.kind.data(), xb, off, o.nb.data(), o.dx.data(), o.dy.data(), o.dz.data(), o.r2.data(), rho_b);
}

int main(int argc, char **argv)
{
  const PetscReal dp = 0.01, lo[3] = {-0.05, -0.05, -0.05}, hi[3] = {0.15, 0.15, 0.15};
  const PetscReal a = 1000, b[3] = {30, -20, 50}, m0 = 1000 * dp * dp * dp; // b [kg/m^4]: 0.5 kg/m^3 across a support
  PetscReal       worst_lin = 0, worst_shep = 0, worst_none = 0;
  PetscInt        bad = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  Domain dom;
  PetscCall(DomainSetFromOptions(PETSC_COMM_WORLD, 3, &dom));
  PetscCall(DomainCreate(PETSC_COMM_WORLD, lo, hi, 3 * dp, &dom));
  for (PetscInt kt = 0; kt < 3; kt++) {
    Physics ph;
    PetscCall(PetscMemzero(&ph, sizeof(ph)));
    ph.rho0 = a;
    PetscCall(KernelSetUp(&ph.kernel, (KernelType)kt, (kt == KERNEL_QUINTIC ? 1.0 : 1.2) * dp, 3));
    CellList cl;
    PetscCall(CellListCreate(&dom, 1, 1, &cl));
    Sorted so;

    // 1. Fluid in [0, 8 dp]^3, sites moved at random; walls below it are not fluid and must not count.
    Cloud                                  c;
    std::mt19937_64                        gen(42 + kt);
    std::uniform_real_distribution<double> U(-0.2, 0.2);
    for (PetscInt k = -3; k < 8; k++)
      for (PetscInt j = -3; j < 8; j++)
        for (PetscInt i = -3; i < 8; i++) {
          PetscReal      p[3]  = {(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp};
          const PetscBool fluid = (PetscBool)(i >= 0 && j >= 0 && k >= 0);
          if (fluid)
            for (PetscInt d = 0; d < 3; d++) p[d] += U(gen) * dp;
          c.Add(p, fluid ? a + b[0] * p[0] + b[1] * p[1] + b[2] * p[2] : 2 * a, m0, fluid ? KIND_FLUID : KIND_WALL);
        }
    PetscCall(Bin(c, &dom, &cl, so));
    // Walls under the middle of the bottom face, under an edge, at the corner, 1 and 2 layers deep.
    const PetscReal walls[][3] = {{4.5, 4.5, -0.5}, {4.5, 4.5, -1.5}, {-0.5, 4.5, -0.5}, {-1.5, 4.5, -0.5}, {-0.5, -0.5, -0.5}, {-1.5, -0.5, -1.5}};
    for (const auto &w : walls) {
      PetscReal xb[3], off[3], rb;
      for (PetscInt d = 0; d < 3; d++) {
        xb[d]  = w[d] * dp;
        off[d] = w[d] < 0 ? -2 * xb[d] : 0; // the mirror image across the cube's faces
      }
      const BoundaryFit fit = Extrapolate(&ph, &cl, &dom, so, xb, off, &rb);
      const PetscReal   err = std::fabs(rb - (a + b[0] * xb[0] + b[1] * xb[1] + b[2] * xb[2])) / a;
      worst_lin             = PetscMax(worst_lin, err);
      if (fit != BOUNDARY_FIT_LINEAR || err > 1e-12) {
        bad++;
        PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s: wall at (%g, %g, %g) dp: fit %d, relative error %.3e\n", KernelTypes[kt], (double)w[0], (double)w[1], (double)w[2], (int)fit, (double)err));
      }
    }

    // 2. Three fluid particles near the ghost node: Shepard, against the sums by hand.
    Cloud           c3;
    const PetscReal xb[3] = {0.05, 0.05, -0.5 * dp}, off[3] = {0, 0, dp}, xg[3] = {0.05, 0.05, 0.5 * dp};
    const PetscReal f3[3][3] = {{0.05, 0.05, 0.5 * dp}, {0.05 + dp, 0.05, 0.5 * dp}, {0.05, 0.05 + dp, 1.5 * dp}}, r3[3] = {1001, 1003, 998};
    PetscReal       sm = 0, sv = 0;
    for (PetscInt q = 0; q < 3; q++) {
      c3.Add(f3[q], r3[q], m0, KIND_FLUID);
      const PetscReal r = std::sqrt(PetscSqr(xg[0] - f3[q][0]) + PetscSqr(xg[1] - f3[q][1]) + PetscSqr(xg[2] - f3[q][2])), W = KernelW(&ph.kernel, r);
      sm += m0 * W;
      sv += m0 / r3[q] * W;
    }
    PetscCall(Bin(c3, &dom, &cl, so));
    PetscReal         rs;
    const BoundaryFit fs  = Extrapolate(&ph, &cl, &dom, so, xb, off, &rs);
    const PetscReal   es  = std::fabs(rs - sm / sv) / a;
    worst_shep            = PetscMax(worst_shep, es);
    if (fs != BOUNDARY_FIT_SHEPARD || es > 1e-14) {
      bad++;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s: 3 neighbours: fit %d, density %.12g, Shepard %.12g\n", KernelTypes[kt], (int)fs, (double)rs, (double)(sm / sv)));
    }

    // 3. The only fluid particle beyond the support: rho0.
    Cloud           c0;
    const PetscReal far[3] = {0.05, 0.05, 0.5 * dp + 1.01 * ph.kernel.support};
    c0.Add(far, 1005, m0, KIND_FLUID);
    PetscCall(Bin(c0, &dom, &cl, so));
    PetscReal         rn;
    const BoundaryFit fn = Extrapolate(&ph, &cl, &dom, so, xb, off, &rn);
    worst_none           = PetscMax(worst_none, std::fabs(rn - a));
    if (fn != BOUNDARY_FIT_NONE || rn != a) {
      bad++;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kernel %s: no fluid in reach: fit %d, density %g\n", KernelTypes[kt], (int)fn, (double)rn));
    }
    PetscCall(CellListDestroy(&cl));
  }
  // 4. Offsets: objects side by side along x (dp = 0.1), each point with its mirror image.
  PetscCall(PetscOptionsInsertString(NULL, "-sph_dp 0.1 -sph_objects hb,sb,cy,sp,bed,water -hb_shape box -hb_kind wall -hb_hollow true -hb_lid true -hb_box 0,0,0,1,1,1 "
                                           "-sb_shape box -sb_kind wall -sb_box 3,0,0,4,1,1 -cy_shape cylinder -cy_kind wall -cy_hollow true -cy_center 6,0.5,0 -cy_axis 0,0,1 -cy_radius 0.5 -cy_length 1 "
                                           "-sp_shape sphere -sp_kind wall -sp_center 9,0.5,0.5 -sp_radius 0.5 -bed_shape bathymetry -bed_region 11,0,13,1 -bed_profile slope -bed_z0 0 -bed_slope_start 11 -bed_slope_angle 30 "
                                           "-water_shape box -water_kind fluid -water_box 0.2,0.2,0.2,0.8,0.8,0.8"));
  Geometry geo;
  PetscCall(GeometrySetFromOptions(PETSC_COMM_WORLD, 3, &geo));
  const PetscReal s30 = 0.5, c30 = std::sqrt(3.0) / 2, zb = 2 * std::tan(PETSC_PI / 6) - 0.1; // a bed point 0.1 below the slope at x = 13
  const PetscBool none[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE}, per_y[3] = {PETSC_FALSE, PETSC_TRUE, PETSC_FALSE};
  // Last two: periodic along y, a box's y faces are seams; the solid box's point next to one
  // takes the nearest other face, the hollow box's edge point the x face alone.
  const struct {
    PetscInt         group;
    PetscReal        x[3], off[3];
    const PetscBool *periodic;
  } cases[] = {
    {0, {-0.05, 0.5, 0.5}, {0.1, 0, 0}, none},          {0, {0.5, 1.15, 0.5}, {0, -0.3, 0}, none},    {0, {-0.05, -0.05, 0.5}, {0.1, 0.1, 0}, none},
    {0, {1.15, -0.05, 1.25}, {-0.3, 0.1, -0.5}, none},   {1, {3.1, 0.5, 0.5}, {-0.2, 0, 0}, none},     {1, {3.5, 0.5, 0.95}, {0, 0, 0.1}, none},
    {2, {6.65, 0.5, 0.5}, {-0.3, 0, 0}, none},           {2, {6, 0.5, -0.05}, {0, 0, 0.1}, none},      {2, {6, 1.15, -0.15}, {0, -0.3, 0.3}, none},
    {3, {9, 0.5, 0.8}, {0, 0, 0.4}, none},               {3, {9.15, 0.7, 0.5}, {0.3, 0.4, 0}, none},   {4, {13, 0.5, zb}, {-2 * 0.1 * c30 * s30, 0, 2 * 0.1 * c30 * c30}, none},
    {1, {3.2, 0.05, 0.9}, {0, 0, 0.2}, per_y},           {0, {-0.05, -0.05, 0.5}, {0.1, 0, 0}, per_y},
  };
  PetscReal worst_off = 0;
  for (const auto &k : cases) {
    PetscReal off[3], e = 0;
    GeometryGhostOffset(&geo, k.group, k.periodic, k.x, off);
    for (PetscInt d = 0; d < 3; d++) e = PetscMax(e, std::fabs(off[d] - k.off[d]));
    worst_off = PetscMax(worst_off, e);
    if (e > 1e-12) {
      bad++;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "object %s at (%g, %g, %g)%s: offset (%g, %g, %g), expected (%g, %g, %g)\n", geo.obj[k.group].name, (double)k.x[0], (double)k.x[1], (double)k.x[2], k.periodic == per_y ? ", periodic along y" : "", (double)off[0], (double)off[1], (double)off[2], (double)k.off[0], (double)k.off[1], (double)k.off[2]));
    }
  }
  // 5. A wall turning at omega about the z axis through (1, 0, 0): at t the offset (0.1, 0, 0)
  // is turned by omega t; a sine translation leaves it.
  Motion rot, sine;
  PetscCall(PetscMemzero(&rot, sizeof(rot)));
  PetscCall(PetscMemzero(&sine, sizeof(sine)));
  rot.type      = MOTION_ROTATION;
  rot.center[0] = 1;
  rot.axis[2]   = 1;
  rot.omega     = 2;
  sine.type         = MOTION_SINE;
  sine.direction[0] = 1;
  sine.amplitude    = 0.05;
  sine.period       = 1;
  const PetscReal x0[3] = {0.5, 0.2, 0.3}, off0[3] = {0.1, 0, 0}, tr = 0.3;
  PetscReal       offr[3], offs[3];
  BoundaryOffsetAt(&rot, x0, off0, tr, offr);
  BoundaryOffsetAt(&sine, x0, off0, tr, offs);
  const PetscReal e_rot = PetscMax(std::fabs(offr[0] - 0.1 * std::cos(2 * tr)), PetscMax(std::fabs(offr[1] - 0.1 * std::sin(2 * tr)), std::fabs(offr[2])));
  const PetscReal e_sin = PetscMax(std::fabs(offs[0] - 0.1), PetscMax(std::fabs(offs[1]), std::fabs(offs[2])));
  worst_off             = PetscMax(worst_off, PetscMax(e_rot, e_sin));
  if (e_rot > 1e-12 || e_sin > 1e-12) {
    bad++;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "moving walls: offset turned (%g, %g, %g), translated (%g, %g, %g)\n", (double)offr[0], (double)offr[1], (double)offr[2], (double)offs[0], (double)offs[1], (double)offs[2]));
  }
  PetscCall(GeometryDestroy(&geo));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "ghost-node offsets of box, cylinder, sphere and bed walls, turned and translated: largest error %.3e m (at most 1e-12)\n", (double)worst_off));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "linear density at face, edge and corner walls: largest relative error %.3e (at most 1e-12); Shepard fallback: %.3e (at most 1e-14); no fluid: |rho - rho0| = %g; %s\n", (double)worst_lin, (double)worst_shep, (double)worst_none, bad ? "FAIL" : "ok"));
  PetscCall(DomainDestroy(&dom));
  PetscCall(PetscFinalize());
  return bad ? 1 : 0;
}
