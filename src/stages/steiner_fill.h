// Convergence fallback after Stage 2 (beyond the paper), for a closed front
// component that is not star-shaped, e.g. the slab between the crossing
// notches of Chazelle's polyhedron: no point sees all its faces, and its
// nodes are all on the boundary, so no tet on existing nodes fits. A Steiner
// point is put where the cavity is narrow (halfway between a face and the
// face its normal hits, or between two close front edges), at the candidate
// that the most faces see, and joined to each face whose tet to it passes
// V1-V2 exactly. What is left is a smaller cavity with an interior node.
#pragma once
#include "stages/build_state.h"

namespace tetfront::stages {

// Steiner fills in each front component of at most `max_faces` faces:
// the candidates, best first, each while the faces that saw it are still
// on the front and no point used is nearer than the local size. A candidate
// looks only at faces within twice the local size. Returns the number of
// Steiner points used (0 when no candidate makes a tet).
int fill_from_steiner_points(BuildState& state, int max_faces);

}  // namespace tetfront::stages
