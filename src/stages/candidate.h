// A candidate tet E = (a, b, c, p) on base face (a, b, c), and the paper's
// tests of it: validity V1-V2 (Def. 5, exact) and quality Q1-Q7 (Def. 6).
#pragma once
#include <array>

#include "front/front.h"
#include "kernel.h"
#include "stages/neighbourhood.h"
#include "stages/parameters.h"

namespace tetfront::stages {

struct Candidate {
  std::array<int, 3> base;           // a, b, c as on the front
  int apex = -1;                     // p's index, or -1 for a new node
  Point apex_point;                  // p
  // The three other faces, outward from E: (b,c,p), (a,p,c), (a,b,p).
  // closes[i] is the front face that face i closes on, or -1.
  std::array<int, 3> closes{-1, -1, -1};
};

// The tests below report a rejection's cause in `blocker`: the front face,
// node or edge that failed it, or none when E's own shape did. While it
// stays on the front the same candidate fails again, unless a new front face
// uses a base vertex (which changes which faces close). The retry filter
// relies on this.

// What failed a candidate: the blocker, the test and the value it measured.
struct Failure {
  front::Blocker blocker;
  front::FailedTest test = front::FailedTest::validity;
  double measure = 0;
};

// Builds the candidate and finds which of its faces close on front faces.
// Returns false if a face would meet a front face of the same orientation
// (E would lie on the meshed side).
bool make_candidate(const front::Front& front, const std::array<int, 3>& base, int apex,
                    const Point& apex_point, Candidate& out, int& blocker);

// The three other faces' vertex indices (apex as given, -1 if new).
std::array<std::array<int, 3>, 3> side_faces(const Candidate& c);

// V1: positive volume; V2: E meets every front face only in a shared
// sub-simplex and contains no other front vertex. Exact.
bool is_valid(const std::vector<Point>& points, const front::Front& front,
              const Neighbourhood& near, const Candidate& c, front::Blocker& blocker);

// How far from E's box a front face can fail Q2-Q5: the largest distance
// bound, x `length`.
double criteria_reach(const LoopCriteria& criteria, double length);

// Q2-Q7 with lengths x `length` (h_E); Q1 is checked by the caller.
// `sphere_nodes` (any front nodes, in any order) are tested for Q3 first,
// before the reach is gathered: one within min d_lp of a new edge is in the
// reach, so the verdict is the same; of those that fail, the least index
// blocks.
// On failure, `failure` says which test failed and what it measured.
bool is_suitable(const std::vector<Point>& points, const front::Front& front,
                 const Neighbourhood& near, const Candidate& c, const LoopCriteria& criteria,
                 double length, const std::vector<int>& sphere_nodes, Failure& failure);

// Whether a candidate that failed `test` with `measure` (lengths x
// `length`, as for is_suitable) fails it under `criteria` too; a validity
// failure fails at every level.
bool still_fails(const LoopCriteria& criteria, double length, front::FailedTest test,
                 double measure);

}  // namespace tetfront::stages
