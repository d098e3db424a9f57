#pragma once
// The shapes of geometry objects (geometry.h): which lattice sites they fill, the box that holds
// them, the nearest point of their fluid-side surface (for mDBC ghost nodes), and bathymetry beds.
// Mesh shapes (CAD files) are queried through mesh.h.
#include <petscviewer.h>
#include <cmath>
#include "sph/compat.h"
#include "sph/mesh.h"

typedef enum { SHAPE_BOX = 0, SHAPE_CYLINDER, SHAPE_SPHERE, SHAPE_BATHYMETRY, SHAPE_MESH } GeometryShape;
typedef enum { PROFILE_FLAT = 0, PROFILE_SLOPE, PROFILE_STEP, PROFILE_FILE } BathymetryProfile;
extern const char *const GeometryShapes[];
extern const char *const BathymetryProfiles[];

// A bed surface z = f(x, y) over region, filled for f - layers dp < z <= f.
typedef struct {
  PetscReal         region[4];   // xmin,ymin,xmax,ymax [m]
  BathymetryProfile profile;
  PetscReal         z0;          // flat: the bed height; slope, step: before the beach or step [m]
  PetscReal         slope_start; // slope: x where the beach begins to rise [m]
  PetscReal         slope_angle; // slope: angle to the horizontal [degrees]
  PetscReal         step_x;      // step: x of the step [m]
  PetscReal         step_height; // step: its height [m]
  char              file[PETSC_MAX_PATH_LEN];
  PetscInt          nx, ny;      // file: samples along x and y
  PetscReal         x0, y0, dx, dy;
  PetscReal        *height;      // file: height[j nx + i] at (x0 + i dx, y0 + j dy), PetscMalloc'd
} Bathymetry;

typedef struct {
  GeometryShape type;
  PetscBool     hollow;    // walls: a container, the wall outside the surface
  PetscBool     lid;       // hollow box: closed at the top; hollow cylinder: closed at the far end
  PetscInt      layers;    // wall thickness in lattice layers (hollow shapes, bathymetry)
  PetscReal     box[6];    // box: xmin,ymin,zmin,xmax,ymax,zmax [m]
  PetscReal     center[3]; // cylinder: centre of its near end; sphere: centre [m]
  PetscReal     axis[3];   // cylinder: unit axis, from the near end to the far end
  PetscReal     radius, length;
  Bathymetry    bed;
  char          file[PETSC_MAX_PATH_LEN]; // mesh: the CAD file
  MeshSurface  *mesh;      // mesh: the surface after the transform (closed: it has an inside)
  PetscInt      side;      // mesh walls: 0 filled or hollow; 1 (-1): layers on the front (back)
} Shape;

// A site closer than this (in units of dp) to a surface counts as inside: surfaces on lattice
// planes must not be split by round-off, and a file bed must give the same sites as a formula.
#define SHAPE_SITE_TOL 1e-6

// The lattice sites origin + (i + 1/2) dp within [lo, hi] along one axis: i in [*i0, *i1].
static inline void ShapeSiteRange(PetscReal origin, PetscReal dp, PetscReal lo, PetscReal hi, PetscInt *i0, PetscInt *i1)
{
  *i0 = (PetscInt)std::ceil((lo - origin) / dp - 0.5 - SHAPE_SITE_TOL);
  *i1 = (PetscInt)std::floor((hi - origin) / dp - 0.5 + SHAPE_SITE_TOL);
}

// Reads bed->file on rank 0 into bed (format in geometry.h); every rank gets the grid or the
// same error, which names the object.
PetscErrorCode BathymetryRead(MPI_Comm comm, const char name[], PetscInt dim, Bathymetry *bed);
// The bed's options (prefix "NAME_"), within the object's options block (req: they are
// required); *region_set: -NAME_region was given.
PetscErrorCode BathymetryOptions(PetscOptionItems *PetscOptionsObject, const char name[], PetscInt dim, PetscBool req, Bathymetry *b, PetscBool *region_set);
// A file bed read (BathymetryRead) and its region checked against it (the file's grid by default).
PetscErrorCode BathymetrySetUp(MPI_Comm comm, const char name[], PetscInt dim, PetscReal dp, PetscBool region_set, Bathymetry *b);
PetscReal      BathymetryHeight(const Bathymetry *b, PetscReal x, PetscReal y);
// Whether the shape fills the lattice site at p (spacing dp).
bool ShapeHolds(const Shape *s, PetscReal dp, const PetscReal p[3]);
// The box e = xmin,ymin,zmin,xmax,ymax,zmax holding every point the shape can fill.
void ShapeExtent(const Shape *s, PetscReal dp, PetscReal e[6]);
// The mDBC ghost offset of the wall site x, 2 (q - x) for q the point of the fluid-side surface
// nearest to it: a container's inner surface (a solid's own surface) from outside (inside); a
// bed's from its tangent plane. A box's faces across a periodic direction are seams, not
// surfaces, and so are a cylinder's ends if its axis lies along one (in 2D: y); a mesh's faces
// are all surfaces.
void ShapeGhostOffset(const Shape *s, PetscReal dp, const PetscBool periodic[3], const PetscReal x[3], PetscReal off[3]);
// The shape and its parameters in words, for GeometryView.
PetscErrorCode ShapeDescribe(const Shape *s, char buf[], size_t len);
