// Surfaces read from CAD files (mesh.h): assimp reads, CGAL answers the queries.
#include "sph/mesh.h"
#include "sph/errors.h"
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3                                          Point;
typedef CGAL::Surface_mesh<Point>                           TriMesh;
typedef CGAL::Side_of_triangle_mesh<TriMesh, K>             SideOf;
typedef SideOf::AABB_tree                                   Tree;
typedef std::array<double, 3>                               Vec;
typedef std::vector<K::Segment_3>::const_iterator           SegmentIt;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, SegmentIt>>> SegmentTree;

struct MeshSurface {
  TriMesh                    tm;
  Tree                       tree;
  SideOf                    *side = nullptr; // closed meshes only
  std::vector<Vec>           corner;         // 3 per face, in face-index order
  bool                       plane = false;  // 2D: the queries are on the section y = 0
  std::vector<K::Segment_3>  segment;        // 2D: the section, a segment per triangle crossing y = 0
  std::vector<Vec>           normal;         // 2D: each segment's unit normal in the plane, outwards
  SegmentTree                stree;
  MeshInfo                   info;
};

static Vec Sub(const Vec &a, const Vec &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
static double Dot(const Vec &a, const Vec &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static Vec Cross(const Vec &a, const Vec &b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// x' = R (S x) + T: R about the unit axis by angle (Rodrigues); no rotation for angle 0, so
// that unrotated coordinates stay exact.
static Vec Transform(const MeshTransform *tf, const aiVector3D &v)
{
  const Vec s = {tf->scale[0] * v.x, tf->scale[1] * v.y, tf->scale[2] * v.z};
  Vec       r = s;
  if (tf->angle != 0) {
    const double a = tf->angle * PETSC_PI / 180, c = std::cos(a), sn = std::sin(a);
    const Vec    k = {tf->axis[0], tf->axis[1], tf->axis[2]}, kxs = Cross(k, s);
    const double ks = Dot(k, s);
    for (int d = 0; d < 3; d++) r[d] = c * s[d] + sn * kxs[d] + (1 - c) * ks * k[d];
  }
  for (int d = 0; d < 3; d++) r[d] += tf->translate[d];
  return r;
}

// Reads file into vertices xyz (transformed; equal ones merged) and triangles tri (degenerate
// ones dropped). Returns "" or what is wrong.
static std::string ReadSoup(const char file[], const MeshTransform *tf, std::vector<double> &xyz, std::vector<PetscInt> &tri)
{
  FILE *fp = std::fopen(file, "rb");
  if (!fp) return std::string("cannot read mesh file ") + file + ": " + std::strerror(errno);
  std::fclose(fp);
  Assimp::Importer imp;
  // Node transforms baked in, polygons split into triangles, lines and points set apart.
  const aiScene *sc = imp.ReadFile(file, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!sc) { // a file assimp parses that has no surface ends up in its check "No output meshes"
    const std::string why = imp.GetErrorString();
    if (why.find("No output meshes") != std::string::npos) return std::string("mesh file ") + file + " has no triangles (assimp: " + why + ")";
    return std::string("mesh file ") + file + ": unknown format or unreadable (assimp: " + why + ")";
  }
  std::map<Vec, PetscInt> index;
  for (unsigned m = 0; m < sc->mNumMeshes; m++) {
    const aiMesh         *me = sc->mMeshes[m];
    std::vector<PetscInt> id(me->mNumVertices);
    for (unsigned v = 0; v < me->mNumVertices; v++) {
      const Vec p = Transform(tf, me->mVertices[v]);
      const auto in = index.emplace(p, (PetscInt)index.size());
      if (in.second) xyz.insert(xyz.end(), p.begin(), p.end());
      id[v] = in.first->second;
    }
    for (unsigned f = 0; f < me->mNumFaces; f++) {
      const aiFace &fc = me->mFaces[f];
      if (fc.mNumIndices != 3) continue;
      const PetscInt a = id[fc.mIndices[0]], b = id[fc.mIndices[1]], c = id[fc.mIndices[2]];
      if (a != b && b != c && c != a) tri.insert(tri.end(), {a, b, c});
    }
  }
  if (tri.empty()) return std::string("mesh file ") + file + " has no triangles";
  return "";
}

// Edges of one triangle (the border) and of more than two, from the triangles' vertex ids.
static void CountEdges(const std::vector<PetscInt> &tri, MeshInfo *info)
{
  std::map<std::pair<PetscInt, PetscInt>, int> uses;
  for (size_t t = 0; t < tri.size(); t += 3)
    for (int e = 0; e < 3; e++) {
      const PetscInt a = tri[t + e], b = tri[t + (e + 1) % 3];
      uses[{PetscMin(a, b), PetscMax(a, b)}]++;
    }
  info->boundary_edges = info->nonmanifold = 0;
  for (const auto &u : uses) {
    if (u.second == 1) info->boundary_edges++;
    if (u.second > 2) info->nonmanifold++;
  }
}

// The CGAL mesh of the soup, oriented (outward if closed), its tree, measures and corners.
static void Build(const std::vector<double> &xyz, const std::vector<PetscInt> &tri, MeshSurface *m)
{
  std::vector<Point>               pts;
  std::vector<std::vector<size_t>> polys;
  for (size_t i = 0; i < xyz.size(); i += 3) pts.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  for (size_t t = 0; t < tri.size(); t += 3) polys.push_back({(size_t)tri[t], (size_t)tri[t + 1], (size_t)tri[t + 2]});
  CountEdges(tri, &m->info);
  // The file's orientation is kept where it is consistent: it says which side is the front.
  m->info.oriented = PMP::is_polygon_soup_a_polygon_mesh(polys) ? PETSC_TRUE : PETSC_FALSE;
  if (!m->info.oriented) PMP::orient_polygon_soup(pts, polys);
  PMP::polygon_soup_to_polygon_mesh(pts, polys, m->tm);
  const bool closed = m->info.boundary_edges == 0 && m->info.nonmanifold == 0 && CGAL::is_closed(m->tm);
  m->info.closed    = closed ? PETSC_TRUE : PETSC_FALSE;
  m->info.volume    = closed ? PMP::volume(m->tm) : 0;
  if (m->info.volume < 0) {
    PMP::reverse_face_orientations(m->tm);
    m->info.volume = -m->info.volume;
  }
  m->info.self_intersecting = PMP::does_self_intersect(m->tm) ? PETSC_TRUE : PETSC_FALSE;
  m->info.area      = PMP::area(m->tm);
  m->info.triangles = (PetscInt64)m->tm.number_of_faces();
  m->tree.insert(faces(m->tm).first, faces(m->tm).second, m->tm);
  m->tree.build();
  m->tree.accelerate_distance_queries();
  if (closed) m->side = new SideOf(m->tree);
  const CGAL::Bbox_3 b = m->tree.bbox();
  for (int d = 0; d < 3; d++) m->info.bbox[d] = b.min(d), m->info.bbox[d + 3] = b.max(d);
  m->corner.resize(3 * m->tm.number_of_faces());
  for (TriMesh::Face_index f : faces(m->tm)) {
    int k = 0;
    for (TriMesh::Vertex_index v : vertices_around_face(m->tm.halfedge(f), m->tm)) {
      const Point &p          = m->tm.point(v);
      m->corner[3 * f.idx() + k++] = {p.x(), p.y(), p.z()};
    }
  }
}

// 2D: the section of the surface with the plane y = 0, a segment per triangle that crosses it
// (triangles in the plane are left out; an edge in it counts once), each with the normal of its triangle turned into the
// plane; its length is the perimeter, and by the divergence theorem its area sum (m . n) L / 2.
static void BuildSection(MeshSurface *m)
{
  for (size_t f = 0; f < m->corner.size() / 3; f++) {
    const Vec       *c = &m->corner[3 * f];
    std::vector<Vec> pts;
    for (int e = 0; e < 3; e++) {
      const Vec &a = c[e], &b = c[(e + 1) % 3];
      if (a[1] == 0) pts.push_back(a);
      if ((a[1] < 0 && b[1] > 0) || (a[1] > 0 && b[1] < 0)) {
        const double t = a[1] / (a[1] - b[1]);
        pts.push_back({a[0] + t * (b[0] - a[0]), 0.0, a[2] + t * (b[2] - a[2])});
      }
    }
    // An edge in the plane is shared by two triangles: the one on the side y > 0 gives it.
    const int in_plane = (c[0][1] == 0) + (c[1][1] == 0) + (c[2][1] == 0);
    if (pts.size() != 2 || pts[0] == pts[1] || (in_plane == 2 && c[0][1] + c[1][1] + c[2][1] < 0)) continue;
    const Vec    n3 = Cross(Sub(c[1], c[0]), Sub(c[2], c[0])), d = Sub(pts[1], pts[0]);
    const double L = std::sqrt(Dot(d, d)), sgn = d[2] * n3[0] - d[0] * n3[2] >= 0 ? 1 : -1;
    const Vec    n = {sgn * d[2] / L, 0.0, -sgn * d[0] / L}, mid = {0.5 * (pts[0][0] + pts[1][0]), 0.0, 0.5 * (pts[0][2] + pts[1][2])};
    m->segment.emplace_back(Point(pts[0][0], 0, pts[0][2]), Point(pts[1][0], 0, pts[1][2]));
    m->normal.push_back(n);
    m->info.area += L;
    m->info.volume += 0.5 * Dot(mid, n) * L;
  }
  m->info.segments = (PetscInt64)m->segment.size();
  m->stree.insert(m->segment.begin(), m->segment.end());
  m->stree.build();
  m->stree.accelerate_distance_queries();
}

PetscErrorCode MeshRead(MPI_Comm comm, const char name[], const char file[], const MeshTransform *tf, PetscInt dim, MeshSurface **mesh)
{
  PetscMPIInt           rank;
  std::vector<double>   xyz;
  std::vector<PetscInt> tri;
  std::string           err;
  PetscInt64            n[2];
  int                   len;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) err = ReadSoup(file, tf, xyz, tri);
  len = (int)err.size();
  PetscCallMPI(MPI_Bcast(&len, 1, MPI_INT, 0, comm));
  err.resize(len);
  PetscCallMPI(MPI_Bcast(&err[0], len, MPI_CHAR, 0, comm));
  PetscCheck(len == 0, comm, SPH_ERR_INPUT, "object %s: %s", name, err.c_str());
  n[0] = (PetscInt64)xyz.size();
  n[1] = (PetscInt64)tri.size();
  PetscCallMPI(MPI_Bcast(n, 2, MPIU_INT64, 0, comm));
  xyz.resize(n[0]);
  tri.resize(n[1]);
  PetscCallMPI(MPI_Bcast(xyz.data(), (PetscMPIInt)n[0], MPI_DOUBLE, 0, comm));
  PetscCallMPI(MPI_Bcast(tri.data(), (PetscMPIInt)n[1], MPIU_INT, 0, comm));
  *mesh = new MeshSurface;
  Build(xyz, tri, *mesh);
  if (dim == 2) {
    MeshInfo *info = &(*mesh)->info;
    (*mesh)->plane = true;
    info->area = info->volume = 0;
    BuildSection(*mesh);
    PetscCheck(!(*mesh)->segment.empty(), comm, SPH_ERR_INPUT, "object %s: mesh file %s does not cross the plane y = 0 (its box spans y in [%g, %g]): in 2D an object is its section there", name, file, (double)info->bbox[1], (double)info->bbox[4]);
    if (!info->closed) info->volume = 0;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MeshDestroy(MeshSurface **mesh)
{
  PetscFunctionBeginUser;
  if (*mesh) delete (*mesh)->side;
  delete *mesh;
  *mesh = nullptr;
  PetscFunctionReturn(PETSC_SUCCESS);
}

const MeshInfo *MeshGetInfo(const MeshSurface *mesh) { return &mesh->info; }

// Whether some point of the surface lies within distance r of p: the tree stops at the first
// triangle the ball touches.
static bool Within(const MeshSurface *m, const PetscReal p[3], PetscReal r)
{
  const K::Sphere_3 ball(Point(p[0], p[1], p[2]), r * r);
  return m->plane ? m->stree.do_intersect(ball) : m->tree.do_intersect(ball);
}

bool MeshHolds(const MeshSurface *m, const PetscReal p[3], PetscReal tol)
{
  for (int d = 0; d < 3; d++)
    if (p[d] < m->info.bbox[d] - tol || p[d] > m->info.bbox[d + 3] + tol) return false;
  return (*m->side)(Point(p[0], p[1], p[2])) != CGAL::ON_UNBOUNDED_SIDE || Within(m, p, tol);
}

bool MeshShellHolds(const MeshSurface *m, const PetscReal p[3], PetscReal t, PetscReal tol)
{
  return Within(m, p, t + tol) && !Within(m, p, tol) && (*m->side)(Point(p[0], p[1], p[2])) == CGAL::ON_UNBOUNDED_SIDE;
}

// 2 (q - x) for q the point of triangle (a, b, c) nearest to x. Within the triangle q is x's
// projection, computed as x - h n with h its height above the plane: for a face normal to an
// axis, n is exactly that axis and the offset exactly 2 (face - x), as for a built-in box.
static Vec TriangleOffset(const Vec &a, const Vec &b, const Vec &c, const Vec &x)
{
  const Vec    ab = Sub(b, a), ac = Sub(c, a), n0 = Cross(ab, ac);
  const double nn = std::sqrt(Dot(n0, n0));
  if (nn > 0) {
    const Vec    n = {n0[0] / nn, n0[1] / nn, n0[2] / nn};
    const double h = Dot(Sub(x, a), n);
    const Vec    p = {x[0] - h * n[0], x[1] - h * n[1], x[2] - h * n[2]};
    // Barycentric coordinates of p, inside up to round-off (an edge shared by two triangles
    // of one face then gives both the face's projection).
    const double u = Dot(Cross(Sub(b, p), Sub(c, p)), n) / nn, v = Dot(Cross(Sub(c, p), Sub(a, p)), n) / nn;
    if (u >= -1e-12 && v >= -1e-12 && 1 - u - v >= -1e-12) return {-2 * h * n[0] + 0.0, -2 * h * n[1] + 0.0, -2 * h * n[2] + 0.0};
  }
  // Else the nearest point of the three edges.
  Vec          best{};
  double       best2 = -1;
  const Vec   *e[4]  = {&a, &b, &c, &a};
  for (int k = 0; k < 3; k++) {
    const Vec    d  = Sub(*e[k + 1], *e[k]);
    const double dd = Dot(d, d), t = dd > 0 ? PetscMin(PetscMax(Dot(Sub(x, *e[k]), d) / dd, 0.0), 1.0) : 0;
    Vec          o;
    for (int i = 0; i < 3; i++) o[i] = 2 * ((*e[k])[i] - x[i] + t * d[i]) + 0.0;
    if (best2 < 0 || Dot(o, o) < best2) best = o, best2 = Dot(o, o);
  }
  return best;
}

// Whether offset a goes before b among equally near points: most along x, then y, then z,
// towards -x before +x (mesh.h).
static bool TieBefore(const Vec &a, const Vec &b)
{
  for (int d = 0; d < 3; d++) {
    if (std::fabs(a[d]) != std::fabs(b[d])) return std::fabs(a[d]) > std::fabs(b[d]);
    if (a[d] != b[d]) return a[d] < b[d];
  }
  return false;
}

// 2 (q - x) for q the point of segment (a, b), unit normal n, nearest to x: within it x's
// projection, -2 h n, exact for a segment along an axis (as TriangleOffset).
static Vec SegmentOffset(const Vec &a, const Vec &b, const Vec &n, const Vec &x)
{
  const Vec    d = Sub(b, a);
  const double t = Dot(Sub(x, a), d) / Dot(d, d), h = Dot(Sub(x, a), n);
  if (t >= 0 && t <= 1) return {-2 * h * n[0] + 0.0, 0.0, -2 * h * n[2] + 0.0};
  const Vec &e = t < 0 ? a : b;
  return {2 * (e[0] - x[0]) + 0.0, 0.0, 2 * (e[2] - x[2]) + 0.0};
}

// Nearest for the 2D section: the segments in place of the triangles.
static Vec NearestInPlane(const MeshSurface *m, const PetscReal x[3], Vec *normals)
{
  const Vec    X = {x[0], 0.0, x[2]};
  const double r = std::sqrt(m->stree.squared_distance(Point(x[0], 0, x[2]))) * (1 + 1e-9) + 1e-12 * (1 + std::fabs(x[0]) + std::fabs(x[2]));
  std::vector<SegmentIt> near;
  std::vector<Vec>       offs;
  m->stree.all_intersected_primitives(CGAL::Bbox_3(x[0] - r, -r, x[2] - r, x[0] + r, r, x[2] + r), std::back_inserter(near));
  Vec    best{};
  double best2 = -1;
  for (SegmentIt it : near) {
    const size_t i = it - m->segment.begin();
    const Vec    a = {it->source().x(), 0.0, it->source().z()}, b = {it->target().x(), 0.0, it->target().z()};
    const Vec    o = SegmentOffset(a, b, m->normal[i], X);
    const double o2 = Dot(o, o);
    offs.push_back(o);
    if (best2 < 0 || o2 < best2 || (o2 == best2 && TieBefore(o, best))) best = o, best2 = o2;
  }
  *normals = {0, 0, 0};
  for (size_t k = 0; k < near.size(); k++) {
    const Vec d = Sub(offs[k], best), &n = m->normal[near[k] - m->segment.begin()];
    if (Dot(d, d) <= 1e-20 * (best2 + Dot(X, X)))
      for (int c = 0; c < 3; c++) (*normals)[c] += n[c];
  }
  return best;
}

// The offset 2 (q - x) to the nearest surface point q, and the sum of the unit normals of the
// faces that q lies on (within round-off), for the side of x. The tree's nearest distance
// bounds the candidates; each is measured again by TriangleOffset, so that ties are exact and
// are broken by TieBefore, not by the tree's order.
static Vec Nearest(const MeshSurface *m, const PetscReal x[3], Vec *normals)
{
  if (m->plane) return NearestInPlane(m, x, normals);
  const Vec    X = {x[0], x[1], x[2]};
  const double r = std::sqrt(m->tree.squared_distance(Point(x[0], x[1], x[2]))) * (1 + 1e-9) + 1e-12 * (1 + std::fabs(x[0]) + std::fabs(x[1]) + std::fabs(x[2]));
  std::vector<TriMesh::Face_index> near;
  std::vector<Vec>                 offs;
  m->tree.all_intersected_primitives(CGAL::Bbox_3(x[0] - r, x[1] - r, x[2] - r, x[0] + r, x[1] + r, x[2] + r), std::back_inserter(near));
  Vec    best{};
  double best2 = -1;
  for (TriMesh::Face_index f : near) {
    const Vec   *c  = &m->corner[3 * f.idx()];
    const Vec    o  = TriangleOffset(c[0], c[1], c[2], X);
    const double o2 = Dot(o, o);
    offs.push_back(o);
    if (best2 < 0 || o2 < best2 || (o2 == best2 && TieBefore(o, best))) best = o, best2 = o2;
  }
  *normals = {0, 0, 0};
  for (size_t i = 0; i < near.size(); i++) {
    const Vec *c = &m->corner[3 * near[i].idx()], n = Cross(Sub(c[1], c[0]), Sub(c[2], c[0]));
    const Vec  d = Sub(offs[i], best);
    if (Dot(d, d) > 1e-20 * (best2 + Dot(c[0], c[0]))) continue; // another nearest point
    const double nn = std::sqrt(Dot(n, n));
    for (int k = 0; k < 3 && nn > 0; k++) (*normals)[k] += n[k] / nn;
  }
  return best;
}

void MeshGhostOffset(const MeshSurface *m, const PetscReal x[3], PetscReal off[3])
{
  Vec       n;
  const Vec o = Nearest(m, x, &n);
  for (int d = 0; d < 3; d++) off[d] = o[d];
}

bool MeshOnSide(const MeshSurface *m, const PetscReal p[3], PetscInt side, PetscReal t, PetscReal tol)
{
  if (!Within(m, p, t + tol)) return false;
  Vec          n;
  const Vec    o = Nearest(m, p, &n);
  const double s = -Dot(o, n); // (p - q) . n, up to the factor 2
  return Dot(o, o) <= 4 * tol * tol || (side > 0 ? s > 0 : s < 0);
}
