// Validation of a polygon soup as the boundary of a solid to be meshed.
#pragma once
#include <string>

#include "io/read_surface.h"
#include "tetfront/mesh.h"

namespace tetfront::io {

// Checks `soup` and throws InputError for the first defect, in this order
// (faces are numbered from 0 in file order, vertices likewise; LINE is the
// file line of the face or vertex named, omitted when unknown):
//   no faces             NAME: error: no faces
//   NaN / inf            NAME:LINE: error: NaN coordinate at vertex 6
//   not a triangle       NAME:LINE: error: non-triangular face (4 vertices) at face 0 ...
//   index out of range   NAME:LINE: error: vertex index 8 out of range [0, 8) at face 5
//   negative index       NAME:LINE: error: negative vertex index -1 at face 3
//   degenerate           NAME:LINE: error: degenerate triangle (repeated vertex 3) at face 12 ...
//                        NAME:LINE: error: degenerate triangle (zero area: collinear vertices) ...
//   edge with > 2 faces  NAME:LINE: error: non-manifold edge (3 faces) at face 12 (vertices 0, 1)
//   boundary edge        NAME:LINE: error: open boundary (4 boundary edges) at face 2 (vertices 1, 5)
//                        (when an endpoint has a twin at the same position the message says
//                        "... due to duplicated vertices: vertices 0 and 3 have identical
//                        coordinates")
//   pinched vertex       NAME:LINE: error: non-manifold vertex 7 (its faces form 2 fans ...)
//   orientation          NAME:LINE: error: inconsistent orientation at face 7 (edge 5 -> 6 ...)
//   duplicate faces      NAME:LINE: error: duplicate faces 0 and 1 (vertices 0, 1, 2) ...
//   unused vertex        NAME:LINE: error: unused vertex 8 ...
//   coincident vertices  NAME:LINE: error: duplicated vertices 0 and 3 (identical coordinates ...)
//   self-intersection    NAME:LINE: error: self-intersection between faces 2 and 16 ...
//   inward               NAME:LINE: error: inward orientation at face 12: its shell (12 of 24
//                        faces, 2 shells in all) faces the wrong way, ... use --orient ...
// Edge-manifoldness is checked before closedness, so that a fin on an edge
// is named as the non-manifold edge it makes, not as its open edges.
//
// Unused vertices are rejected: they would become isolated points of the
// tet mesh. Distinct used vertices at one position are rejected too: the
// surface touches itself there (or is an unwelded soup); nothing is welded.
// Geometric decisions are exact (CGAL Epick predicates): collinearity,
// CGAL::Polygon_mesh_processing::self_intersections (touching counts) and
// does_bound_a_volume on a CGAL::Surface_mesh. Several closed shells are
// valid when they bound a volume (a cavity's shell faces into the cavity).
//
// Returns the surface: the points bit-exact and the triangles in file order.
// With `orient`, an inconsistently oriented surface is made consistent
// (each connected component from its least-index face; a non-orientable one
// is rejected: "non-orientable surface: face 7 cannot be oriented
// consistently with face 3"), and one that does not bound a volume outward
// is reoriented per shell (PMP::orient_to_bound_a_volume) instead of
// rejected; a reversed triangle (a, b, c) is returned as (a, c, b).
SurfaceMesh validate_soup(const Soup& soup, const std::string& name, bool orient);

}  // namespace tetfront::io
