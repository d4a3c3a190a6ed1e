// Exact contact classification of two tetrahedra given by vertex indices and
// points, for the mesh checker. Shared vertices are recognised by index; every
// geometric decision is a CGAL filtered exact predicate on the input doubles
// (Epick), except the separating-axis test of vertex-disjoint tets, which
// needs cross products of edges and builds them in Epeck. Pure functions.
#pragma once
#include <array>

#include "kernel.h"

namespace tetfront::predicates {

// A tetrahedron given by its vertex indices and their points. The tests
// below need it positively oriented: orientation(p0, p1, p2, p3) > 0.
struct IndexedTet {
  std::array<int, 4> id;
  std::array<Point, 4> p;
};

// How two tets meet.
enum class TetContact {
  proper,         // they meet in their shared sub-simplex only (or not at all)
  nonconforming,  // their boundaries meet elsewhere, but the interiors are disjoint
  overlap,        // their interiors intersect
};

// Classifies the contact of positively oriented, non-degenerate tets a and b
// that do not have the same four vertices. Tets sharing a face overlap
// exactly when their fourth vertices lie on the same (closed) side of it.
TetContact classify_tet_pair(const IndexedTet& a, const IndexedTet& b);

// True when the interiors of the positively oriented, non-degenerate tets a
// and b intersect (indices are ignored: decided from the points alone).
bool tet_interiors_intersect(const IndexedTet& a, const IndexedTet& b);

}  // namespace tetfront::predicates
