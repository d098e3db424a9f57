#pragma once
// The density of the wall particles (KIND_WALL, KIND_MOVING), whose pressure holds the fluid
// back. -sph_boundary dbc: dynamic boundary conditions (Crespo et al. 2007), the walls' density
// follows the continuity equation like the fluid's. -sph_boundary mdbc: modified DBC (English
// et al. 2022): each wall particle b within a kernel support of the wall's fluid-side surface
// has a ghost node g, its mirror image across that surface (the field ghost_offset, from the geometry,
// rotated with the wall's motion); the fluid's density and its gradient at g come from the
// first-order corrected interpolation [11] (docs/model.md) over the fluid particles j within the support of g,
//   [ sum V_j W_gj          sum V_j W_gj dx_gj^T        ] [  rho_g ]   [ sum m_j W_gj      ]
//   [ sum V_j grad W_gj     sum V_j grad W_gj dx_gj^T   ] [ -G     ] = [ sum m_j grad W_gj ],
// dx_gj = x_g - x_j, V_j = m_j / rho_j (exact for a linear density field), and
//   rho_b = rho_g + G . (x_b - x_g).
// If |det| of that matrix is below 1e-3 (it is dimensionless; about 1 with a full support) the
// ghost node lies outside the fluid (above a free surface, at its corners): -sph_mdbc_fallback
// dbc (the default) lets such a wall's density follow the continuity equation as under DBC,
// from the value it holds (its initial one, or where the equation left it: a fit is not
// stored); -sph_mdbc_fallback shepard takes the Shepard value sum m_j W_gj / sum V_j W_gj,
// and rho0 with no fluid particle in reach, as DualSPHysics does (which, like this code, does
// not clamp rho_b to rho0). The Shepard value above a free surface is the fluid's density
// there, a pressure where there should be none: in the still-water tank it drives the start-up
// flow to 30 times DBC's (docs/validation.md). A wall's density set by the fit is not
// integrated; the walls' velocity stays the prescribed one. With -sph_mdbc_push_only a wall on
// the fallback acts with max(rho, rho0): above a free surface that recedes, its density falls by
// the continuity equation, and it would pull the fluid's last layer into tension.
#include "sph/motion.h"
#include "sph/halo.h"
#include "sph/neighbours.h"
#include "sph/physics.h"

typedef enum { BOUNDARY_DBC = 0, BOUNDARY_MDBC = 1 } BoundaryType;
extern const char *const BoundaryTypes[];
typedef enum { MDBC_FALLBACK_DBC = 0, MDBC_FALLBACK_SHEPARD = 1 } MdbcFallback;
extern const char *const MdbcFallbacks[];

// How a wall particle's density was found.
typedef enum { BOUNDARY_FIT_NONE = 0, BOUNDARY_FIT_SHEPARD = 1, BOUNDARY_FIT_LINEAR = 2 } BoundaryFit;

#define BOUNDARY_DET_MIN 1e-3 // below it the 4x4 fit is ill-conditioned: Shepard instead

typedef struct {
  BoundaryType type;
  MdbcFallback fallback;
  PetscBool    push_only; // -sph_mdbc_push_only: a fallback wall acts with max(rho, rho0)
  PetscInt     cap, ghost_cap;
  const PetscReal *offset; // owned particles' ghost-node offsets at t = 0, dim each: the swarm's array, as State's (state.h)
  PetscInt         dim;    // of the offsets (2D: x, z)
  PetscReal   *rho;       // owned particles' density for the pair loop (walls: extrapolated)
  PetscReal   *rho_ghost; // the ghosts', from their owners by the halo's SF
  bool        *fitted;    // owned particles: a wall whose density the pass set (not integrated)
  PetscInt     cell_cap;
  bool        *fluid_cell; // per local cell of the cell list (a byte each): holds a fluid-side particle
  PetscInt64   nfit[3];   // wall evaluations by BoundaryFit, summed over the run (this rank)
  PetscBool    normals;   // -sph_wall_friction below 1: the walls' unit normals for the pair loop
  PetscInt     normal_cap;
  PetscReal   *normal;    // per sorted position, 3 each: a wall's ghost-node direction at t, zero for others
  PetscReal   *normal_own, *normal_ghost; // the owned walls' (3 each, cap), the ghosts' from their owners (ghost_cap)
  MPI_Datatype vec3;      // 3 reals, the SF's unit for the normals
} Boundary;

