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

// What choose_tet found: an existing front node, or a new point.
struct Choice {
  bool found = false;
  int apex = -1;    // the front node, or -1 for new_point
  Point new_point;  // P_ideal at the height that passed
};

// Steps 3-8: computes P_ideal and the search sphere, ranks the front nodes
// in it by Q_E, and chooses the best node that passes Q1-Q7 and V1-V2;
// failing that, P_ideal, lowered through criteria.ideal_heights. Returns
// false when the face is rejected; `why` then says what the verdict depended
// on. `before` holds the verdicts of the face's last rejection in this
// stage: the candidates that must fail again (at this level's bounds) are
// not tested.
// It reads the state and never changes it, so several faces may be searched
// at once (lookahead.h). ws.near.read_box ends up holding every part of the
// front it read: a tet built outside that box changes nothing of its answer.
bool choose_tet(const BuildState& state, int base_face, const LoopCriteria& criteria,
                const std::vector<front::CandidateVerdict>& before, PlacementWorkspace& ws,
                Choice& choice, Rejection& why);

// The box of the tet a choice makes on base_face: all that building it changes.
CGAL::Bbox_3 chosen_tet_box(const BuildState& state, int base_face, const Choice& choice);

// Builds the tet of a choice on base_face (and its new node, if any).
// Returns the ids of the tet's new front faces (-1 where a face closed).
std::array<int, 3> build_chosen_tet(BuildState& state, int base_face,
                                    const LoopCriteria& criteria, const Choice& choice);

}  // namespace tetfront::stages
