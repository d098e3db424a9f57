// The case's objects (see geometry.h) and the particles they make on one global lattice.
#include "sph/geometry.h"
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

const char *const GeometryShapes[]     = {"box", "cylinder", "sphere", "bathymetry", "GeometryShape", "SHAPE_", NULL};
const char *const BathymetryProfiles[] = {"flat", "slope", "step", "file", "BathymetryProfile", "PROFILE_", NULL};
static const char *const Kinds[]       = {"fluid", "wall", NULL}; // a wall with a motion becomes KIND_MOVING

// The embedded default: Martin & Moyce's n^2 = 2 column (a = 2.25 in) in a narrow 3D tank.
static const PetscReal default_a = 0.05715;
// A site closer than this (in units of dp) to a surface counts as inside: surfaces on lattice
// planes must not be split by round-off, and a file bed must give the same sites as a formula.
static const PetscReal site_tol = 1e-6;

// Parses a bathymetry file (format in geometry.h). Returns "" or what is wrong, with the line.
static std::string ParseBathymetry(const char *path, PetscInt n[2], PetscReal grid[4], std::vector<PetscReal> &h)
{
  std::ifstream in(path);
  if (!in) return std::string("cannot read bathymetry file ") + path + ": " + std::strerror(errno);
  std::string line, tok;
  PetscInt    lineno = 0, rows = 0;
  bool        header = false;
  h.clear();
  while (std::getline(in, line)) {
    const std::string   where = std::string("bathymetry file ") + path + " line " + std::to_string(++lineno) + ": ";
    std::istringstream  ss(line.substr(0, line.find('#')));
    std::vector<double> vals;
    while (ss >> tok) {
      char        *end;
      const double v = std::strtod(tok.c_str(), &end);
      if (*end || !std::isfinite(v)) return where + "'" + tok + "' is not a number";
      vals.push_back(v);
    }
    if (vals.empty()) continue; // blank or comment
    if (!header) {
      if (vals.size() != 6) return where + "the header 'nx ny x0 y0 dx dy' has " + std::to_string(vals.size()) + " values, expected 6";
      for (PetscInt d = 0; d < 2; d++) {
        if (vals[d] != std::floor(vals[d]) || vals[d] < 2) {
          char num[32];
          std::snprintf(num, sizeof(num), "%g", vals[d]);
          return where + (d ? "ny " : "nx ") + num + " must be an integer of at least 2";
        }
        n[d] = (PetscInt)vals[d];
      }
      for (PetscInt d = 0; d < 4; d++) grid[d] = vals[2 + d];
      if (grid[2] <= 0 || grid[3] <= 0) return where + "dx and dy must be positive";
      header = true;
    } else {
      if (rows == n[1]) return where + "more than ny = " + std::to_string(n[1]) + " rows of heights";
      if ((PetscInt)vals.size() != n[0]) return where + "row " + std::to_string(rows) + " has " + std::to_string(vals.size()) + " heights, expected nx = " + std::to_string(n[0]);
      h.insert(h.end(), vals.begin(), vals.end());
      rows++;
    }
  }
  if (!header) return std::string("bathymetry file ") + path + ": no header line 'nx ny x0 y0 dx dy'";
  if (rows < n[1]) return std::string("bathymetry file ") + path + ": " + std::to_string(rows) + " rows of heights, expected ny = " + std::to_string(n[1]);
  return "";
}

