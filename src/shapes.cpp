// The shapes of geometry objects (shapes.h).
#include "sph/shapes.h"
#include "sph/errors.h"
#include "sph/object_options.h"
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

const char *const GeometryShapes[]     = {"box", "cylinder", "sphere", "bathymetry", "mesh", "GeometryShape", "SHAPE_", NULL};
const char *const BathymetryProfiles[] = {"flat", "slope", "step", "file", "BathymetryProfile", "PROFILE_", NULL};

// Parses a bathymetry file (format in geometry.h; in 2D one row, ny = 1). Returns "" or what is
// wrong, with the line.
static std::string ParseBathymetry(const char *path, PetscInt dim, PetscInt n[2], PetscReal grid[4], std::vector<PetscReal> &h)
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
        if (d == 1 && dim == 2) {
          if (vals[1] != 1) return where + "ny must be 1 with -sph_dim 2 (one row of heights along x)";
        } else if (vals[d] != std::floor(vals[d]) || vals[d] < 2) {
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

PetscErrorCode BathymetryRead(MPI_Comm comm, const char name[], PetscInt dim, Bathymetry *bed)
{
  PetscMPIInt            rank;
  PetscInt               n[2] = {0, 0};
  PetscReal              grid[4];
  std::vector<PetscReal> h;
  std::string            err;
  int                    len;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) err = ParseBathymetry(bed->file, dim, n, grid, h);
  len = (int)err.size();
  PetscCallMPI(MPI_Bcast(&len, 1, MPI_INT, 0, comm));
  err.resize(len);
  PetscCallMPI(MPI_Bcast(&err[0], len, MPI_CHAR, 0, comm));
  PetscCheck(len == 0, comm, SPH_ERR_INPUT, "object %s: %s", name, err.c_str());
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

PetscReal BathymetryHeight(const Bathymetry *b, PetscReal x, PetscReal y)
{
  switch (b->profile) {
  case PROFILE_FLAT:
    return b->z0;
  case PROFILE_SLOPE:
    return b->z0 + PetscMax(0, x - b->slope_start) * std::tan(b->slope_angle * PETSC_PI / 180);
  case PROFILE_STEP:
    return x >= b->step_x ? b->z0 + b->step_height : b->z0;
  case PROFILE_FILE: {
    // Bilinear in the grid cell holding (x, y); the region lies inside the grid. One row (2D): linear in x.
    const PetscReal u = (x - b->x0) / b->dx, w = (y - b->y0) / b->dy;
    if (b->ny == 1) {
      const PetscInt i = PetscMin(PetscMax((PetscInt)std::floor(u), 0), b->nx - 2);
      return (1 - (u - i)) * b->height[i] + (u - i) * b->height[i + 1];
    }
    const PetscInt  i = PetscMin(PetscMax((PetscInt)std::floor(u), 0), b->nx - 2), j = PetscMin(PetscMax((PetscInt)std::floor(w), 0), b->ny - 2);
    const PetscReal fu = u - i, fw = w - j, *h = b->height + j * b->nx + i;
    return (1 - fw) * ((1 - fu) * h[0] + fu * h[1]) + fw * ((1 - fu) * h[b->nx] + fu * h[b->nx + 1]);
  }
  }
  return 0;
}

// Whether p lies in the solid box, cylinder or sphere, grown by `grow` on every side but the
// top (+z of a box, the far end of a cylinder), which grows by `grow_top`.
static bool InSolid(const Shape *o, const PetscReal p[3], PetscReal grow, PetscReal grow_top, PetscReal tol)
{
  PetscReal r[3], along = 0, r2 = 0;
  switch (o->type) {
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
  case SHAPE_MESH:
    break;
  }
  return false;
}

bool ShapeHolds(const Shape *o, PetscReal dp, const PetscReal p[3])
{
  const PetscReal tol = SHAPE_SITE_TOL * dp, t = o->layers * dp;
  if (o->type == SHAPE_BATHYMETRY) {
    const PetscReal *R = o->bed.region;
    if (p[0] < R[0] - tol || p[0] > R[2] + tol || p[1] < R[1] - tol || p[1] > R[3] + tol) return false;
    const PetscReal f = BathymetryHeight(&o->bed, p[0], p[1]);
    return p[2] > f - t + tol && p[2] <= f + tol; // exactly `layers` sites per column
  }
  if (o->type == SHAPE_MESH) { // a container's wall: within layers dp outside the surface
    if (o->side) return MeshOnSide(o->mesh, p, o->side, t, tol);
    if (!o->hollow) return MeshHolds(o->mesh, p, tol);
    return MeshShellHolds(o->mesh, p, t, tol);
  }
  if (!o->hollow) return InSolid(o, p, 0, 0, tol);
  return InSolid(o, p, t, o->lid ? t : 0, tol) && !InSolid(o, p, 0, 0, tol);
}

void ShapeExtent(const Shape *o, PetscReal dp, PetscReal e[6])
{
  const PetscReal t = o->layers * dp, grow = o->hollow ? t : 0, grow_top = o->hollow && o->lid ? t : 0;
  switch (o->type) {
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
      const PetscReal top = BathymetryHeight(b, b->region[2], b->region[1]);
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
  case SHAPE_MESH:
    for (PetscInt d = 0; d < 3; d++) {
      e[d]     = MeshGetInfo(o->mesh)->bbox[d] - (o->side ? t : grow);
      e[d + 3] = MeshGetInfo(o->mesh)->bbox[d + 3] + (o->side ? t : grow);
    }
    break;
  }
}

// The point q of the fluid-side surface nearest to x (ShapeGhostOffset), but for meshes.
static void NearestSurfacePoint(const Shape *o, PetscReal dp, const PetscBool periodic[3], const PetscReal x[3], PetscReal q[3])
{
  PetscReal r[3], along = 0, rad2 = 0;
  for (PetscInt d = 0; d < 3; d++) q[d] = x[d];
  switch (o->type) {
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
    bool            ends = true;          // its ends are seams along a seam axis (2D: y)
    for (PetscInt d = 0; d < 3; d++)
      if (periodic[d] && std::fabs(o->axis[d]) == 1) ends = false;
    if (!ends) {
      if (rad > 0) scale = o->radius / rad;
    } else if (o->hollow) {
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
    const PetscReal fx = (BathymetryHeight(&o->bed, x[0] + dp, x[1]) - BathymetryHeight(&o->bed, x[0] - dp, x[1])) / (2 * dp);
    const PetscReal fy = (BathymetryHeight(&o->bed, x[0], x[1] + dp) - BathymetryHeight(&o->bed, x[0], x[1] - dp)) / (2 * dp);
    const PetscReal n2 = 1 + fx * fx + fy * fy, dist = (BathymetryHeight(&o->bed, x[0], x[1]) - x[2]) / n2; // (f - z)/|n| along n/|n|
    q[0] += -fx * dist;
    q[1] += -fy * dist;
    q[2] += dist;
  } break;
  case SHAPE_MESH:
    break;
  }
}

void ShapeGhostOffset(const Shape *o, PetscReal dp, const PetscBool periodic[3], const PetscReal x[3], PetscReal off[3])
{
  PetscReal q[3];
  if (o->type == SHAPE_MESH) MeshGhostOffset(o->mesh, x, off); // computed so that a box's file gives a box's offsets
  else {
    NearestSurfacePoint(o, dp, periodic, x, q);
    for (PetscInt d = 0; d < 3; d++) off[d] = 2 * (q[d] - x[d]);
  }
}

PetscErrorCode ShapeDescribe(const Shape *o, char buf[], size_t len)
{
  const PetscReal *b = o->box, *c = o->center, *k = o->axis, *R = o->bed.region;
  char             shape[PETSC_MAX_PATH_LEN + 256], wall[64] = "";

  PetscFunctionBeginUser;
  switch (o->type) {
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
  case SHAPE_MESH: {
    const MeshInfo *m = MeshGetInfo(o->mesh);
    char            sec[128] = "";
    if (m->segments) PetscCall(PetscSNPrintf(sec, sizeof(sec), ", its section y = 0: %" PetscInt64_FMT " segments, perimeter %g m, area %g m^2", m->segments, (double)m->area, (double)m->volume));
    else PetscCall(PetscSNPrintf(sec, sizeof(sec), ", area %g m^2, enclosed volume %g m^3", (double)m->area, (double)m->volume));
    PetscCall(PetscSNPrintf(shape, sizeof(shape), "mesh %s: %" PetscInt64_FMT " triangles, box [%g, %g] x [%g, %g] x [%g, %g]%s%s", o->file, m->triangles, (double)m->bbox[0], (double)m->bbox[3], (double)m->bbox[1], (double)m->bbox[4], (double)m->bbox[2], (double)m->bbox[5], sec, o->hollow ? " (inner surface)" : ""));
  } break;
  }
  if (o->type == SHAPE_BATHYMETRY) PetscCall(PetscSNPrintf(wall, sizeof(wall), ", %" PetscInt_FMT " layers", o->layers));
  else if (o->side) PetscCall(PetscSNPrintf(wall, sizeof(wall), ", %" PetscInt_FMT " layers on its %s", o->layers, o->side > 0 ? "front" : "back"));
  else if (o->hollow) {
    const char *ends = o->type == SHAPE_SPHERE || o->type == SHAPE_MESH ? "" : o->type == SHAPE_BOX ? (o->lid ? ", closed top" : ", open top") : (o->lid ? ", closed at both ends" : ", open at the far end");
    PetscCall(PetscSNPrintf(wall, sizeof(wall), ", hollow, %" PetscInt_FMT " layers%s", o->layers, ends));
  }
  PetscCall(PetscSNPrintf(buf, len, "%s%s", shape, wall));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The options of a bathymetry bed (prefix "NAME_"), within the object's options block.
PetscErrorCode BathymetryOptions(PetscOptionItems *PetscOptionsObject, const char name[], PetscInt dim, PetscBool req, Bathymetry *b, PetscBool *region_set)
{
  const MPI_Comm comm    = PetscOptionsObject->comm;
  const char    *prefix  = PetscOptionsObject->prefix;
  PetscInt       profile = b->profile;

  PetscFunctionBeginUser;
  PetscCall(ObjectOptionsChoice(PetscOptionsObject, "-profile", "Bed profile z = f(x,y): flat, slope, step or file (required)", BathymetryProfiles, PROFILE_FILE + 1, &profile, req));
  b->profile = (BathymetryProfile)profile;
  PetscCall(ObjectOptionsVector(PetscOptionsObject, "-region", "Bed region xmin,ymin,xmax,ymax [m] (required; profile file: default the file's grid)", dim, SPACE_HBOX, b->region, (PetscBool)(req && b->profile != PROFILE_FILE), PETSC_FALSE, region_set));
  if (b->profile == PROFILE_FILE) {
    PetscBool set;
    PetscCall(PetscOptionsString("-file", "Bed heights: a line 'nx ny x0 y0 dx dy', then ny rows of nx heights [m]; '#' comments (required)", NULL, "", b->file, sizeof(b->file), &set));
    PetscCheck(set, comm, SPH_ERR_INPUT, "object %s: -%sfile is required with -%sprofile file", name, prefix, prefix);
  } else PetscCall(ObjectOptionsReal(PetscOptionsObject, "-z0", "Bed height [m] (slope: before the beach, step: before the step; default 0)", &b->z0, PETSC_FALSE, OBJECT_REAL_ANY));
  if (b->profile == PROFILE_SLOPE) {
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-slope_start", "x where the beach begins to rise along +x [m] (default 0)", &b->slope_start, PETSC_FALSE, OBJECT_REAL_ANY));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-slope_angle", "Beach angle to the horizontal [degrees] (required)", &b->slope_angle, req, OBJECT_REAL_ANY));
    PetscCheck(std::fabs(b->slope_angle) < 90, comm, SPH_ERR_INPUT, "object %s: -%sslope_angle %g must lie in (-90, 90) degrees", name, prefix, (double)b->slope_angle);
  }
  if (b->profile == PROFILE_STEP) {
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-step_x", "x of the step: the bed is z0 + step_height from there on [m] (required)", &b->step_x, req, OBJECT_REAL_ANY));
    PetscCall(ObjectOptionsReal(PetscOptionsObject, "-step_height", "Height of the step [m] (required)", &b->step_height, req, OBJECT_REAL_ANY));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

// A bed's file read and its region checked against it (the file's grid by default).
PetscErrorCode BathymetrySetUp(MPI_Comm comm, const char name[], PetscInt dim, PetscReal dp, PetscBool region_set, Bathymetry *b)
{
  char prefix[OBJECT_NAME_LEN + 1];

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", name));
  if (b->profile == PROFILE_FILE) {
    PetscCall(BathymetryRead(comm, name, dim, b));
    const PetscReal W = SPACE_HALF_WIDTH, tol = SHAPE_SITE_TOL * dp; // in 2D the one row holds across y
    const PetscReal grid[4] = {b->x0, dim == 2 ? -W : b->y0, b->x0 + (b->nx - 1) * b->dx, dim == 2 ? W : b->y0 + (b->ny - 1) * b->dy};
    if (!region_set) PetscCall(PetscArraycpy(b->region, grid, 4));
    PetscCheck(b->region[0] >= grid[0] - tol && b->region[1] >= grid[1] - tol && b->region[2] <= grid[2] + tol && b->region[3] <= grid[3] + tol, comm, SPH_ERR_INPUT, "object %s: -%sregion [%g, %g] x [%g, %g] exceeds the grid of bathymetry file %s, [%g, %g] x [%g, %g]", name, prefix, (double)b->region[0], (double)b->region[2], (double)b->region[1], (double)b->region[3], b->file, (double)grid[0], (double)grid[2], (double)grid[1], (double)grid[3]);
  }
  for (PetscInt d = 0; d < 2; d++) PetscCheck(b->region[d + 2] > b->region[d], comm, SPH_ERR_INPUT, "object %s: -%sregion is empty along %c: [%g, %g]", name, prefix, (char)('x' + d), (double)b->region[d], (double)b->region[d + 2]);
  PetscFunctionReturn(PETSC_SUCCESS);
}
