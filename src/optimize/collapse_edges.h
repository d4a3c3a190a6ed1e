// Edge collapse: an interior vertex u that sits too close to a neighbour v
// is removed, its tets around (u, v) deleted and its other tets given v in
// place of u. This thins the clusters of vertices that the advancing front's
// last loops leave, whose small tets no smoothing can fix.
#pragma once
#include <optional>

#include "optimize/tet_complex.h"

namespace tetfront::optimize {

// An edge is short when it is below this fraction of the mean edge length
// around u; only short edges are collapsed, so the mesh is not coarsened.
constexpr double kShortEdge = 0.7;

// Collapses u (a free vertex) into v, which stays or, when free, moves to
// the edge's midpoint, when (u, v) is a short edge, the link
// condition Lk(u) ∩ Lk(v) = Lk(uv) holds (so the result is a simplicial
// complex), every new tet is positively oriented (exact), and either the
// worst tet below kComfortableObjective improves or, keeping it, the mesh's
// mean η (currently `mean_eta`) rises. With `any_length` the edge need not be
// short: for the last resort on a tet no other move improves. Returns true
// when collapsed.
bool collapse_edge(TetComplex& mesh, int u, int v, double mean_eta, bool any_length = false);

// The same test, the mesh left as it is: the collapse when it would be made
// (moved_vertex v, to where it goes).
std::optional<Replacement> plan_edge_collapse(const TetComplex& mesh, int u, int v,
                                              double mean_eta, bool any_length = false);

}  // namespace tetfront::optimize
