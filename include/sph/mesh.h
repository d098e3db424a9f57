#pragma once
// Surfaces read from CAD files, for -NAME_shape mesh (geometry.h): a triangle mesh read through
// assimp (STL ASCII and binary, OBJ, PLY, ...), transformed, and held in CGAL's AABB tree, which
// answers the inside test and the nearest surface point in O(log T) for T triangles. CGAL's
// headers stay in src/mesh.cpp: here the mesh is an opaque handle.
#include <petscsys.h>
#include "sph/compat.h"

typedef struct MeshSurface MeshSurface;

// Applied to the file's coordinates in this order: scale, rotate, translate.
typedef struct {
  PetscReal scale[3];     // factors along x, y, z
  PetscReal axis[3];      // rotation axis (unit), through the origin
  PetscReal angle;        // rotation angle [degrees], right-handed about axis
  PetscReal translate[3]; // [m]
} MeshTransform;

typedef struct {
  PetscInt64 triangles;      // non-degenerate triangles
  PetscInt64 boundary_edges; // edges of one triangle only (0: closed)
  PetscInt64 nonmanifold;    // edges of more than two triangles
  PetscBool  closed;         // no such edges, and a manifold surface: it has an inside
  PetscBool  oriented;       // the file's triangles agree in orientation (kept as they are)
  PetscBool  self_intersecting; // some of its triangles cross others (CGAL): no well-defined inside
  PetscReal  bbox[6];        // xmin,ymin,zmin,xmax,ymax,zmax after the transform [m]
  PetscReal  area;           // [m^2] (2D: the section's perimeter [m])
  PetscReal  volume;         // enclosed volume (closed meshes; else 0) [m^3] (2D: the section's area [m^2])
  PetscInt64 segments;       // 2D: the section's segments (else 0)
} MeshInfo;

// Reads file on rank 0, transforms it and builds the tree on every rank. Errors (the same on
// every rank) name the object and the file: unreadable, an unknown format, no triangles.
// Vertices that are equal after reading are one vertex, so a closed STL is closed here. A
// closed mesh is turned to face outwards; an open one keeps the file's orientation if its
// triangles agree.
// In 2D (dim 2) the object is the section with the plane y = 0 (an error if there is none):
// distances, nearest points and sides are those of the section's segments, in the plane, and
// the info's area and volume are the section's perimeter and area.
PetscErrorCode MeshRead(MPI_Comm comm, const char name[], const char file[], const MeshTransform *tf, PetscInt dim, MeshSurface **mesh);
PetscErrorCode MeshDestroy(MeshSurface **mesh);
const MeshInfo *MeshGetInfo(const MeshSurface *mesh);
// Whether p lies inside the closed mesh or within distance tol of its surface.
bool MeshHolds(const MeshSurface *mesh, const PetscReal p[3], PetscReal tol);
// Whether p lies outside the closed mesh, farther than tol from it and at most t + tol (a
// container's wall).
bool MeshShellHolds(const MeshSurface *mesh, const PetscReal p[3], PetscReal t, PetscReal tol);
// Whether p lies within distance t of the surface on its front (side = 1: where the normals
// of the faces nearest to p point, the normals by the right-hand rule of the file's vertex
// order) or back (side = -1), or within tol of it. Near an open mesh's border a nearest point
// on the border counts by its face's normal: the layer ends in a rounded rim.
bool MeshOnSide(const MeshSurface *mesh, const PetscReal p[3], PetscInt side, PetscReal t, PetscReal tol);
// off = 2 (q - x), q the surface point nearest to x (the mDBC ghost offset). Of several equally
// near points the one whose offset points most along x, then y, then z, towards -x before +x:
// the order in which a built-in box takes its faces, so a box read from a file gives the same.
void MeshGhostOffset(const MeshSurface *mesh, const PetscReal x[3], PetscReal off[3]);
