// Geometry objects read from CAD files (-NAME_shape mesh). -test_case selects:
//   box     a box written as STL (ASCII, binary, and a unit file scaled, rotated and translated)
//           makes the same particles, ids and positions, as the -NAME_shape box of the same
//           faces, also as a moving wall carving a fluid; its enclosed volume is the box's and N dp^3 within A dp of it; the mDBC
//           offsets of the solid box and of the container equal the built-in box's to 1e-12 m,
//           ties between faces included (mesh.h); the container's count is the Steiner volume
//           of its rounded shell within A dp;
//   sphere  an icosphere's particles: their count within A dp / dp^3 of the sphere object's and
//           of the mesh's enclosed volume; its offsets within the Hausdorff distance of the
//           polyhedron to the sphere, 2 (R - r_in), of the sphere's;
//   sheet   an open rectangle (normals up) as a wall 3 layers on its back and on its front:
//           under the rectangle the bed of a flat bathymetry at its height (the same sites, its
//           offsets to 1e-12 m), all below (above) it, the count within A dp / dp^3 of the
//           layer's volume with its rounded rim, A t + P pi t^2 / 4 + 2 pi t^3 / 3;
//   section 2D (-sph_dim 2): the section y = 0 of a box across the plane makes the 2D box's
//           particles, its perimeter and area, offsets to 1e-12 m (solid with ties, container);
//           an icosphere's, the circle's count within P dp / dp^2;
//   model   a model of Debian's assimp-testmodels (a Blender OBJ) filled with fluid: N dp^3
//           within A dp of its enclosed volume, the same particles on every rank count; its
//           PLY cubes (ASCII, binary) make the particles of the box object of their faces;
//   speed   the set-up time of a mesh filled with fluid (printed, not checked).
// -test_mesh_dir: the folder of the STL files (tools/make_stl.py, written by tests/geometry.cmake);
// -test_models: assimp-testmodels' folder (default /usr/share/assimp/models).
#include "geometry_cases.h"
#include <petsctime.h>
#include <algorithm>
#include <array>

static std::string dir = ".", models = "/usr/share/assimp/models"; // -test_mesh_dir, -test_models

// k * unit as the option string: the STL files hold integers, read with -NAME_scale unit, so
// the box object's faces are exactly the mesh's.
static std::string Box(const int k[6], double unit)
{
  std::string s;
  for (int i = 0; i < 6; i++) s += (i ? "," : "") + Num(k[i] * unit);
  return s;
}

// Largest |offset difference| between the objects g of a and b over the wall particles of a.
static double OffsetDifference(const Geometry *a, const Geometry *b, const ParticleMap &sites, PetscInt g, PetscInt64 *ties, const PetscReal box[6])
{
  const PetscBool periodic[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};
  double          worst       = 0;
  *ties                       = 0;
  for (const auto &q : sites) {
    const Particle &p = q.second;
    if (p.group != g) continue;
    PetscReal oa[3], ob[3], d[6];
    GeometryGhostOffset(a, g, periodic, p.x, oa);
    GeometryGhostOffset(b, g, periodic, p.x, ob);
    for (PetscInt k = 0; k < 3; k++) worst = PetscMax(worst, std::fabs(oa[k] - ob[k]));
    for (PetscInt k = 0; k < 3; k++) d[2 * k] = p.x[k] - box[k], d[2 * k + 1] = box[k + 3] - p.x[k];
    std::sort(d, d + 6);
    *ties += d[0] >= 0 && d[0] == d[1]; // inside, two faces equally near
  }
  return worst;
}

