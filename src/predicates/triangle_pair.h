// Exact tests between simplices that share vertices, for validity criterion
// V2 (paper Def. 5). Shared vertices are recognised by index, never by
// coordinates; every geometric decision is a CGAL filtered exact predicate on
// the input doubles. Pure functions, free of mesh state.
#pragma once
#include <array>

#include "kernel.h"

namespace tetfront::predicates {

// A triangle given by its vertex indices and their points.
struct IndexedTriangle {
  std::array<int, 3> id;
  std::array<Point, 3> p;
};

// True when triangles t and f intersect in anything other than the simplex
// spanned by their shared vertices (empty, a vertex or an edge). Triangles
// with all three vertices in common are not tested (returns false): the
// caller decides from their orientation. Both triangles must be
// non-degenerate.
bool triangles_conflict(const IndexedTriangle& t, const IndexedTriangle& f);

// True when q lies in the closed tetrahedron (a, b, c, d), which must be
// positively oriented.
bool in_closed_tet(const Point& q, const Point& a, const Point& b, const Point& c,
                   const Point& d);

}  // namespace tetfront::predicates
