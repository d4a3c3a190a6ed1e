// Edge removal (3-2, 4-4 and the general n -> 2n-4 flip, Shewchuk 2002): the
// ring of n tets around an interior edge (a, b) is replaced by the best
// triangulation of its link polygon r_0 .. r_{n-1}, each triangle
// (r_i, r_j, r_k) giving the tets (r_i, r_j, r_k, b) and (r_k, r_j, r_i, a).
#pragma once
#include <optional>

#include "optimize/tet_complex.h"

namespace tetfront::optimize {

// Largest ring tried; the dynamic programme is O(n^3).
constexpr int kMaxEdgeRing = 7;

// Removes edge (a, b) when its tets form a closed ring of 3..kMaxEdgeRing
// tets (so the edge is not on the boundary) and either the best
// triangulation's worst objective beats the ring's, or, keeping that worst
// above min(ring's worst, kComfortableObjective), the flip raises the mean η
// of a mesh whose mean is `mean_eta`. Every new tet is positively oriented
// (exact). Returns true when the edge was removed.
bool remove_edge(TetComplex& mesh, int a, int b, double mean_eta);

// The same test, the mesh left as it is: the removal when it would be made.
std::optional<Replacement> plan_edge_removal(const TetComplex& mesh, int a, int b,
                                             double mean_eta);

}  // namespace tetfront::optimize
