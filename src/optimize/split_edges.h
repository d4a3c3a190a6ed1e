// Edge split for a tet that no flip, collapse or smoothing improves (a
// sliver whose four vertices are all on the surface, say): a new Steiner
// vertex on the interior edge (a, b) splits each tet of its ring in two, is
// moved off the edge into the ring's cavity and smoothed there.
#pragma once
#include "optimize/tet_complex.h"

namespace tetfront::optimize {

// Splits edge (a, b) when its tets close around it (so it is not on the
// boundary), the new vertex has a position where all 2n new tets are
// positively oriented (exact), and after smoothing it the worst new tet
// beats the worst old one. Otherwise the ring is restored. Returns true when
// split.
bool split_edge(TetComplex& mesh, int a, int b);

}  // namespace tetfront::optimize
