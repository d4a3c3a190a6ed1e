// Stage 1 (Alg. 2-3) and Stage 2 (Alg. 4): loops over quality levels, each
// repeated while it still creates elements.
#pragma once
#include "stages/build_state.h"
#include "stages/progress.h"

namespace tetfront::stages {

// Runs the loops of `levels` in order on the state's front. The front's
// faces enter the first pass in heap order (smallest area first). Returns
// early, leaving the front open, once progress.stopped().
void run_stage(BuildState& state, const std::vector<LoopCriteria>& levels, Progress& progress);

}  // namespace tetfront::stages