// Reads -sph_boundary, -sph_mdbc_fallback and -sph_mdbc_push_only; wall_friction is
// -sph_wall_friction (physics.h), which below 1 needs mdbc's walls' normals.
PetscErrorCode BoundarySetFromOptions(MPI_Comm comm, PetscReal wall_friction, Boundary *bnd);
PetscErrorCode BoundaryDestroy(Boundary *bnd);
// The halo width the boundary needs: the kernel support plus the skin, or for mdbc 3 supports
// plus the skin (a ghost node lies up to 2 supports from its wall particle, its fluid one more).
PetscReal BoundaryHaloWidth(const Boundary *bnd, PetscReal support, PetscReal skin);
// With mdbc, errors: a case with wall particles of which none has a ghost node (a checkpoint
// without ghost-node offsets); a ghost-node offset along a periodic direction whose period is
// less than twice the mdbc halo width (the halo holds images one period away only).
PetscErrorCode BoundaryCheck(MPI_Comm comm, const Boundary *bnd, DM sw, const Domain *dom, PetscReal support, PetscReal skin);
// The box of the points whose fluid this rank's mdbc fits read: the ghost nodes of its n owned
// wall particles whose node lies within reach of the surface (|o| < 2 supports), x + o for a fixed
// wall, the sphere of radius |o| about x for one that moves (its offset turns with the law or the
// body); u: the state (in the swarm's layout). lo > hi when there are none, and without mdbc. With it,
// the halo sends the fluid within support + skin of this box (halo.h), not all within its width.
PetscErrorCode BoundaryGhostNodeBox(const Boundary *bnd, DM sw, PetscReal support, PetscInt n, const PetscReal u[], const PetscInt kind[], PetscReal box[6]);
// After a rebuild (particles sorted, halo built): the owned offsets from the swarm, the arrays
// for the owned particles, nghost ghosts and ncell cells of the cell list.
PetscErrorCode BoundaryRebuild(Boundary *bnd, DM sw, PetscInt nghost, PetscInt ncell);
// The extrapolated density at wall point xb with ghost node xb + off, from the particles of
// cell list cl (sorted order: rho, V = m/rho, kind; fluid, inlet and outlet ones count). nb,
// dx, dy, dz, r2: room for CellListMaxCandidates(cl) each.
BoundaryFit BoundaryExtrapolate(const Physics *ph, const CellList *cl, const Domain *dom, const PetscReal rho[], const PetscReal V[], const KindCode kind[], const PetscReal xb[3], const PetscReal off[3], NeighbourIndex nb[], PetscReal dx[], PetscReal dy[], PetscReal dz[], PetscReal r2[], PetscReal *rho_b);
// The ghost-node offset at time t of the wall particle at x0 at t = 0 with offset off0 then,
// under motion mo: turned with a rotation, unchanged by a translation.
void BoundaryOffsetAt(const Motion *mo, const PetscReal x0[3], const PetscReal off0[3], PetscReal t, PetscReal off[3]);
// mdbc (else nothing): the walls' rho, p, c and P = p/rho^2, V = m/rho (PairParticle) in the
// cell-ordered arrays of the RHS, owned ones with a fluid particle within a support
// extrapolated (the others' pressure acts on no fluid), ghost ones from their owners; with
// normals, bnd->normal too.
// own_group, own_x0, own_m: the owned particles' group, position at t = 0 (moving walls: their
// offset turns with their group's law in laws at time t) and mass (the ghosts' are the halo's).
// lists: the RHS's per-thread lists, with room for CellListMaxCandidates(cl).
PetscErrorCode BoundaryApply(Boundary *bnd, const Physics *ph, const MotionTable *laws, const Domain *dom, const CellList *cl, const Halo *halo, PetscInt nown, const PetscInt own_group[], const PetscReal own_x0[], const PetscReal own_m[], PetscReal t, PetscReal rho[], PetscReal c[], PetscReal P[], PetscReal V[], const KindCode kind[], const NeighbourLists *lists);
// The walls' unit normals per sorted position of the last BoundaryApply (3 each, zero for the
// other particles), or NULL without -sph_wall_friction below 1.
static inline const PetscReal *BoundaryNormals(const Boundary *bnd)
{
  return bnd->normals ? bnd->normal : NULL;
}
// Whether owned particle i is a wall whose density the last BoundaryApply set: its d rho/dt is 0.
static inline bool BoundaryFitted(const Boundary *bnd, PetscInt i)
{
  return bnd->type == BOUNDARY_MDBC && bnd->fitted[i];
}
// Prints the share of each BoundaryFit over the run (mdbc).
PetscErrorCode BoundarySummary(MPI_Comm comm, const Boundary *bnd);