static PetscErrorCode TestBox(MPI_Comm comm)
{
  const int         k[6] = {30, 20, 10, 2047, 1033, 1521}; // [1e-4 m], faces off the lattice planes
  const double      u = 1e-4, dp = 0.01, l[3] = {2017 * u, 1013 * u, 1511 * u};
  const double      V = l[0] * l[1] * l[2], A = 2 * (l[0] * l[1] + l[1] * l[2] + l[0] * l[2]);
  const std::string D = "-sph_dp 0.01 -sph_objects s,f -f_shape sphere -f_kind fluid -f_radius 0.02 ";
  const std::string box = "-s_shape box -s_box " + Box(k, u), mesh = "-s_shape mesh -s_scale 1e-4 -s_file " + dir + "/mesh_box";
  Geometry          gb, gm;
  ParticleMap       pb, pm;

  PetscFunctionBeginUser;
  for (const char *file : {".stl", "_binary.stl"}) { // the fluid box and its file
    PetscCall(BuildCase(comm, "-sph_dp 0.01 -sph_objects s -s_kind fluid " + box, &gb, pb));
    PetscCall(BuildCase(comm, "-sph_dp 0.01 -sph_objects s -s_kind fluid " + mesh + file, &gm, pm));
    const MeshInfo *m = MeshGetInfo(gm.obj[0].sh.mesh);
    PetscCall(PetscPrintf(comm, "box from mesh_box%s: %" PetscInt64_FMT " triangles, volume %.17g m^3 (box %.17g), N = %" PetscInt64_FMT " (box object %" PetscInt64_FMT "), |N dp^3 - V| = %.3g <= A dp = %.3g\n", file, m->triangles, m->volume, V, gm.count, gb.count, std::fabs(gm.count * dp * dp * dp - m->volume), A * dp));
    PetscCall(Check(comm, m->triangles == 12 && std::fabs(m->volume - V) <= 1e-12 * V && std::fabs(m->area - A) <= 1e-12 * A, "12 triangles, enclosed volume and area those of the box"));
    PetscCall(Check(comm, std::fabs(gm.count * dp * dp * dp - m->volume) <= A * dp, "N dp^3 within A dp of the enclosed volume"));
    PetscCall(Check(comm, !pm.empty() && pm == pb && IdsComplete(&gm, pm), "the same particles, ids and positions as the box object"));
    PetscCall(GeometryDestroy(&gb));
    PetscCall(GeometryDestroy(&gm));
  }
  { // a file [0,2] x [0,1] x [0,1.5] scaled by 0.1, turned 90 degrees about z, moved
    PetscCall(BuildCase(comm, "-sph_dp 0.01 -sph_objects s -s_kind fluid -s_shape box -s_box 0.003,0.002,0.001,0.103,0.202,0.151", &gb, pb));
    PetscCall(BuildCase(comm, "-sph_dp 0.01 -sph_objects s -s_kind fluid -s_shape mesh -s_file " + dir + "/mesh_unit.stl -s_scale 0.1 -s_rotate 0,0,1,90 -s_translate 0.103,0.002,0.001", &gm, pm));
    PetscCall(PetscPrintf(comm, "scaled, rotated, translated file: N = %" PetscInt64_FMT " (box object %" PetscInt64_FMT ")\n", gm.count, gb.count));
    PetscCall(Check(comm, !pm.empty() && pm == pb, "scale, rotate (about z by 90 degrees), translate: the box object's particles"));
    PetscCall(GeometryDestroy(&gb));
    PetscCall(GeometryDestroy(&gm));
  }
  { // a moving wall carving a fluid box: the same particles, velocities and densities included
    const std::string c = "-sph_dp 0.01 -sph_objects s,f -f_shape box -f_kind fluid -f_box 0.15,0,0,0.3,0.1,0.1 -s_kind wall -s_motion velocity -s_velocity 0.1,0,0 ";
    PetscCall(BuildCase(comm, c + box, &gb, pb));
    PetscCall(BuildCase(comm, c + mesh + ".stl", &gm, pm));
    PetscCall(PetscPrintf(comm, "moving wall carving a fluid: %" PetscInt64_FMT " wall particles, %" PetscInt64_FMT " fluid sites carved (box object: %" PetscInt64_FMT ", %" PetscInt64_FMT ")\n", gm.obj[0].count, gm.obj[1].carved, gb.obj[0].count, gb.obj[1].carved));
    PetscCall(Check(comm, !pm.empty() && pm == pb && gm.obj[0].kind == KIND_MOVING && gm.obj[1].carved == gb.obj[1].carved && gb.obj[1].carved > 0, "a moving mesh wall carving a fluid: the box object's particles"));
    PetscCall(GeometryDestroy(&gb));
    PetscCall(GeometryDestroy(&gm));
  }
  // mDBC offsets: a solid wall, one on the lattice planes (sites equally near two or three faces),
  // and the container.
  const int         kt[6] = {0, 0, 0, 2000, 1000, 1600};
  const std::string solid[3][2] = {{box, mesh + ".stl"}, {"-s_shape box -s_box " + Box(kt, u), "-s_shape mesh -s_scale 1e-4 -s_file " + dir + "/mesh_ties.stl"}, {box + " -s_lid true", mesh + ".stl"}};
  for (int c = 0; c < 3; c++) {
    const bool        hollow = c == 2;
    const std::string h      = hollow ? "-s_hollow true -f_center 0.1,0.05,0.07 " : "-f_center 0.3,0.05,0.07 ";
    PetscCall(BuildCase(comm, D + h + "-s_kind wall " + solid[c][0], &gb, pb));
    PetscCall(BuildCase(comm, D + h + "-s_kind wall " + solid[c][1], &gm, pm));
    PetscInt64   ties;
    const double worst = OffsetDifference(&gb, &gm, pb, 0, &ties, gb.obj[0].sh.box);
    PetscCall(PetscPrintf(comm, "%s: max |offset(mesh) - offset(box)| = %.3g m over the box's %" PetscInt64_FMT " wall sites (%" PetscInt64_FMT " equally near two faces)\n", hollow ? "container" : c ? "solid wall on the lattice planes" : "solid wall", worst, gb.obj[0].count, ties));
    PetscCall(Check(comm, worst <= 1e-12 && (c != 1 || ties > 0), "mDBC offsets equal the box's to 1e-12 m"));
    if (hollow) { // the shell within t of the box: V(t) - V = A t + pi (a + b + c) t^2 + 4 pi t^3 / 3
      const double t = 3 * dp, pi = PETSC_PI, Vs = A * t + pi * (l[0] + l[1] + l[2]) * t * t + 4 * pi / 3 * t * t * t;
      const double As = 2 * A + 2 * pi * (l[0] + l[1] + l[2]) * t + 4 * pi * t * t, N = (double)gm.obj[0].count;
      PetscCall(PetscPrintf(comm, "container, 3 layers: N dp^3 = %.6g, shell volume %.6g m^3, |N dp^3 - V| = %.3g <= A dp = %.3g\n", N * dp * dp * dp, Vs, std::fabs(N * dp * dp * dp - Vs), As * dp));
      PetscCall(Check(comm, std::fabs(N * dp * dp * dp - Vs) <= As * dp, "the container's wall: the rounded shell's volume within A dp"));
    }
    PetscCall(GeometryDestroy(&gb));
    PetscCall(GeometryDestroy(&gm));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestSphere(MPI_Comm comm)
{
  const double      R = 0.087, dp = 0.01, c[3] = {0.1, 0.1, 0.1}, A = 4 * PETSC_PI * R * R, cell = dp * dp * dp;
  const std::string D = "-sph_dp 0.01 -sph_objects s,f -f_shape box -f_kind fluid -f_box 0.2,0,0,0.25,0.05,0.05 ";
  Geometry          gs, gm;
  ParticleMap       ps, pm;

  PetscFunctionBeginUser;
  PetscCall(BuildCase(comm, D + "-s_kind wall -s_shape sphere -s_center 0.1,0.1,0.1 -s_radius 0.087", &gs, ps));
  PetscCall(BuildCase(comm, D + "-s_kind wall -s_shape mesh -s_file " + dir + "/mesh_sphere.stl", &gm, pm));
  const MeshInfo *m = MeshGetInfo(gm.obj[0].sh.mesh);
  const double    Ns = (double)gs.obj[0].count, Nm = (double)gm.obj[0].count;
  PetscCall(PetscPrintf(comm, "icosphere: %" PetscInt64_FMT " triangles, volume %.6g m^3 (sphere %.6g), N = %.0f (sphere object %.0f): |N - N_sphere| dp^3 = %.3g, |N dp^3 - V_mesh| = %.3g, <= A dp = %.3g\n", m->triangles, m->volume, 4 * PETSC_PI / 3 * R * R * R, Nm, Ns, std::fabs(Nm - Ns) * cell, std::fabs(Nm * cell - m->volume), A * dp));
  PetscCall(Check(comm, std::fabs(Nm - Ns) * cell <= A * dp, "count within A dp / dp^3 of the sphere object's"));
  PetscCall(Check(comm, std::fabs(Nm * cell - m->volume) <= m->area * dp, "N dp^3 within A dp of the enclosed volume"));
  // The polyhedron's inradius: half its offset at the centre.
  const PetscBool periodic[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};
  PetscReal       o0[3];
  GeometryGhostOffset(&gm, 0, periodic, c, o0);
  const double rin = 0.5 * std::sqrt(o0[0] * o0[0] + o0[1] * o0[1] + o0[2] * o0[2]);
  double       worst = 0;
  for (const auto &q : ps) {
    PetscReal om[3], os[3];
    if (q.second.group != 0) continue;
    GeometryGhostOffset(&gs, 0, periodic, q.second.x, os);
    GeometryGhostOffset(&gm, 0, periodic, q.second.x, om);
    worst = PetscMax(worst, std::fabs(std::sqrt(om[0] * om[0] + om[1] * om[1] + om[2] * om[2]) - std::sqrt(os[0] * os[0] + os[1] * os[1] + os[2] * os[2])));
  }
  PetscCall(PetscPrintf(comm, "icosphere offsets: inradius %.6g m, max ||off(mesh)| - |off(sphere)|| = %.3g <= 2 (R - r_in) = %.3g m\n", rin, worst, 2 * (R - rin)));
  PetscCall(Check(comm, worst <= 2 * (R - rin) + 1e-12, "offset lengths within twice the Hausdorff distance of the sphere's"));
  PetscCall(GeometryDestroy(&gs));
  PetscCall(GeometryDestroy(&gm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestSheet(MPI_Comm comm)
{
  const double      z0 = 0.0503, dp = 0.01, t = 3 * dp, pi = PETSC_PI, Ar = 0.3 * 0.1, P = 0.8;
  const double      V = Ar * t + P * pi * t * t / 4 + 2 * pi * t * t * t / 3, A = 2 * Ar + P * t * (1 + pi / 2) + 3 * pi * t * t;
  const std::string D = "-sph_dp 0.01 -sph_objects s,f -f_shape box -f_kind fluid -f_box 0.1,0.03,0.1,0.2,0.07,0.15 ";
  const PetscBool   periodic[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};
  Geometry          gb, gm;
  ParticleMap       pb, pm;

  PetscFunctionBeginUser;
  PetscCall(BuildCase(comm, D + "-s_shape bathymetry -s_region 0,0,0.3,0.1 -s_profile flat -s_z0 0.0503", &gb, pb));
  for (int front = 0; front < 2; front++) {
    PetscCall(BuildCase(comm, D + "-s_kind wall -s_shape mesh -s_scale 1e-4 -s_file " + dir + "/mesh_sheet.stl -s_side " + (front ? "front" : "back"), &gm, pm));
    std::vector<std::array<PetscReal, 3>> under, bed;
    bool                                  side = true;
    double                                worst = 0;
    for (const auto &q : pm) {
      const Particle &p = q.second;
      if (p.group != 0) continue;
      side = side && (front ? p.x[2] > z0 : p.x[2] < z0);
      if (p.x[0] < 0 || p.x[0] > 0.3 || p.x[1] < 0 || p.x[1] > 0.1) continue;
      under.push_back({p.x[0], p.x[1], p.x[2]});
      PetscReal om[3], ob[3];
      GeometryGhostOffset(&gm, 0, periodic, p.x, om);
      GeometryGhostOffset(&gb, 0, periodic, p.x, ob);
      for (PetscInt d = 0; d < 3; d++) worst = PetscMax(worst, std::fabs(om[d] - ob[d]));
    }
    for (const auto &q : pb)
      if (q.second.group == 0) bed.push_back({q.second.x[0], q.second.x[1], q.second.x[2]});
    const double N = (double)gm.obj[0].count;
    PetscCall(PetscPrintf(comm, "sheet, 3 layers on its %s: N = %.0f, N dp^3 = %.6g, layer with rim %.6g m^3, |N dp^3 - V| = %.3g <= A dp = %.3g; %zu over the rectangle (the bed: %zu), their offsets within %.3g m of the bed's\n", front ? "front" : "back", N, N * dp * dp * dp, V, std::fabs(N * dp * dp * dp - V), A * dp, under.size(), bed.size(), worst));
    PetscCall(Check(comm, side && N > 0, front ? "every particle above the sheet (its front)" : "every particle below the sheet (its back)"));
    PetscCall(Check(comm, std::fabs(N * dp * dp * dp - V) <= A * dp, "count within A dp of the layer's volume"));
    if (!front) PetscCall(Check(comm, under == bed && worst <= 1e-12, "under the sheet: the flat bed's sites, its offsets to 1e-12 m"));
    PetscCall(GeometryDestroy(&gm));
  }
  PetscCall(GeometryDestroy(&gb));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// 2D: the section y = 0 of a box across the plane is a rectangle, of an icosphere centred in it
// nearly a circle.
static PetscErrorCode TestSection(MPI_Comm comm)
{
  const double      dp = 0.01, a = 0.2017, c = 0.1511, A = a * c, P = 2 * (a + c);
  const std::string D2 = "-sph_dim 2 -sph_dp 0.01 -sph_objects s ", rect = "-s_shape box -s_box 0.003,0.001,0.2047,0.1521";
  const std::string mesh = "-s_shape mesh -s_scale 1e-4 -s_file " + dir + "/mesh_box2d.stl";
  Geometry          gb, gm;
  ParticleMap       pb, pm;

  PetscFunctionBeginUser;
  PetscCall(BuildCase(comm, D2 + "-s_kind fluid " + rect, &gb, pb));
  PetscCall(BuildCase(comm, D2 + "-s_kind fluid " + mesh, &gm, pm));
  const MeshInfo *m = MeshGetInfo(gm.obj[0].sh.mesh);
  PetscCall(PetscPrintf(comm, "2D section of a box: %" PetscInt64_FMT " segments, perimeter %.17g m (%.17g), area %.17g m^2 (%.17g), N = %" PetscInt64_FMT " (box object %" PetscInt64_FMT "), |N dp^2 - A| = %.3g <= P dp = %.3g\n", m->segments, m->area, P, m->volume, A, gm.count, gb.count, std::fabs(gm.count * dp * dp - m->volume), P * dp));
  PetscCall(Check(comm, std::fabs(m->area - P) <= 1e-12 * P && std::fabs(m->volume - A) <= 1e-12 * A && std::fabs(gm.count * dp * dp - m->volume) <= P * dp, "the rectangle's perimeter and area; N dp^2 within P dp of the area"));
  PetscCall(Check(comm, !pm.empty() && pm == pb, "the same particles, ids and positions as the 2D box object"));
  PetscCall(GeometryDestroy(&gb));
  PetscCall(GeometryDestroy(&gm));
  // Offsets of a solid wall on the lattice planes (ties) and of a container, against the box's.
  const std::string F = "-sph_objects s,f -f_shape box -f_kind fluid ", tie = "-s_shape box -s_box 0,0,0.2,0.16", tiem = "-s_shape mesh -s_scale 1e-4 -s_file " + dir + "/mesh_ties2d.stl";
  const std::string pairs[2][2] = {{F + "-f_box 0.3,0,0.4,0.1 " + tie, F + "-f_box 0.3,0,0.4,0.1 " + tiem}, {F + "-f_box 0.05,0.05,0.1,0.1 -s_hollow true -s_lid true " + tie, F + "-f_box 0.05,0.05,0.1,0.1 -s_hollow true " + tiem}};
  for (int hollow = 0; hollow < 2; hollow++) {
    PetscCall(BuildCase(comm, "-sph_dim 2 -sph_dp 0.01 -s_kind wall " + pairs[hollow][0], &gb, pb));
    PetscCall(BuildCase(comm, "-sph_dim 2 -sph_dp 0.01 -s_kind wall " + pairs[hollow][1], &gm, pm));
    PetscInt64   ties;
    const double worst = OffsetDifference(&gb, &gm, pb, 0, &ties, gb.obj[0].sh.box);
    PetscCall(PetscPrintf(comm, "2D %s: max |offset(mesh) - offset(box)| = %.3g m over the box's %" PetscInt64_FMT " wall sites (%" PetscInt64_FMT " equally near two faces)\n", hollow ? "container" : "solid wall on the lattice planes", worst, gb.obj[0].count, ties));
    PetscCall(Check(comm, worst <= 1e-12 && (hollow || ties > 0), "mDBC offsets equal the 2D box's to 1e-12 m"));
    PetscCall(GeometryDestroy(&gb));
    PetscCall(GeometryDestroy(&gm));
  }
  { // the icosphere's section against the circle of its radius (a 2D cylinder)
    const double R = 0.087;
    PetscCall(BuildCase(comm, "-sph_dim 2 -sph_dp 0.01 -sph_objects s -s_kind fluid -s_shape cylinder -s_center 0.1,0.1 -s_radius 0.087", &gb, pb));
    PetscCall(BuildCase(comm, "-sph_dim 2 -sph_dp 0.01 -sph_objects s -s_kind fluid -s_shape mesh -s_file " + dir + "/mesh_sphere.stl -s_translate 0,-0.1,0", &gm, pm));
    const MeshInfo *ms = MeshGetInfo(gm.obj[0].sh.mesh);
    const double    Nc = (double)gb.count, Nm = (double)gm.count, Pc = 2 * PETSC_PI * R;
    PetscCall(PetscPrintf(comm, "2D section of the icosphere: %" PetscInt64_FMT " segments, area %.6g m^2 (circle %.6g), N = %.0f (circle %.0f): |N - N_circle| dp^2 = %.3g, |N dp^2 - A| = %.3g, <= P dp = %.3g\n", ms->segments, ms->volume, PETSC_PI * R * R, Nm, Nc, std::fabs(Nm - Nc) * dp * dp, std::fabs(Nm * dp * dp - ms->volume), Pc * dp));
    PetscCall(Check(comm, std::fabs(Nm - Nc) * dp * dp <= Pc * dp && std::fabs(Nm * dp * dp - ms->volume) <= ms->area * dp, "count within P dp / dp^2 of the circle's and of the section's area"));
    PetscCall(GeometryDestroy(&gb));
    PetscCall(GeometryDestroy(&gm));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TestModel(MPI_Comm comm)
{
  // Blender's cylinder with a cap, 2 m tall: 256 triangles, at dp = 0.08 m.
  const std::string opts = "-sph_dp 0.08 -sph_objects m -m_shape mesh -m_kind fluid -m_file " + models + "/OBJ/empty_mat.obj -m_translate 0,0,1";
  const double      dp   = 0.08;
  Geometry          geo;
  ParticleMap       all;

  PetscFunctionBeginUser;
  PetscCall(BuildCase(comm, opts, &geo, all));
  PetscCall(GeometryView(&geo, PETSC_VIEWER_STDOUT_(comm)));
  const MeshInfo *m = MeshGetInfo(geo.obj[0].sh.mesh);
  const double    N = (double)geo.count;
  PetscCall(PetscPrintf(comm, "model: N dp^3 = %.6g, enclosed volume %.6g m^3, |N dp^3 - V| = %.3g <= A dp = %.3g\n", N * dp * dp * dp, m->volume, std::fabs(N * dp * dp * dp - m->volume), m->area * dp));
  PetscCall(Check(comm, std::fabs(N * dp * dp * dp - m->volume) <= m->area * dp, "N dp^3 within A dp of the enclosed volume"));
  PetscCall(Check(comm, IdsComplete(&geo, all), "global ids 0..N-1 once each"));
  PetscCall(CheckAsOneRank(comm, opts, all));
  PetscCall(GeometryDestroy(&geo));
  for (const char *ply : {"cube.ply", "cube_binary.ply"}) { // PLY, ASCII and binary: the unit cube in quads
    Geometry    gb;
    ParticleMap pb;
    PetscCall(BuildCase(comm, "-sph_dp 0.1 -sph_objects m -m_shape mesh -m_kind fluid -m_translate 0.013,0.021,0.007 -m_file " + models + "/PLY/" + ply, &geo, all));
    PetscCall(BuildCase(comm, "-sph_dp 0.1 -sph_objects m -m_shape box -m_kind fluid -m_box 0.013,0.021,0.007,1.013,1.021,1.007", &gb, pb));
    PetscCall(PetscPrintf(comm, "PLY/%s: %" PetscInt64_FMT " triangles, volume %.17g m^3, N = %" PetscInt64_FMT " (box object %" PetscInt64_FMT ")\n", ply, MeshGetInfo(geo.obj[0].sh.mesh)->triangles, MeshGetInfo(geo.obj[0].sh.mesh)->volume, geo.count, gb.count));
    PetscCall(Check(comm, !all.empty() && all == pb && std::fabs(MeshGetInfo(geo.obj[0].sh.mesh)->volume - 1) <= 1e-12, "the unit cube's volume and the box object's particles"));
    PetscCall(GeometryDestroy(&geo));
    PetscCall(GeometryDestroy(&gb));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Set-up time: geometry (read, tree, count) and particles, for a fluid mesh of -test_file at
// -test_dp, with -test_container a hollow wall around it too (see docs/validation.md).
static PetscErrorCode TestSpeed(MPI_Comm comm)
{
  char           file[PETSC_MAX_PATH_LEN] = "";
  PetscReal      dp = 0.01;
  PetscLogDouble t0, t1;
  PetscBool      container = PETSC_FALSE;
  Geometry       geo;
  ParticleMap    all;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test_file", file, sizeof(file), NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-test_dp", &dp, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-test_container", &container, NULL));
  const std::string m = " -m_shape mesh -m_kind fluid -m_file " + std::string(file), c = " -c_shape mesh -c_kind wall -c_hollow true -c_file " + std::string(file);
  PetscCall(PetscTime(&t0));
  PetscCall(BuildCase(comm, "-sph_dp " + Num(dp) + (container ? " -sph_objects c,m" + c : " -sph_objects m") + m, &geo, all));
  PetscCall(PetscTime(&t1));
  PetscCall(PetscPrintf(comm, "speed: %" PetscInt64_FMT " triangles, %" PetscInt64_FMT " particles (%" PetscInt64_FMT " of a container around the fluid), set-up %.2f s\n", MeshGetInfo(geo.obj[0].sh.mesh)->triangles, geo.count, container ? geo.obj[0].count : 0, t1 - t0));
  PetscCall(GeometryDestroy(&geo));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode RunTest(void)
{
  const char *const cases[] = {"box", "sphere", "model", "speed", "sheet", "section"};
  char              test[32] = "box", buf[PETSC_MAX_PATH_LEN] = ".";
  PetscInt          which;
  PetscBool         found;

  PetscFunctionBeginUser;
  PetscCall(ErrorsSetUp());
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test_case", test, sizeof(test), NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test_mesh_dir", buf, sizeof(buf), NULL));
  dir = buf;
  std::snprintf(buf, sizeof(buf), "%s", models.c_str());
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test_models", buf, sizeof(buf), NULL));
  models = buf;
  PetscCall(PetscEListFind(6, cases, test, &which, &found));
  const MPI_Comm comm = PETSC_COMM_WORLD;
  PetscCheck(found, comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown -test_case %s", test);
  if (which == 0) PetscCall(TestBox(comm));
  if (which == 1) PetscCall(TestSphere(comm));
  if (which == 2) PetscCall(TestModel(comm));
  if (which == 3) PetscCall(TestSpeed(comm));
  if (which == 4) PetscCall(TestSheet(comm));
  if (which == 5) PetscCall(TestSection(comm));
  PetscCall(PetscPrintf(comm, "%s\n", failed ? "FAIL" : "all checks passed"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  return GeometryTestMain(argc, argv, RunTest);
}
