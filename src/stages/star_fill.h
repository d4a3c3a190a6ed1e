// Convergence fallback after Stage 2 (beyond the paper): a closed component
// of the front whose kernel has an interior point is filled with the star of
// tets joining that Steiner point to each of its faces.
#pragma once
#include <vector>

#include "stages/build_state.h"

namespace tetfront::stages {

// V1-V2, exactly, of the tet joining front face `face` to p (node `apex`,
// or -1 for a new node), as the front is now.
bool tet_to_point_is_valid(const BuildState& state, int face, int apex, const Point& p);

// The front's faces grouped into edge-connected components, each sorted.
std::vector<std::vector<int>> front_components(const front::Front& front);

// Fills every component that is star-shaped from the Chebyshev centre of its
// kernel (a small exact LP); each tet still passes V1-V2 exactly. Returns the
// number of components filled.
int fill_star_shaped_cavities(BuildState& state);

}  // namespace tetfront::stages
