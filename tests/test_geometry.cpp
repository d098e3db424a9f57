// Geometry objects and motion laws. -test_case selects:
//   shapes   every shape (solid/hollow box, cylinder, sphere; bathymetry flat/slope/step) makes
//            N particles with |N dp^3 - V| <= A dp (V, A: the volume and surface area of what
//            it fills), global ids 0..N-1 each once, on any rank count;
//   shapes2d the same in 2D (-sph_dim 2: rectangles, circles, beds z(x)): |N dp^2 - A| <= P dp
//            (A, P: the area and perimeter), every particle at y = 0;
//   overlap  a fluid box overlapping a solid sphere, a hollow tank and a slope bed: no fluid
//            particle within dp/2 of a wall particle, walls carved sites out of the fluid, and
//            the particles (by global id) equal those made on rank 0 alone;
//   bedfile  a bed read from a file equals the built-in slope and step it samples;
//   default  no -sph_objects: the built-in dam break equals the seed's tank and column loops;
//   motion   each law: x(start) = x0, at rest before start, central differences of x give v
//            and of v give a, rotations keep |x - center| and the axial component;
//   domain   GeometryCheckDomain on -sph_domain (for expect.py --fail: an object outside it).
#include "geometry_cases.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

static PetscErrorCode TestShapes(MPI_Comm comm)
{
  const double           dp = 0.01, pi = PETSC_PI;
  std::vector<ShapeCase> cases;
  const std::string D = "-sph_dp 0.01 -sph_objects s,f ";
  // A small fluid sphere inside or beside each wall object, as a case needs fluid.
  auto fluid = [](const char *c) { return std::string(" -f_shape sphere -f_kind fluid -f_radius 0.02 -f_center ") + c; };
  { // solid box, faces off the lattice planes
    const double l[3] = {0.2017, 0.1013, 0.151};
    cases.push_back({"solid box (fluid)", "-sph_dp 0.01 -sph_objects s -s_shape box -s_kind fluid -s_box 0.003,0.002,0.001,0.2047,0.1033,0.1521", l[0] * l[1] * l[2], 2 * (l[0] * l[1] + l[1] * l[2] + l[0] * l[2])});
  }
  for (int lid = 0; lid < 2; lid++) { // hollow box: inner 0.2 x 0.1 x 0.15, 3 layers
    const double a = 0.2, b = 0.1, c = 0.15, t = 3 * dp, C = c + (lid ? 2 : 1) * t;
    const double V = (a + 2 * t) * (b + 2 * t) * C - a * b * c;
    const double outer = 2 * ((a + 2 * t) * (b + 2 * t) + (a + 2 * t) * C + (b + 2 * t) * C) - (lid ? 0 : (a + 2 * t) * (b + 2 * t));
    const double inner = 2 * (a * b + a * c + b * c) - (lid ? 0 : a * b);
    const double rim   = lid ? 0 : (a + 2 * t) * (b + 2 * t) - a * b;
    cases.push_back({lid ? "hollow box with lid (wall)" : "hollow box, open top (wall)", D + "-s_shape box -s_kind wall -s_hollow true -s_box 0,0,0,0.2,0.1,0.15 -s_lid " + (lid ? "true" : "false") + fluid("0.1,0.05,0.07"), V, outer + inner + rim});
  }
  { // solid cylinders: along z, and tilted along (1,1,1)
    const double R = 0.083, L = 0.157;
    cases.push_back({"solid cylinder along z (fluid)", "-sph_dp 0.01 -sph_objects s -s_shape cylinder -s_kind fluid -s_center 0.1,0.1,0.003 -s_radius 0.083 -s_length 0.157", pi * R * R * L, 2 * pi * R * L + 2 * pi * R * R});
    cases.push_back({"solid cylinder along (1,1,1) (fluid)", "-sph_dp 0.01 -sph_objects s -s_shape cylinder -s_kind fluid -s_center 0.05,0.05,0.05 -s_axis 1,1,1 -s_radius 0.083 -s_length 0.157", pi * R * R * L, 2 * pi * R * L + 2 * pi * R * R});
  }
  for (int lid = 0; lid < 2; lid++) { // hollow cylinder, radius 0.1, length 0.15, 3 layers
    const double R = 0.1, L = 0.15, t = 3 * dp, Ro = R + t, Lo = L + (lid ? 2 : 1) * t;
    const double V = pi * Ro * Ro * Lo - pi * R * R * L;
    const double A = 2 * pi * Ro * Lo + (lid ? 2 : 1) * pi * Ro * Ro + 2 * pi * R * L + (lid ? 2 : 1) * pi * R * R + (lid ? 0 : pi * (Ro * Ro - R * R));
    cases.push_back({lid ? "hollow cylinder along (0,1,1), closed (wall)" : "hollow cylinder along z, open far end (wall)",
                     D + "-s_shape cylinder -s_kind wall -s_hollow true -s_radius 0.1 -s_length 0.15 -s_lid " + (lid ? "true -s_center 0,0,0 -s_axis 0,1,1" + fluid("0,0.053,0.053") : "false -s_center 0,0,0" + fluid("0,0,0.075")), V, A});
  }
  { // spheres
    const double R = 0.087, Ri = 0.1, t = 2 * dp;
    cases.push_back({"solid sphere (fluid)", "-sph_dp 0.01 -sph_objects s -s_shape sphere -s_kind fluid -s_center 0.1,0.1,0.1 -s_radius 0.087", 4 * pi / 3 * R * R * R, 4 * pi * R * R});
    cases.push_back({"hollow sphere, 2 layers (wall)", D + "-s_shape sphere -s_kind wall -s_hollow true -s_layers 2 -s_center 0.001,0.002,0.003 -s_radius 0.1" + fluid("0,0,0"), 4 * pi / 3 * (std::pow(Ri + t, 3) - std::pow(Ri, 3)), 4 * pi * ((Ri + t) * (Ri + t) + Ri * Ri)});
  }
  { // beds over [0, lx] x [0, ly], `layers` thick: V = lx ly t, A = 2 (top surface) + sides
    const double lx = 0.3, ly = 0.1, t = 3 * dp, sides = 2 * (lx + ly) * t, th = 20 * pi / 180;
    const std::string bed = D + "-s_shape bathymetry -s_region 0,0,0.3,0.1 ";
    cases.push_back({"bathymetry flat", bed + "-s_profile flat -s_z0 0.05" + fluid("0.15,0.05,0.15"), lx * ly * t, 2 * lx * ly + sides});
    cases.push_back({"bathymetry slope, 20 degrees from x = 0.1", bed + "-s_profile slope -s_z0 0.02 -s_slope_start 0.1 -s_slope_angle 20" + fluid("0.05,0.05,0.2"), lx * ly * t, 2 * ly * (0.1 + 0.2 / std::cos(th)) + sides});
    cases.push_back({"bathymetry step of 0.05 at x = 0.15, 2 layers", bed + "-s_layers 2 -s_profile step -s_z0 0 -s_step_x 0.15 -s_step_height 0.05" + fluid("0.05,0.05,0.2"), lx * ly * 2 * dp, 2 * (lx * ly + ly * 0.05) + 2 * (lx + ly) * 2 * dp});
  }
  PetscCall(CheckShapeCases(comm, cases, 3, dp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestShapes2D(MPI_Comm comm)
{
  const double           dp = 0.01, pi = PETSC_PI, t = 3 * dp;
  std::vector<ShapeCase> cases; // V: the area, A: the perimeter
  const std::string D = "-sph_dim 2 -sph_dp 0.01 -sph_objects s,f ";
  auto fluid = [](const char *c) { return std::string(" -f_shape cylinder -f_kind fluid -f_radius 0.02 -f_center ") + c; };
  cases.push_back({"solid rectangle (fluid)", "-sph_dim 2 -sph_dp 0.01 -sph_objects s -s_shape box -s_kind fluid -s_box 0.003,0.001,0.2047,0.1521", 0.2017 * 0.1511, 2 * (0.2017 + 0.1511)});
  for (int lid = 0; lid < 2; lid++) { // hollow rectangle: inner 0.2 x 0.15, 3 layers
    const double a = 0.2, c = 0.15, C = c + (lid ? 2 : 1) * t, A = (a + 2 * t) * C - a * c;
    const double P = 2 * (a + 2 * t) + 2 * C - (lid ? 0 : a + 2 * t) + 2 * (a + c) - (lid ? 0 : a) + (lid ? 0 : 2 * t);
    cases.push_back({lid ? "hollow rectangle with lid (wall)" : "hollow rectangle, open top (wall)", D + "-s_shape box -s_kind wall -s_hollow true -s_box 0,0,0.2,0.15 -s_lid " + (lid ? "true" : "false") + fluid("0.1,0.07"), A, P});
  }
  cases.push_back({"circle (fluid cylinder)", "-sph_dim 2 -sph_dp 0.01 -sph_objects s -s_shape cylinder -s_kind fluid -s_center 0.101,0.102 -s_radius 0.083", pi * 0.083 * 0.083, 2 * pi * 0.083});
  cases.push_back({"ring, 3 layers (hollow wall cylinder)", D + "-s_shape cylinder -s_kind wall -s_hollow true -s_center 0,0 -s_radius 0.1" + fluid("0,0"), pi * (0.13 * 0.13 - 0.1 * 0.1), 2 * pi * (0.13 + 0.1)});
  { // beds z(x) over [0, 0.3], 3 layers: A = lx t, P = 2 (surface length) + 2 t
    const double lx = 0.3, th = 20 * pi / 180;
    const std::string bed = D + "-s_shape bathymetry -s_region 0,0.3 ";
    cases.push_back({"bed z(x) flat", bed + "-s_profile flat -s_z0 0.05" + fluid("0.15,0.15"), lx * t, 2 * lx + 2 * t});
    cases.push_back({"bed z(x) slope, 20 degrees from x = 0.1", bed + "-s_profile slope -s_z0 0.02 -s_slope_start 0.1 -s_slope_angle 20" + fluid("0.05,0.2"), lx * t, 2 * (0.1 + 0.2 / std::cos(th)) + 2 * t});
    cases.push_back({"bed z(x) step of 0.05 at x = 0.15", bed + "-s_profile step -s_z0 0 -s_step_x 0.15 -s_step_height 0.05" + fluid("0.05,0.2"), lx * t, 2 * (lx + 0.05) + 2 * t});
    // A file of one row (ny = 1): the flat bed at z = 0.05 sampled every 0.1 m.
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    if (!rank) {
      std::FILE *fp = std::fopen("bed_2d_row.txt", "w");
      PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write bed_2d_row.txt");
      std::fprintf(fp, "# nx ny x0 y0 dx dy\n4 1 0 0 0.1 1\n0.05 0.05 0.05 0.05\n");
      std::fclose(fp);
    }
    PetscCallMPI(MPI_Barrier(comm));
    cases.push_back({"bed z(x) from a file of one row", bed + "-s_profile file -s_file bed_2d_row.txt" + fluid("0.15,0.15"), lx * t, 2 * lx + 2 * t});
  }
  PetscCall(CheckShapeCases(comm, cases, 2, dp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestOverlap(MPI_Comm comm)
{
  const std::string opts = "-sph_dp 0.01 -sph_objects tank,beach,ball,water,drop,paddle "
                           "-tank_shape box -tank_kind wall -tank_hollow true -tank_box 0,0,0,0.4,0.2,0.3 "
                           "-beach_shape bathymetry -beach_region 0,0,0.4,0.2 -beach_profile slope -beach_z0 0 -beach_slope_start 0.2 -beach_slope_angle 25 "
                           "-ball_shape sphere -ball_kind wall -ball_center 0.1,0.1,0.1 -ball_radius 0.05 "
                           "-water_shape box -water_kind fluid -water_box -0.05,0,0,0.32,0.2,0.15 "
                           "-drop_shape sphere -drop_kind fluid -drop_center 0.3,0.1,0.16 -drop_radius 0.04 "
                           "-paddle_shape box -paddle_kind wall -paddle_box 0.36,0,0.1,0.38,0.2,0.25 -paddle_motion velocity -paddle_velocity -0.1,0,0.02";
  Geometry          geo;
  ParticleMap       all;
  Physics           ph;
  const PetscReal   dp = 0.01;

  PetscFunctionBeginUser;
  PetscCall(BuildCase(comm, opts, &geo, all, &ph));
  PetscCall(GeometryView(&geo, PETSC_VIEWER_STDOUT_(comm)));
  std::vector<const Particle *> fluid, wall;
  for (const auto &p : all) (p.second.kind == KIND_FLUID ? fluid : wall).push_back(&p.second);
  PetscReal d2min = PETSC_MAX_REAL;
  for (const Particle *f : fluid)
    for (const Particle *w : wall) d2min = PetscMin(d2min, PetscSqr(f->x[0] - w->x[0]) + PetscSqr(f->x[1] - w->x[1]) + PetscSqr(f->x[2] - w->x[2]));
  PetscCall(PetscPrintf(comm, "overlap: %zu fluid and %zu wall particles; nearest fluid-wall pair %.6g dp apart; water: %" PetscInt64_FMT " sites carved out by walls\n", fluid.size(), wall.size(), (double)(std::sqrt(d2min) / dp), geo.obj[3].carved));
  PetscCall(Check(comm, std::sqrt(d2min) >= 0.5 * dp && !fluid.empty(), "no fluid particle within dp/2 of a wall particle"));
  PetscCall(Check(comm, geo.obj[3].carved > 0 && geo.obj[4].carved == 0, "walls carved sites out of the water box, none out of the drop above them"));
  PetscCall(Check(comm, IdsComplete(&geo, all), "global ids 0..N-1 once each"));
  // Initial state: x0 = x; the paddle moves with its law's velocity at t = 0, everything else is
  // at rest; the water's density is hydrostatic under its top (z = 0.15).
  bool      state = true;
  PetscReal rho_err = 0;
  for (const auto &q : all) {
    const Particle &p = q.second;
    PetscReal       xm[3], vm[3], am[3];
    MotionEvaluate(&geo.obj[p.group].motion, p.x0, 0, xm, vm, am);
    for (PetscInt d = 0; d < 3; d++) state = state && p.x0[d] == p.x[d] && p.v[d] == vm[d];
    state = state && (p.group == 5) == (p.kind == KIND_MOVING);
    if (p.group == 3) rho_err = PetscMax(rho_err, std::fabs(p.rho - PhysicsDensity(&ph, -ph.rho0 * ph.g[2] * (0.15 - p.x[2]))));
  }
  PetscCall(Check(comm, state && geo.obj[5].motion.type == MOTION_VELOCITY && geo.obj[5].kind == KIND_MOVING, "x0 = x; the paddle is a moving wall starting at its law's velocity, the rest at rest"));
  PetscCall(Check(comm, rho_err < 1e-12 * ph.rho0, "the water's density is hydrostatic under its top"));
  PetscCall(CheckAsOneRank(comm, opts, all));
  PetscCall(GeometryDestroy(&geo));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// A bed file sampling f at x0 + i dx (i < nx) along x, two rows (y = 0 and 0.1).
static PetscErrorCode WriteBed(MPI_Comm comm, const char *path, double x0, double dx, int nx, double (*f)(double))
{
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    FILE *fp;
    PetscCall(PetscFOpen(PETSC_COMM_SELF, path, "w", &fp));
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, fp, "# test bed: nx ny x0 y0 dx dy\n\n%d 2 %.17g 0 %.17g 0.1  # header\n", nx, x0, dx));
    for (int j = 0; j < 2; j++) {
      for (int i = 0; i < nx; i++) PetscCall(PetscFPrintf(PETSC_COMM_SELF, fp, "%.17g ", f(x0 + i * dx)));
      PetscCall(PetscFPrintf(PETSC_COMM_SELF, fp, "\n# row %d done\n", j));
    }
    PetscCall(PetscFClose(PETSC_COMM_SELF, fp));
  }
  PetscCallMPI(MPI_Barrier(comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static const double bed_angle = std::atan(0.5) * 180 / PETSC_PI; // tan = 1/2: many sites lie exactly on the bed
static double       SlopeBed(double x) { return 0.02 + PetscMax(0, x - 0.1) * std::tan(bed_angle * PETSC_PI / 180); }
static double       StepBed(double x) { return x >= 0.2 ? 0.05 : 0.01; }

static PetscErrorCode TestBedFile(MPI_Comm comm)
{
  const std::string common = "-sph_dp 0.01 -sph_objects bed,water -water_shape box -water_kind fluid -water_box 0,0,0.15,0.1,0.1,0.25 -bed_shape bathymetry -bed_region 0,0,0.4,0.1 ";
  struct Pair {
    const char *what, *file;
    double      x0, dx;
    int         nx;
    double (*f)(double);
    std::string builtin;
  } pairs[] = {
    {"slope sampled every dp/2", "test_bed_slope", 0, 0.005, 81, SlopeBed, "-bed_profile slope -bed_z0 0.02 -bed_slope_start 0.1 -bed_slope_angle " + Num(bed_angle)},
    {"step sampled at dp/4 either side", "test_bed_step", -0.0025, 0.005, 82, StepBed, "-bed_profile step -bed_z0 0.01 -bed_step_x 0.2 -bed_step_height 0.04"},
  };

  PetscFunctionBeginUser;
  for (const Pair &p : pairs) {
    Geometry    g[2];
    ParticleMap all[2];
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(comm, &size));
    const std::string file = std::string(p.file) + "_np" + std::to_string(size) + ".txt"; // runs with other rank counts may run at once
    PetscCall(WriteBed(comm, file.c_str(), p.x0, p.dx, p.nx, p.f));
    PetscCall(BuildCase(comm, common + p.builtin, &g[0], all[0]));
    PetscCall(BuildCase(comm, common + "-bed_profile file -bed_file " + file, &g[1], all[1]));
    PetscInt64 nbed = 0;
    for (const auto &q : all[0]) nbed += q.second.group == 0;
    PetscCall(PetscPrintf(comm, "bed file, %s: %" PetscInt64_FMT " bed particles from the formula, %" PetscInt64_FMT " from the file (of %zu and %zu particles)\n", p.what, nbed, g[1].obj[0].count, all[0].size(), all[1].size()));
    PetscCall(Check(comm, !all[0].empty() && all[0] == all[1], "file and formula give the same particles and ids"));
    for (Geometry &gi : g) PetscCall(GeometryDestroy(&gi));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestDefault(MPI_Comm comm)
{
  Geometry    geo;
  ParticleMap all;

  PetscFunctionBeginUser;
  PetscCall(BuildCase(comm, "", &geo, all));
  // The seed's loops: the tank's layers around its inside, then the column, each on its own lattice.
  const PetscReal a = 0.05715, dp = a / 10, tank[6] = {0, 0, 0, 6 * a, 0.4 * a, 2.5 * a}, col[6] = {0, 0, 0, a, 0.4 * a, 2 * a};
  std::set<std::vector<PetscReal>> expect, got;
  PetscInt n[3], L = 3;
  for (PetscInt d = 0; d < 3; d++) n[d] = (PetscInt)std::floor((tank[d + 3] - tank[d]) / dp + 0.5);
  for (PetscInt k = -L; k < n[2]; k++)
    for (PetscInt j = -L; j < n[1] + L; j++)
      for (PetscInt i = -L; i < n[0] + L; i++)
        if (!(i >= 0 && i < n[0] && j >= 0 && j < n[1] && k >= 0)) expect.insert({tank[0] + (i + 0.5) * dp, tank[1] + (j + 0.5) * dp, tank[2] + (k + 0.5) * dp, (PetscReal)KIND_WALL, 0});
  for (PetscInt d = 0; d < 3; d++) n[d] = (PetscInt)std::floor((col[d + 3] - col[d]) / dp + 0.5);
  for (PetscInt k = 0; k < n[2]; k++)
    for (PetscInt j = 0; j < n[1]; j++)
      for (PetscInt i = 0; i < n[0]; i++) expect.insert({col[0] + (i + 0.5) * dp, col[1] + (j + 0.5) * dp, col[2] + (k + 0.5) * dp, (PetscReal)KIND_FLUID, 1});
  for (const auto &p : all) got.insert({p.second.x[0], p.second.x[1], p.second.x[2], (PetscReal)p.second.kind, (PetscReal)p.second.group});
  PetscCall(PetscPrintf(comm, "default dam break: %zu particles (the seed's loops: %zu), Hmax %g m, fluid box [%g, %g] x [%g, %g] x [%g, %g]\n", all.size(), expect.size(), (double)geo.Hmax, (double)geo.fluid_bbox[0], (double)geo.fluid_bbox[3], (double)geo.fluid_bbox[1], (double)geo.fluid_bbox[4], (double)geo.fluid_bbox[2], (double)geo.fluid_bbox[5]));
  PetscCall(Check(comm, all.size() == 13280 && got == expect, "13280 particles at exactly the seed's positions, kinds and groups"));
  PetscCall(Check(comm, IdsComplete(&geo, all) && geo.Hmax == 2 * a && geo.nwall == 1, "ids 0..N-1, tallest column 2a, one wall object"));
  PetscCall(GeometryDestroy(&geo));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// One law from options (prefix p_): the checks listed at the top, over three periods.
static PetscErrorCode TestMotionLaw(const char *what, const std::string &opts, PetscInt dim)
{
  PetscOptions    o;
  Motion          mo;
  const PetscReal x0[3] = {0.3, dim == 3 ? -0.2 : 0, 0.45}, h = 1e-5;
  PetscReal       x[3], v[3], a[3], xp[3], vp[3], ap[3], xm[3], vm[3], am[3];

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsCreate(&o));
  PetscCall(PetscOptionsInsertString(o, opts.c_str()));
  PetscCall(PetscOptionsPush(o));
  PetscCall(MotionSetFromOptions(PETSC_COMM_SELF, "p_", dim, &mo));
  PetscCall(PetscOptionsPop());
  PetscCall(PetscOptionsDestroy(&o));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s:\n  ", what));
  PetscCall(MotionView(&mo, PETSC_VIEWER_STDOUT_SELF));

  // At rest at x0 before the start, at x0 at the start, with v = 0 there if there is a ramp.
  bool rest = true;
  MotionEvaluate(&mo, x0, mo.start - 0.1, x, v, a);
  for (PetscInt d = 0; d < 3; d++) rest = rest && x[d] == x0[d] && v[d] == 0 && a[d] == 0;
  MotionEvaluate(&mo, x0, mo.start, x, v, a);
  for (PetscInt d = 0; d < 3; d++) rest = rest && x[d] == x0[d] && (mo.ramp == 0 || v[d] == 0);
  // Central differences over (start, start + 3 T), away from the start and the ramp's end
  // (where a jumps), relative to the largest |v| and |a| met.
  const PetscReal T = mo.period > 0 ? mo.period : 1;
  PetscReal       ev = 0, ea = 0, vmax = 0, amax = 0, eR = 0, eA = 0;
  const PetscReal *c = mo.center, *k = mo.axis;
  PetscReal        r0[3], R0 = 0, A0 = 0;
  bool             plane = true; // 2D: x, v and a stay in the x-z plane
  for (PetscInt d = 0; d < 3; d++) r0[d] = x0[d] - c[d];
  for (PetscInt d = 0; d < 3; d++) {
    R0 += r0[d] * r0[d];
    A0 += k[d] * r0[d];
  }
  R0 = std::sqrt(R0);
  for (PetscInt s = 1; s < 600; s++) {
    const PetscReal t = mo.start + 3 * T * s / 600.0 + 1e-3 * T;
    if (std::fabs(t - mo.start - mo.ramp) < 10 * h) continue;
    MotionEvaluate(&mo, x0, t, x, v, a);
    MotionEvaluate(&mo, x0, t + h, xp, vp, ap);
    MotionEvaluate(&mo, x0, t - h, xm, vm, am);
    plane = plane && x[1] == 0 && v[1] == 0 && a[1] == 0;
    PetscReal dv = 0, da = 0, nv = 0, na = 0, R = 0, A = 0;
    for (PetscInt d = 0; d < 3; d++) {
      dv += PetscSqr((xp[d] - xm[d]) / (2 * h) - v[d]);
      da += PetscSqr((vp[d] - vm[d]) / (2 * h) - a[d]);
      nv += v[d] * v[d];
      na += a[d] * a[d];
      R += PetscSqr(x[d] - c[d]);
      A += k[d] * (x[d] - c[d]);
    }
    ev   = PetscMax(ev, std::sqrt(dv));
    ea   = PetscMax(ea, std::sqrt(da));
    vmax = PetscMax(vmax, std::sqrt(nv));
    amax = PetscMax(amax, std::sqrt(na));
    eR   = PetscMax(eR, std::fabs(std::sqrt(R) - R0) / R0);
    eA   = PetscMax(eA, std::fabs(A - A0) / R0);
  }
  ev /= vmax;
  ea /= amax > 0 ? amax : vmax / T; // the velocity law without a ramp has a = 0

  // With a ramp the velocity grows from 0: just after the start it is still tiny.
  MotionEvaluate(&mo, x0, mo.start + 1e-6 * T, x, v, a);
  const PetscReal v_early = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / vmax;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "  finite differences: |dx/dt - v| %.2e max|v|, |dv/dt - a| %.2e max|a|; |v| just after the start %.2e max|v|\n", (double)ev, (double)ea, (double)v_early));
  PetscCall(Check(PETSC_COMM_SELF, rest, "at rest at x0 before the start; x = x0 at the start (and v = 0 with a ramp)"));
  PetscCall(Check(PETSC_COMM_SELF, vmax > 0 && ev < 1e-6 && ea < 1e-6, "central differences of x give v and of v give a (relative error < 1e-6)"));
  if (mo.ramp > 0) PetscCall(Check(PETSC_COMM_SELF, v_early < 1e-6, "with a ramp the velocity starts from 0"));
  if (dim == 2) PetscCall(Check(PETSC_COMM_SELF, plane, "in 2D x, v and a stay in the x-z plane (y = 0)"));
  if (mo.type == MOTION_ROTATION || mo.type == MOTION_ROTATION_SINE) {
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  rotation: |x - center| changes by %.2e, the axial component by %.2e (relative)\n", (double)eR, (double)eA));
    PetscCall(Check(PETSC_COMM_SELF, eR < 1e-14 && eA < 1e-14, "rotation keeps |x - center| and the axial component (1e-14)"));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestMotion(void)
{
  const std::string rot = " -p_center 0.1,0.2,-0.3 -p_axis 1,2,2";
  struct Law {
    const char *what;
    std::string opts;
  } laws[] = {
    {"velocity", "-p_motion velocity -p_velocity 0.5,-0.2,0.1 -p_start 0.2"},
    {"velocity with a ramp", "-p_motion velocity -p_velocity 0.5,-0.2,0.1 -p_start 0.2 -p_ramp 0.4"},
    {"sine", "-p_motion sine -p_direction 1,1,0 -p_amplitude 0.05 -p_period 0.8 -p_phase 0.3 -p_start 0.1"},
    {"sine with a ramp", "-p_motion sine -p_direction 1,1,0 -p_amplitude 0.05 -p_period 0.8 -p_phase 0.3 -p_start 0.1 -p_ramp 1.0"},
    {"rotation", "-p_motion rotation -p_omega 2.5 -p_start 0.1" + rot},
    {"rotation with a ramp", "-p_motion rotation -p_omega 2.5 -p_start 0.1 -p_ramp 0.6" + rot},
    {"rotation_sine", "-p_motion rotation_sine -p_omega 1.5 -p_period 1.2 -p_phase 0.7" + rot},
    {"rotation_sine with a ramp", "-p_motion rotation_sine -p_omega 1.5 -p_period 1.2 -p_phase 0.7 -p_ramp 0.9 -p_start 0.05" + rot},
  };

  // In 2D (points x,z): the plane's laws; rotations about +y, a positive angle turning +z
  // towards +x.
  const Law laws2d[] = {
    {"2D velocity", "-p_motion velocity -p_velocity 0.5,0.1 -p_start 0.2"},
    {"2D sine", "-p_motion sine -p_direction 1,1 -p_amplitude 0.05 -p_period 0.8 -p_ramp 1.0"},
    {"2D rotation", "-p_motion rotation -p_omega 2.5 -p_ramp 0.6 -p_center 0.1,-0.3"},
    {"2D rotation_sine", "-p_motion rotation_sine -p_omega 1.5 -p_period 1.2 -p_phase 0.7 -p_center 0.1,-0.3"},
  };

  PetscFunctionBeginUser;
  for (const Law &l : laws) PetscCall(TestMotionLaw(l.what, l.opts, 3));
  for (const Law &l : laws2d) PetscCall(TestMotionLaw(l.what, l.opts, 2));
  { // the sense of a 2D rotation: +z towards +x
    PetscOptions    o;
    Motion          mo;
    const PetscReal x0[3] = {0, 0, 1};
    PetscReal       x[3], v[3], a[3];
    PetscCall(PetscOptionsCreate(&o));
    PetscCall(PetscOptionsInsertString(o, "-p_motion rotation -p_omega 1 -p_center 0,0"));
    PetscCall(PetscOptionsPush(o));
    PetscCall(MotionSetFromOptions(PETSC_COMM_SELF, "p_", 2, &mo));
    PetscCall(PetscOptionsPop());
    PetscCall(PetscOptionsDestroy(&o));
    MotionEvaluate(&mo, x0, 0.5 * PETSC_PI, x, v, a);
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "2D rotation by +pi/2 about +y: (0, 0, 1) -> (%.3g, %.3g, %.3g)\n", (double)x[0], (double)x[1], (double)x[2]));
    PetscCall(Check(PETSC_COMM_SELF, std::fabs(x[0] - 1) < 1e-14 && x[1] == 0 && std::fabs(x[2]) < 1e-14, "a positive 2D rotation turns +z towards +x"));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// As SimReadOptions orders it: -sph_domain, the geometry, then the check.
static PetscErrorCode TestDomain(MPI_Comm comm)
{
  Geometry  geo;
  PetscReal dom[6];
  PetscInt  nd = 6;
  PetscBool set;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-sph_domain", dom, &nd, &set));
  PetscCheck(set && nd == 6, comm, PETSC_ERR_ARG_WRONG, "-test_case domain needs -sph_domain with 6 values");
  PetscCall(GeometrySetFromOptions(comm, 3, &geo));
  PetscCall(GeometryCheckDomain(comm, &geo, dom, dom + 3));
  PetscCall(PetscPrintf(comm, "every object lies inside -sph_domain\n"));
  PetscCall(GeometryDestroy(&geo));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The test case of -test_case; an error in the case's input is reported as sph reports it.
static PetscErrorCode RunTest(void)
{
  const char *const cases[] = {"shapes", "overlap", "bedfile", "default", "motion", "domain", "shapes2d"};
  char              test[32]  = "shapes";
  PetscInt          which;
  PetscBool         found;

  PetscFunctionBeginUser;
  PetscCall(ErrorsSetUp());
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test_case", test, sizeof(test), NULL));
  PetscCall(PetscEListFind(7, cases, test, &which, &found));
  const MPI_Comm comm = PETSC_COMM_WORLD;
  PetscCheck(found, comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown -test_case %s", test);
  switch (which) {
  case 0:
    PetscCall(TestShapes(comm));
    break;
  case 1:
    PetscCall(TestOverlap(comm));
    break;
  case 2:
    PetscCall(TestBedFile(comm));
    break;
  case 3:
    PetscCall(TestDefault(comm));
    break;
  case 4:
    PetscCall(TestMotion());
    break;
  case 5:
    PetscCall(TestDomain(comm));
    break;
  case 6:
    PetscCall(TestShapes2D(comm));
    break;
  }
  PetscCall(PetscPrintf(comm, "%s\n", failed ? "FAIL" : "all checks passed"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  return GeometryTestMain(argc, argv, RunTest);
}
