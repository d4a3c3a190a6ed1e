// Convergence fallback after Stage 2 (beyond the paper): local retreat. The
// tets behind the stuck front faces are removed, so that the front gets a
// larger, simpler cavity to fill again.
#pragma once
#include "stages/build_state.h"

namespace tetfront::stages {

// Removes every alive tet that has a face on the front. Returns the number
// of tets removed (0 when every stuck face is a boundary triangle).
int retreat_from_front(BuildState& state);

}  // namespace tetfront::stages