// Rank 0 reads the file, every rank gets the grid or the same error.
static PetscErrorCode BathymetryRead(MPI_Comm comm, const char name[], Bathymetry *bed)
{
  PetscMPIInt            rank;
  PetscInt               n[2] = {0, 0};
  PetscReal              grid[4];
  std::vector<PetscReal> h;
  std::string            err;
  int                    len;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) err = ParseBathymetry(bed->file, n, grid, h);
  len = (int)err.size();
  PetscCallMPI(MPI_Bcast(&len, 1, MPI_INT, 0, comm));
  err.resize(len);
  PetscCallMPI(MPI_Bcast(&err[0], len, MPI_CHAR, 0, comm));
  PetscCheck(len == 0, comm, PETSC_ERR_FILE_UNEXPECTED, "object %s: %s", name, err.c_str());
  PetscCallMPI(MPI_Bcast(n, 2, MPIU_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(grid, 4, MPIU_REAL, 0, comm));
  bed->nx = n[0];
  bed->ny = n[1];
  bed->x0 = grid[0];
  bed->y0 = grid[1];
  bed->dx = grid[2];
  bed->dy = grid[3];
  PetscCall(PetscMalloc1(n[0] * n[1], &bed->height));
  if (rank == 0) PetscCall(PetscArraycpy(bed->height, h.data(), n[0] * n[1]));
  PetscCallMPI(MPI_Bcast(bed->height, (PetscMPIInt)(n[0] * n[1]), MPIU_REAL, 0, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscReal BedHeight(const Bathymetry *b, PetscReal x, PetscReal y)
{
  switch (b->profile) {
  case PROFILE_FLAT:
    return b->z0;
  case PROFILE_SLOPE:
    return b->z0 + PetscMax(0, x - b->slope_start) * std::tan(b->slope_angle * PETSC_PI / 180);
  case PROFILE_STEP:
    return x >= b->step_x ? b->z0 + b->step_height : b->z0;
  case PROFILE_FILE: {
    // Bilinear in the grid cell holding (x, y); the region lies inside the grid.
    const PetscReal u = (x - b->x0) / b->dx, w = (y - b->y0) / b->dy;
    const PetscInt  i = PetscMin(PetscMax((PetscInt)std::floor(u), 0), b->nx - 2), j = PetscMin(PetscMax((PetscInt)std::floor(w), 0), b->ny - 2);
    const PetscReal fu = u - i, fw = w - j, *h = b->height + j * b->nx + i;
    return (1 - fw) * ((1 - fu) * h[0] + fu * h[1]) + fw * ((1 - fu) * h[b->nx] + fu * h[b->nx + 1]);
  }
  }
  return 0;
}

// Whether p lies in the solid box, cylinder or sphere, grown by `grow` on every side but the
// top (+z of a box, the far end of a cylinder), which grows by `grow_top`.
static bool InSolid(const GeometryObject *o, const PetscReal p[3], PetscReal grow, PetscReal grow_top, PetscReal tol)
{
  PetscReal r[3], along = 0, r2 = 0;
  switch (o->shape) {
  case SHAPE_BOX:
    for (PetscInt d = 0; d < 3; d++)
      if (p[d] < o->box[d] - grow - tol || p[d] > o->box[d + 3] + (d == 2 ? grow_top : grow) + tol) return false;
    return true;
  case SHAPE_CYLINDER:
    for (PetscInt d = 0; d < 3; d++) {
      r[d] = p[d] - o->center[d];
      along += r[d] * o->axis[d];
      r2 += r[d] * r[d];
    }
    return along >= -grow - tol && along <= o->length + grow_top + tol && r2 - along * along <= PetscSqr(o->radius + grow + tol);
  case SHAPE_SPHERE:
    for (PetscInt d = 0; d < 3; d++) r2 += PetscSqr(p[d] - o->center[d]);
    return r2 <= PetscSqr(o->radius + grow + tol);
  case SHAPE_BATHYMETRY:
    break;
  }
  return false;
}

// Whether object o fills the lattice site at p.
static bool Holds(const GeometryObject *o, PetscReal dp, const PetscReal p[3])
{
  const PetscReal tol = site_tol * dp, t = o->layers * dp;
  if (o->shape == SHAPE_BATHYMETRY) {
    const PetscReal *R = o->bed.region;
    if (p[0] < R[0] - tol || p[0] > R[2] + tol || p[1] < R[1] - tol || p[1] > R[3] + tol) return false;
    const PetscReal f = BedHeight(&o->bed, p[0], p[1]);
    return p[2] > f - t + tol && p[2] <= f + tol; // exactly `layers` sites per column
  }
  if (!o->hollow) return InSolid(o, p, 0, 0, tol);
  return InSolid(o, p, t, o->lid ? t : 0, tol) && !InSolid(o, p, 0, 0, tol);
}

// The box holding every point the object can fill, and the lattice sites in it.
static void ObjectExtent(const Geometry *geo, GeometryObject *o)
{
  const PetscReal t = o->layers * geo->dp, grow = o->hollow ? t : 0, grow_top = o->hollow && o->lid ? t : 0;
  PetscReal      *e = o->extent;
  switch (o->shape) {
  case SHAPE_BOX:
    for (PetscInt d = 0; d < 3; d++) {
      e[d]     = o->box[d] - grow;
      e[d + 3] = o->box[d + 3] + (d == 2 ? grow_top : grow);
    }
    break;
  case SHAPE_CYLINDER: // the axis segment, widened by the end discs' half-widths
    for (PetscInt d = 0; d < 3; d++) {
      const PetscReal a = o->center[d] - grow * o->axis[d], b = o->center[d] + (o->length + grow_top) * o->axis[d];
      const PetscReal w = (o->radius + grow) * std::sqrt(PetscMax(0, 1 - o->axis[d] * o->axis[d]));
      e[d]              = PetscMin(a, b) - w;
      e[d + 3]          = PetscMax(a, b) + w;
    }
    break;
  case SHAPE_SPHERE:
    for (PetscInt d = 0; d < 3; d++) {
      e[d]     = o->center[d] - o->radius - grow;
      e[d + 3] = o->center[d] + o->radius + grow;
    }
    break;
  case SHAPE_BATHYMETRY: {
    const Bathymetry *b = &o->bed;
    PetscReal         fmin = b->z0, fmax = b->z0;
    if (b->profile == PROFILE_SLOPE || b->profile == PROFILE_STEP) {
      const PetscReal top = BedHeight(b, b->region[2], b->region[1]);
      fmin                = PetscMin(fmin, top);
      fmax                = PetscMax(fmax, top);
    } else if (b->profile == PROFILE_FILE) { // bilinear stays within the samples
      fmin = fmax = b->height[0];
      for (PetscInt i = 0; i < b->nx * b->ny; i++) {
        fmin = PetscMin(fmin, b->height[i]);
        fmax = PetscMax(fmax, b->height[i]);
      }
    }
    e[0] = b->region[0];
    e[1] = b->region[1];
    e[2] = fmin - t;
    e[3] = b->region[2];
    e[4] = b->region[3];
    e[5] = fmax;
  } break;
  }
  for (PetscInt d = 0; d < 3; d++) {
    o->lo[d] = (PetscInt)std::ceil((e[d] - geo->origin[d]) / geo->dp - 0.5 - site_tol);
    o->hi[d] = (PetscInt)std::floor((e[d + 3] - geo->origin[d]) / geo->dp - 0.5 + site_tol);
  }
}

// Calls visit(p, idx, owner, held) for every lattice site some object fills, in k, j, i
// order: held has bit g set when object g fills it; owner is the first wall (in -sph_objects
// order) that does, else the first fluid object.
template <class Visit>
static void ForEachSite(const Geometry *geo, Visit visit)
{
  PetscInt order[GEOMETRY_MAX_OBJECTS], n = 0;
  for (PetscInt pass = 0; pass < 2; pass++)
    for (PetscInt g = 0; g < geo->nobj; g++)
      if ((geo->obj[g].kind == KIND_FLUID) == (pass == 1)) order[n++] = g;
  PetscInt idx[3];
  for (idx[2] = geo->lo[2]; idx[2] <= geo->hi[2]; idx[2]++)
    for (idx[1] = geo->lo[1]; idx[1] <= geo->hi[1]; idx[1]++)
      for (idx[0] = geo->lo[0]; idx[0] <= geo->hi[0]; idx[0]++) {
        PetscReal p[3];
        for (PetscInt d = 0; d < 3; d++) p[d] = geo->origin[d] + (idx[d] + 0.5) * geo->dp;
        unsigned held  = 0;
        PetscInt owner = -1;
        for (PetscInt q = 0; q < n; q++) {
          const GeometryObject *o = &geo->obj[order[q]];
          bool                  in = true;
          for (PetscInt d = 0; d < 3 && in; d++) in = idx[d] >= o->lo[d] && idx[d] <= o->hi[d];
          if (!in || !Holds(o, geo->dp, p)) continue;
          held |= 1u << order[q];
          if (owner < 0) owner = order[q];
        }
        if (owner >= 0) visit(p, idx, owner, held);
      }
}

// Reads object o's options (prefix "NAME_"). builtin: o holds the default dam break's values,
// so nothing is required.
static PetscErrorCode ObjectSetFromOptions(MPI_Comm comm, Geometry *geo, GeometryObject *o, PetscBool builtin)
{
  char            prefix[GEOMETRY_NAME_LEN + 1];
  PetscInt        shape = o->shape, kind = o->kind == KIND_FLUID ? 0 : 1, profile = o->bed.profile;
  const PetscBool req        = (PetscBool)!builtin;
  PetscBool       region_set = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", o->name));
  PetscOptionsBegin(comm, prefix, "Geometry object (one of -sph_objects)", NULL);
  PetscCall(ObjectOptionsChoice(PetscOptionsObject, "-shape", "Shape: box, cylinder, sphere or bathymetry (required)", GeometryShapes, SHAPE_BATHYMETRY + 1, &shape, req));
  o->shape = (GeometryShape)shape;
  if (o->shape == SHAPE_BATHYMETRY && !builtin) kind = 1;
  PetscCall(ObjectOptionsChoice(PetscOptionsObject, "-kind", "Particles: fluid or wall (required; a bathymetry is a wall)", Kinds, 2, &kind, (PetscBool)(req && o->shape != SHAPE_BATHYMETRY)));
  o->kind = kind ? KIND_WALL : KIND_FLUID;
  PetscCheck(o->shape != SHAPE_BATHYMETRY || o->kind == KIND_WALL, comm, PETSC_ERR_ARG_WRONG, "object %s: a bathymetry is made of wall particles: -%skind fluid is not allowed", o->name, prefix);
  switch (o->shape) {
  case SHAPE_BOX:
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-box", "Box xmin,ymin,zmin,xmax,ymax,zmax [m] (required; hollow: the inner faces)", 6, o->box, req, PETSC_FALSE, NULL));
    for (PetscInt d = 0; d < 3; d++) PetscCheck(o->box[d + 3] > o->box[d], comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s: -%sbox is empty along %c: [%g, %g]", o->name, prefix, (char)('x' + d), (double)o->box[d], (double)o->box[d + 3]);
    break;
  case SHAPE_CYLINDER:
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-center", "Centre of the near end x,y,z [m] (required)", 3, o->center, req, PETSC_FALSE, NULL));
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-axis", "Axis from the near end to the far end x,y,z, normalised (default 0,0,1)", 3, o->axis, PETSC_FALSE, PETSC_TRUE, NULL));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-radius", "Radius [m] (required; hollow: the inner radius)", &o->radius, req, OBJECT_REAL_POSITIVE));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-length", "Length along the axis [m] (required; hollow: the inside length)", &o->length, req, OBJECT_REAL_POSITIVE));
    break;
  case SHAPE_SPHERE:
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-center", "Centre x,y,z [m] (required)", 3, o->center, req, PETSC_FALSE, NULL));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-radius", "Radius [m] (required; hollow: the inner radius)", &o->radius, req, OBJECT_REAL_POSITIVE));
    break;
  case SHAPE_BATHYMETRY: {
    Bathymetry *b = &o->bed;
    PetscCall(ObjectOptionsChoice(PetscOptionsObject, "-profile", "Bed profile z = f(x,y): flat, slope, step or file (required)", BathymetryProfiles, PROFILE_FILE + 1, &profile, req));
    b->profile = (BathymetryProfile)profile;
    PetscCall(ObjectOptionsVector(PetscOptionsObject, "-region", "Bed region xmin,ymin,xmax,ymax [m] (required; profile file: default the file's grid)", 4, b->region, (PetscBool)(req && b->profile != PROFILE_FILE), PETSC_FALSE, &region_set));
    if (b->profile == PROFILE_FILE) {
      PetscBool set;
      PetscCall(PetscOptionsString("-file", "Bed heights: a line 'nx ny x0 y0 dx dy', then ny rows of nx heights [m]; '#' comments (required)", NULL, "", b->file, sizeof(b->file), &set));
      PetscCheck(set, comm, PETSC_ERR_ARG_WRONG, "object %s: -%sfile is required with -%sprofile file", o->name, prefix, prefix);
    } else PetscCall(ObjectOptionsReal(PetscOptionsObject, "-z0", "Bed height [m] (slope: before the beach, step: before the step; default 0)", &b->z0, PETSC_FALSE, OBJECT_REAL_ANY));
    if (b->profile == PROFILE_SLOPE) {
      PetscCall(ObjectOptionsReal(PetscOptionsObject, "-slope_start", "x where the beach begins to rise along +x [m] (default 0)", &b->slope_start, PETSC_FALSE, OBJECT_REAL_ANY));
      PetscCall(ObjectOptionsReal(PetscOptionsObject, "-slope_angle", "Beach angle to the horizontal [degrees] (required)", &b->slope_angle, req, OBJECT_REAL_ANY));
      PetscCheck(std::fabs(b->slope_angle) < 90, comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s: -%sslope_angle %g must lie in (-90, 90) degrees", o->name, prefix, (double)b->slope_angle);
    }
    if (b->profile == PROFILE_STEP) {
      PetscCall(ObjectOptionsReal(PetscOptionsObject, "-step_x", "x of the step: the bed is z0 + step_height from there on [m] (required)", &b->step_x, req, OBJECT_REAL_ANY));
      PetscCall(ObjectOptionsReal(PetscOptionsObject, "-step_height", "Height of the step [m] (required)", &b->step_height, req, OBJECT_REAL_ANY));
    }
  } break;
  }
  if (o->kind != KIND_WALL) o->hollow = PETSC_FALSE; // the built-in tank made fluid: a solid box
  if (o->kind == KIND_WALL && o->shape != SHAPE_BATHYMETRY) {
    PetscCall(PetscOptionsBool("-hollow", "A container: the wall is -NAME_layers lattice layers outside the surface (default false: filled)", NULL, o->hollow, &o->hollow, NULL));
    if (o->hollow && o->shape != SHAPE_SPHERE) PetscCall(PetscOptionsBool("-lid", "Close the container's top (box: +z; cylinder: the far end) (default false: open)", NULL, o->lid, &o->lid, NULL));
  }
  if (o->hollow || o->shape == SHAPE_BATHYMETRY) {
    PetscCall(PetscOptionsInt("-layers", "Wall thickness in lattice layers (default 3)", NULL, o->layers, &o->layers, NULL));
    PetscCheck(o->layers >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s: -%slayers %" PetscInt_FMT " must be at least 1", o->name, prefix, o->layers);
  }
  PetscOptionsEnd();

  if (o->kind == KIND_WALL) {
    PetscCall(MotionSetFromOptions(comm, prefix, &o->motion));
    if (o->motion.type != MOTION_NONE) o->kind = KIND_MOVING;
  }
  if (o->shape == SHAPE_BATHYMETRY) {
    Bathymetry *b = &o->bed;
    if (b->profile == PROFILE_FILE) {
      PetscCall(BathymetryRead(comm, o->name, b));
      const PetscReal grid[4] = {b->x0, b->y0, b->x0 + (b->nx - 1) * b->dx, b->y0 + (b->ny - 1) * b->dy}, tol = site_tol * geo->dp;
      if (!region_set) PetscCall(PetscArraycpy(b->region, grid, 4));
      PetscCheck(b->region[0] >= grid[0] - tol && b->region[1] >= grid[1] - tol && b->region[2] <= grid[2] + tol && b->region[3] <= grid[3] + tol, comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s: -%sregion [%g, %g] x [%g, %g] exceeds the grid of bathymetry file %s, [%g, %g] x [%g, %g]", o->name, prefix, (double)b->region[0], (double)b->region[2], (double)b->region[1], (double)b->region[3], b->file, (double)grid[0], (double)grid[2], (double)grid[1], (double)grid[3]);
    }
    for (PetscInt d = 0; d < 2; d++) PetscCheck(b->region[d + 2] > b->region[d], comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s: -%sregion is empty along %c: [%g, %g]", o->name, prefix, (char)('x' + d), (double)b->region[d], (double)b->region[d + 2]);
  }
  ObjectExtent(geo, o);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode ObjectCheckName(MPI_Comm comm, const char list[], const char name[])
{
  size_t len;

  PetscFunctionBeginUser;
  PetscCall(PetscStrlen(name, &len));
  PetscCheck(len > 0 && len < GEOMETRY_NAME_LEN, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s: object name '%s' must have 1 to %d characters", list, name, GEOMETRY_NAME_LEN - 1);
  PetscCheck(std::isalpha((unsigned char)name[0]), comm, PETSC_ERR_ARG_WRONG, "%s: object name '%s' must start with a letter (it prefixes the object's options)", list, name);
  for (size_t c = 0; c < len; c++) PetscCheck(std::isalnum((unsigned char)name[c]) || name[c] == '_', comm, PETSC_ERR_ARG_WRONG, "%s: object name '%s' may hold only letters, digits and '_'", list, name);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The default dam break: tank (inner faces [0,6a] x [0,0.4a] x [0,2.5a], open top) and column.
static void DefaultObjects(Geometry *geo)
{
  const PetscReal a = default_a, tank[6] = {0, 0, 0, 6 * a, 0.4 * a, 2.5 * a}, col[6] = {0, 0, 0, a, 0.4 * a, 2 * a};
  geo->nobj                              = 2;
  GeometryObject *t = &geo->obj[0], *c = &geo->obj[1];
  std::strcpy(t->name, "tank");
  std::strcpy(c->name, "column");
  t->shape = c->shape = SHAPE_BOX;
  t->kind             = KIND_WALL;
  c->kind             = KIND_FLUID;
  t->hollow           = PETSC_TRUE;
  for (PetscInt i = 0; i < 6; i++) {
    t->box[i] = tank[i];
    c->box[i] = col[i];
  }
}

PetscErrorCode GeometrySetFromOptions(MPI_Comm comm, Geometry *geo)
{
  char     *names[GEOMETRY_MAX_OBJECTS + 1];
  PetscInt  n = GEOMETRY_MAX_OBJECTS + 1, no = 3;
  PetscBool given, origin_set;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(geo, sizeof(*geo)));
  geo->dp = default_a / 10;
  PetscOptionsBegin(comm, NULL, "Geometry options", NULL);
  PetscCall(PetscOptionsReal("-sph_dp", "Particle spacing [m] (default a/10 = 0.005715, the default dam break's)", NULL, geo->dp, &geo->dp, NULL));
  PetscCall(PetscOptionsRealArray("-sph_lattice_origin", "Lattice origin x,y,z [m]: particles sit at origin + (i + 1/2) dp (default 0,0,0)", NULL, geo->origin, &no, &origin_set));
  PetscCall(PetscOptionsStringArray("-sph_objects", "Objects of the case NAME1,NAME2,...; each reads -NAME_shape, -NAME_kind, ... Walls take lattice sites before fluids, earlier objects before later ones (default: the dam break, tank,column)", NULL, names, &n, &given));
  PetscOptionsEnd();
  PetscCheck(geo->dp > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_dp %g must be positive", (double)geo->dp);
  PetscCheck(!origin_set || no == 3, comm, PETSC_ERR_ARG_WRONG, "-sph_lattice_origin takes 3 values, got %" PetscInt_FMT, no);
  if (given) {
    PetscCheck(n >= 1 && n <= GEOMETRY_MAX_OBJECTS, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_objects lists %s%" PetscInt_FMT " objects: give 1 to %d", n > GEOMETRY_MAX_OBJECTS ? "more than " : "", PetscMin(n, GEOMETRY_MAX_OBJECTS), GEOMETRY_MAX_OBJECTS);
    geo->nobj = n;
    for (PetscInt g = 0; g < n; g++) {
      PetscCall(ObjectCheckName(comm, "-sph_objects", names[g]));
      PetscCall(PetscStrncpy(geo->obj[g].name, names[g], GEOMETRY_NAME_LEN));
      for (PetscInt h = 0; h < g; h++) {
        PetscBool same;
        PetscCall(PetscStrcmp(geo->obj[h].name, names[g], &same));
        PetscCheck(!same, comm, PETSC_ERR_ARG_WRONG, "-sph_objects lists object %s twice", names[g]);
      }
    }
    for (PetscInt g = 0; g < n; g++) PetscCall(PetscFree(names[g]));
  } else DefaultObjects(geo);

  for (PetscInt g = 0; g < geo->nobj; g++) {
    GeometryObject *o = &geo->obj[g];
    o->layers         = 3;
    o->axis[2]        = 1;
    PetscCall(ObjectSetFromOptions(comm, geo, o, (PetscBool)!given));
    if (o->kind == KIND_FLUID) geo->Hmax = PetscMax(geo->Hmax, o->extent[5] - o->extent[2]);
    else geo->nwall++;
    if (o->kind == KIND_MOVING) geo->nmoving++;
    for (PetscInt d = 0; d < 3; d++) {
      geo->lo[d] = g ? PetscMin(geo->lo[d], o->lo[d]) : o->lo[d];
      geo->hi[d] = g ? PetscMax(geo->hi[d], o->hi[d]) : o->hi[d];
    }
  }
  PetscCheck(geo->nwall < geo->nobj, comm, PETSC_ERR_ARG_WRONG, "the case has no fluid: give one of -sph_objects -NAME_kind fluid");

  // Count each object's particles, so that an object that makes none is an error now.
  PetscInt64 held[GEOMETRY_MAX_OBJECTS] = {0};
  PetscInt   ilo[GEOMETRY_MAX_OBJECTS][3], ihi[GEOMETRY_MAX_OBJECTS][3];
  ForEachSite(geo, [&](const PetscReal *, const PetscInt idx[3], PetscInt owner, unsigned mask) {
    GeometryObject *o = &geo->obj[owner];
    for (PetscInt d = 0; d < 3; d++) {
      ilo[owner][d] = o->count ? PetscMin(ilo[owner][d], idx[d]) : idx[d];
      ihi[owner][d] = o->count ? PetscMax(ihi[owner][d], idx[d]) : idx[d];
    }
    o->count++;
    geo->count++;
    for (PetscInt g = 0; g < geo->nobj; g++)
      if (mask >> g & 1) {
        held[g]++;
        if (g != owner && geo->obj[g].kind == KIND_FLUID && geo->obj[owner].kind != KIND_FLUID) geo->obj[g].carved++;
      }
  });
  for (PetscInt g = 0; g < geo->nobj; g++) {
    GeometryObject *o = &geo->obj[g];
    PetscCheck(held[g] > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s holds no lattice site: it is thinner than dp = %g m or lies between the sites", o->name, (double)geo->dp);
    if (o->count == 0 && o->kind == KIND_FLUID) SETERRQ(comm, PETSC_ERR_ARG_WRONG, "object %s makes no particles: walls take %" PetscInt64_FMT " of its %" PetscInt64_FMT " lattice sites, earlier fluid objects the rest", o->name, o->carved, held[g]);
    PetscCheck(o->count > 0, comm, PETSC_ERR_ARG_WRONG, "object %s makes no particles: its %" PetscInt64_FMT " lattice sites all belong to earlier wall objects", o->name, held[g]);
    for (PetscInt d = 0; d < 3; d++) {
      o->pbox[d]     = geo->origin[d] + ilo[g][d] * geo->dp;
      o->pbox[d + 3] = geo->origin[d] + (ihi[g][d] + 1) * geo->dp;
    }
  }
  // Boxes of the particles: all of them, and the fluid ones.
  for (PetscInt pass = 0; pass < 2; pass++) {
    PetscReal *b   = pass ? geo->fluid_bbox : geo->bbox;
    bool       any = false;
    for (PetscInt g = 0; g < geo->nobj; g++) {
      const GeometryObject *o = &geo->obj[g];
      if (pass && o->kind != KIND_FLUID) continue;
      for (PetscInt d = 0; d < 3; d++) {
        b[d]     = any ? PetscMin(b[d], o->pbox[d]) : o->pbox[d];
        b[d + 3] = any ? PetscMax(b[d + 3], o->pbox[d + 3]) : o->pbox[d + 3];
      }
      any = true;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode GeometryCheckDomain(MPI_Comm comm, const Geometry *geo, const PetscReal lo[3], const PetscReal hi[3])
{
  PetscFunctionBeginUser;
  for (PetscInt g = 0; g < geo->nobj; g++) {
    const GeometryObject *o = &geo->obj[g];
    const PetscReal      *b = o->pbox;
    bool                  outside = false;
    for (PetscInt d = 0; d < 3; d++) outside = outside || b[d + 3] <= lo[d] || b[d] >= hi[d];
    PetscCheck(!outside, comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s lies entirely outside -sph_domain [%g, %g] x [%g, %g] x [%g, %g]: its particles span [%g, %g] x [%g, %g] x [%g, %g]", o->name, (double)lo[0], (double)hi[0], (double)lo[1], (double)hi[1], (double)lo[2], (double)hi[2], (double)b[0], (double)b[3], (double)b[1], (double)b[4], (double)b[2], (double)b[5]);
    for (PetscInt d = 0; d < 3; d++) PetscCheck(b[d] >= lo[d] && b[d + 3] <= hi[d], comm, PETSC_ERR_ARG_OUTOFRANGE, "object %s: its particles span [%g, %g] along %c, outside -sph_domain [%g, %g]", o->name, (double)b[d], (double)b[d + 3], (char)('x' + d), (double)lo[d], (double)hi[d]);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The object's shape and parameters, for GeometryView.
static PetscErrorCode ObjectDescribe(const GeometryObject *o, char buf[], size_t len)
{
  const PetscReal *b = o->box, *c = o->center, *k = o->axis, *R = o->bed.region;
  char             shape[PETSC_MAX_PATH_LEN + 256], wall[64] = "";

  PetscFunctionBeginUser;
  switch (o->shape) {
  case SHAPE_BOX:
    PetscCall(PetscSNPrintf(shape, sizeof(shape), "box [%g, %g] x [%g, %g] x [%g, %g]%s", (double)b[0], (double)b[3], (double)b[1], (double)b[4], (double)b[2], (double)b[5], o->hollow ? " (inner faces)" : ""));
    break;
  case SHAPE_CYLINDER:
    PetscCall(PetscSNPrintf(shape, sizeof(shape), "cylinder from (%g, %g, %g) along (%g, %g, %g), radius %g, length %g", (double)c[0], (double)c[1], (double)c[2], (double)k[0], (double)k[1], (double)k[2], (double)o->radius, (double)o->length));
    break;
  case SHAPE_SPHERE:
    PetscCall(PetscSNPrintf(shape, sizeof(shape), "sphere centre (%g, %g, %g), radius %g", (double)c[0], (double)c[1], (double)c[2], (double)o->radius));
    break;
  case SHAPE_BATHYMETRY: {
    const Bathymetry *bed = &o->bed;
    char              prof[PETSC_MAX_PATH_LEN + 128];
    switch (bed->profile) {
    case PROFILE_FLAT:
      PetscCall(PetscSNPrintf(prof, sizeof(prof), "flat at z = %g", (double)bed->z0));
      break;
    case PROFILE_SLOPE:
      PetscCall(PetscSNPrintf(prof, sizeof(prof), "slope: z = %g, rising at %g degrees from x = %g", (double)bed->z0, (double)bed->slope_angle, (double)bed->slope_start));
      break;
    case PROFILE_STEP:
      PetscCall(PetscSNPrintf(prof, sizeof(prof), "step: z = %g, %g higher from x = %g", (double)bed->z0, (double)bed->step_height, (double)bed->step_x));
      break;
    case PROFILE_FILE:
      PetscCall(PetscSNPrintf(prof, sizeof(prof), "file %s, %" PetscInt_FMT " x %" PetscInt_FMT " heights from (%g, %g) every (%g, %g)", bed->file, bed->nx, bed->ny, (double)bed->x0, (double)bed->y0, (double)bed->dx, (double)bed->dy));
      break;
    }
    PetscCall(PetscSNPrintf(shape, sizeof(shape), "bathymetry over [%g, %g] x [%g, %g], %s", (double)R[0], (double)R[2], (double)R[1], (double)R[3], prof));
  } break;
  }
  if (o->shape == SHAPE_BATHYMETRY) PetscCall(PetscSNPrintf(wall, sizeof(wall), ", %" PetscInt_FMT " layers", o->layers));
  else if (o->hollow) {
    const char *ends = o->shape == SHAPE_SPHERE ? "" : o->shape == SHAPE_BOX ? (o->lid ? ", closed top" : ", open top") : (o->lid ? ", closed at both ends" : ", open at the far end");
    PetscCall(PetscSNPrintf(wall, sizeof(wall), ", hollow, %" PetscInt_FMT " layers%s", o->layers, ends));
  }
  PetscCall(PetscSNPrintf(buf, len, "%s%s", shape, wall));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode GeometryView(const Geometry *geo, PetscViewer viewer)
{
  char desc[PETSC_MAX_PATH_LEN + 512];

  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer, "geometry: dp %g m, lattice origin (%g, %g, %g) m, %" PetscInt_FMT " objects, %" PetscInt64_FMT " particles, tallest fluid object %g m\n", (double)geo->dp, (double)geo->origin[0], (double)geo->origin[1], (double)geo->origin[2], geo->nobj, geo->count, (double)geo->Hmax));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  for (PetscInt g = 0; g < geo->nobj; g++) {
    const GeometryObject *o = &geo->obj[g];
    PetscCall(ObjectDescribe(o, desc, sizeof(desc)));
    if (o->kind == KIND_FLUID) PetscCall(PetscViewerASCIIPrintf(viewer, "%s (group %" PetscInt_FMT "): fluid %s: %" PetscInt64_FMT " particles, %" PetscInt64_FMT " sites carved out by walls\n", o->name, g, desc, o->count, o->carved));
    else PetscCall(PetscViewerASCIIPrintf(viewer, "%s (group %" PetscInt_FMT "): %s %s: %" PetscInt64_FMT " particles\n", o->name, g, o->kind == KIND_WALL ? "wall" : "moving wall", desc, o->count));
    if (o->kind == KIND_MOVING) {
      PetscCall(PetscViewerASCIIPushTab(viewer));
      PetscCall(MotionView(&o->motion, viewer));
      PetscCall(PetscViewerASCIIPopTab(viewer));
    }
  }
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Hydrostatic pressure (gravity along -z) of a particle of object g at x: a fluid particle
// under the top of its own object; a wall particle under the deepest fluid object whose
// footprint, widened by the wall's thickness (layers dp, 3 dp for a solid wall; so walls beside
// and below it count), holds it.
static PetscReal HydrostaticPressure(const Geometry *geo, const Physics *ph, PetscInt g, const PetscReal x[3])
{
  const GeometryObject *o   = &geo->obj[g];
  const PetscReal       rgz = -ph->rho0 * ph->g[2];
  if (o->kind == KIND_FLUID) return PetscMax(0, rgz * (o->extent[5] - x[2]));
  const PetscReal margin = o->layers * geo->dp;
  PetscReal       p      = 0;
  for (PetscInt f = 0; f < geo->nobj; f++) {
    const PetscReal *e = geo->obj[f].extent;
    if (geo->obj[f].kind != KIND_FLUID || x[0] < e[0] - margin || x[0] > e[3] + margin || x[1] < e[1] - margin || x[1] > e[4] + margin || x[2] > e[5]) continue;
    p = PetscMax(p, rgz * (e[5] - x[2]));
  }
  return p;
}

// The point of the object's fluid-side surface nearest to wall site x: a container's inner
// surface (a solid's own surface) from outside (inside); a bed's from its tangent plane.
static void NearestSurfacePoint(const GeometryObject *o, PetscReal dp, const PetscBool periodic[3], const PetscReal x[3], PetscReal q[3])
{
  PetscReal r[3], along = 0, rad2 = 0;
  for (PetscInt d = 0; d < 3; d++) q[d] = x[d];
  switch (o->shape) {
  case SHAPE_BOX:
    // A box's faces across a periodic direction are seams, not surfaces.
    if (o->hollow) { // clamped into the box: corners and edges give diagonal offsets
      for (PetscInt d = 0; d < 3; d++)
        if (!periodic[d]) q[d] = PetscMin(PetscMax(x[d], o->box[d]), o->box[d + 3]);
    } else { // the nearest face
      PetscInt  dmin = -1, side = 0;
      PetscReal best = PETSC_MAX_REAL;
      for (PetscInt d = 0; d < 3; d++)
        for (PetscInt e = 0; e < 2 && !periodic[d]; e++) {
          const PetscReal dist = e ? o->box[d + 3] - x[d] : x[d] - o->box[d];
          if (dist < best) best = dist, dmin = d, side = e;
        }
      if (dmin >= 0) q[dmin] = o->box[dmin + 3 * side];
    }
    break;
  case SHAPE_CYLINDER: {
    for (PetscInt d = 0; d < 3; d++) {
      r[d] = x[d] - o->center[d];
      along += r[d] * o->axis[d];
    }
    PetscReal rr[3];
    for (PetscInt d = 0; d < 3; d++) {
      rr[d] = r[d] - along * o->axis[d];
      rad2 += rr[d] * rr[d];
    }
    const PetscReal rad = std::sqrt(rad2);
    PetscReal       a = along, scale = 1; // q = centre + a axis + scale rr
    if (o->hollow) {
      a = PetscMin(PetscMax(along, 0), o->length);
      if (rad > o->radius) scale = o->radius / rad;
    } else {
      const PetscReal to_side = o->radius - rad, to_end = PetscMin(along, o->length - along);
      if (to_side < to_end && rad > 0) scale = o->radius / rad;
      else a = along < o->length - along ? 0 : o->length;
    }
    for (PetscInt d = 0; d < 3; d++) q[d] = o->center[d] + a * o->axis[d] + scale * rr[d];
  } break;
  case SHAPE_SPHERE: {
    for (PetscInt d = 0; d < 3; d++) {
      r[d] = x[d] - o->center[d];
      rad2 += r[d] * r[d];
    }
    const PetscReal rad = std::sqrt(rad2);
    if (rad > 0)
      for (PetscInt d = 0; d < 3; d++) q[d] = o->center[d] + o->radius * r[d] / rad;
  } break;
  case SHAPE_BATHYMETRY: { // along the normal (-f_x, -f_y, 1) of the tangent plane at (x, y)
    const PetscReal fx = (BedHeight(&o->bed, x[0] + dp, x[1]) - BedHeight(&o->bed, x[0] - dp, x[1])) / (2 * dp);
    const PetscReal fy = (BedHeight(&o->bed, x[0], x[1] + dp) - BedHeight(&o->bed, x[0], x[1] - dp)) / (2 * dp);
    const PetscReal n2 = 1 + fx * fx + fy * fy, dist = (BedHeight(&o->bed, x[0], x[1]) - x[2]) / n2; // (f - z)/|n| along n/|n|
    q[0] += -fx * dist;
    q[1] += -fy * dist;
    q[2] += dist;
  } break;
  }
}

void GeometryGhostOffset(const Geometry *geo, PetscInt group, const PetscBool periodic[3], const PetscReal x[3], PetscReal off[3])
{
  const GeometryObject *o = &geo->obj[group];
  PetscReal             q[3];
  if (o->kind == KIND_FLUID) {
    for (PetscInt d = 0; d < 3; d++) off[d] = 0;
    return;
  }
  NearestSurfacePoint(o, geo->dp, periodic, x, q);
  for (PetscInt d = 0; d < 3; d++) off[d] = 2 * (q[d] - x[d]);
}

PetscErrorCode GeometryCreateParticles(const Geometry *geo, const Physics *ph, const Domain *dom, DM sw)
{
  MPI_Comm    comm;
  PetscMPIInt rank;
  struct Site {
    PetscReal  x[3];
    PetscInt   group;
    PetscInt64 gid;
  };
  std::vector<Site> mine;
  PetscInt64        gid = 0;
  const PetscReal   m   = ph->rho0 * geo->dp * geo->dp * geo->dp;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  // Every rank enumerates every site (so global ids do not depend on the rank count) and keeps
  // those in its own cells.
  ForEachSite(geo, [&](const PetscReal x[3], const PetscInt *, PetscInt owner, unsigned) {
    if (DomainInside(dom, x) && DomainOwner(dom, x) == rank) mine.push_back({{x[0], x[1], x[2]}, owner, gid});
    gid++;
  });

  ParticleFields pf;
  PetscCall(DMSwarmSetLocalSizes(sw, (PetscInt)mine.size(), 1024));
  PetscCall(ParticlesGetFields(sw, &pf));
  for (PetscInt i = 0; i < pf.n; i++) {
    const Site           &s = mine[i];
    const GeometryObject *o = &geo->obj[s.group];
    PetscReal             x[3], a[3];
    // A moving wall starts with its law's velocity; MotionEvaluate gives x = x0 at t = 0.
    MotionEvaluate(&o->motion, s.x, 0, x, &pf.v[3 * i], a);
    for (PetscInt d = 0; d < 3; d++) pf.x[3 * i + d] = pf.x0[3 * i + d] = s.x[d];
    GeometryGhostOffset(geo, s.group, dom->periodic, s.x, &pf.ghost[3 * i]);
    pf.p[i]     = HydrostaticPressure(geo, ph, s.group, s.x);
    pf.rho[i]   = PhysicsDensity(ph, pf.p[i]);
    pf.m[i]     = m;
    pf.kind[i]  = o->kind;
    pf.group[i] = s.group;
    pf.gid[i]   = s.gid;
    pf.rank[i]  = rank;
  }
  PetscCall(ParticlesRestoreFields(sw, &pf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode GeometryDestroy(Geometry *geo)
{
  PetscFunctionBeginUser;
  for (PetscInt g = 0; g < geo->nobj; g++) PetscCall(PetscFree(geo->obj[g].bed.height));
  PetscFunctionReturn(PETSC_SUCCESS);
}
