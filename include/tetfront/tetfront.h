// tetfront: tetrahedral meshing of a closed triangle surface by the two-stage
// advancing-front method of Batista, Ribeiro & Santiago (CILAMCE 2014).
#pragma once
#include <string>

#include "tetfront/mesh.h"
#include "tetfront/options.h"
#include "tetfront/result.h"

namespace tetfront {

// Reads a surface (.off, .obj, .stl ascii/binary, .ply, TetGen's .poly and
// .smesh, or the triangles of a .mesh, .msh, .vtu, .vtk or .inp) and
// validates it: triangles only (with `triangulate`, polygon faces are first
// split into triangles of their corners, as `tetfront mesh --triangulate`
// does), no degenerate triangle, closed, edge- and vertex-manifold,
// consistently oriented, no duplicate faces, no unused or coincident
// vertices, outward (or reoriented when `orient`), free of self-intersections
// (exact), a .poly's hole points outside and its region points inside (one
// label per solid; SurfaceMesh::region_seeds). Throws InputError naming the first
// defect and where it is. The triangles keep the file's order, and their
// markers (SurfaceMesh::triangle_markers) the file's groups.
SurfaceMesh read_surface(const std::string& path, bool orient = false, bool triangulate = false);

// Validates an in-memory surface as read_surface does; `name` prefixes the
// messages. Returns the surface, reoriented if `orient` and it was
// inconsistently oriented or inward. Its triangle_markers must be empty or
// one per triangle; its region_seeds are checked as a .poly's region points
// (numbered by their index in the messages).
SurfaceMesh validate_surface(const SurfaceMesh& surface, const std::string& name,
                             bool orient = false);

// Fills a valid closed surface with tetrahedra. The surface must have passed
// validate_surface. result.status is ok, not_converged or certificate_failed.
// result.mesh.boundary is surface.triangles, with its triangle_markers.
MeshResult mesh_surface(const SurfaceMesh& surface, const Options& options = {});

// Optimises a tet mesh made by any mesher with the pass that follows
// generation (Options: optimize, optimize_passes, optimize_min_gain,
// threads, time_limit, should_stop, progress, certify). The mesh must be
// valid, as check_tet_mesh(mesh, &its boundary) finds no defect: positively
// oriented tets filling its boundary triangles (mesh.boundary) without
// overlaps; this function does not check it (`tetfront optimize` does).
// With mesh.tet_regions, mesh.boundary may also list faces between two
// labels (as Gmsh saves a mesh of several volumes); they are kept, with the
// other faces between labels, and listed again in their place.
// The boundary triangles, their markers and their vertices never change;
// interior vertices move, and some are removed or added. The result is
// renumbered: the boundary triangles' vertices first, bit-exact and in
// their order of index, then the interior ones. result.status is ok,
// cancelled or certificate_failed; result.optimization has the quality
// before and after.
MeshResult optimize_tet_mesh(const TetMesh& mesh, const Options& options = {});

// The second-order (10-node) form of a linear mesh, as Gmsh's -order 2 and
// TetGen's -o2 make it: a node at the midpoint of each edge (rounded to
// doubles), shared by every tet and boundary triangle around the edge. The
// corners, the tets, the boundary and its markers are unchanged; the edge
// nodes follow the corners, numbered in the order their edges first appear
// (tet by tet, in kTetEdges order), so the result is deterministic. A
// boundary edge that no tet has (an invalid mesh) gets its own node.
// Throws std::invalid_argument for a mesh that is already second-order.
TetMesh make_second_order(const TetMesh& linear);

}  // namespace tetfront
