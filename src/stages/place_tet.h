// One step of Alg. 3 / Alg. 4: try to build a tet on one base face.
#pragma once
#include <vector>

#include "front/retry_filter.h"
#include "quality/tet_metrics.h"
#include "stages/build_state.h"
#include "stages/neighbourhood.h"
#include "stages/parameters.h"

namespace tetfront::stages {

// Why a base face was rejected: what its search sphere covered, the nodes
// it tried and the front faces, nodes and edges that blocked its candidates
// (see RetryFilter).
struct Rejection {
  front::SearchSphere sphere;
  std::vector<int> tried;
  std::vector<front::Blocker> blockers;
  std::vector<front::CandidateVerdict> verdicts;  // of every failed candidate
};

// Scratch space reused from face to face.
struct PlacementWorkspace {
  Neighbourhood near;
  std::vector<int> nodes;                      // front nodes in the search sphere's box
  std::vector<std::pair<double, int>> ranked;  // (-Q_E, node) of candidate nodes
  std::vector<Point> ideal_points;             // P_ideal at the heights that pass Q1
  std::vector<int> ideal_keys;  // their CandidateVerdict keys: -1 - i for ideal_heights[i]
  std::vector<std::pair<int, int>> verdict_index;  // (key, place) of many verdicts, sorted
};

// Whether front node p could be a candidate of base face (a, b, c) with
// search sphere `sphere`: inside it, on the unmeshed side (exact) and
// passing Q1. The ranking of a face's nodes and the retry filter's wake
// test both ask this.
bool could_be_candidate(const Point& a, const Point& b, const Point& c,
                        const front::SearchSphere& sphere, const quality::SigmaMinThreshold& q1,
                        const Point& p);

// Steps 3-8: computes P_ideal and the search sphere, ranks the front nodes
// in it by Q_E, and builds the tet with the best node that passes Q1-Q7 and
// V1-V2; failing that, with P_ideal, lowered through criteria.ideal_heights.
// Returns false when the face is rejected; otherwise new_faces holds the
// ids of the tet's new front faces (-1 where a face closed).
// On rejection, `why` says what the verdict depended on. `before` holds the
// verdicts of the face's last rejection in this stage: the candidates that
// must fail again (at this level's bounds) are not tested.
bool place_tet(BuildState& state, int base_face, const LoopCriteria& criteria,
               const std::vector<front::CandidateVerdict>& before, PlacementWorkspace& ws,
               std::array<int, 3>& new_faces, Rejection& why);

}  // namespace tetfront::stages
