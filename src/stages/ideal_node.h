// The ideal node P_ideal of a base face (paper Def. 3) and the search sphere S.
#pragma once
#include "kernel.h"

namespace tetfront::stages {

struct IdealNode {
  Point point;           // P_ideal
  Point foot;            // its projection on the face plane: the face centroid
  Vector unit_normal;    // towards the unmeshed side
  double height = 0;     // |P_ideal - foot|
  double target_length;  // ℓ*: the edge length the new tet aims at
  double search_radius;  // r_S = max |P_ideal - P_i| (paper §2.1)
};

// Frey et al. (1998) place P_ideal so that its edges to the face have the
// size h(P) at P, iterating because h depends on P. With the uniform h_E
// that iteration is reached in one step, computed here in closed form:
//   ℓ* = h_E clamped to [0.7, 1.4] x the face's mean edge, so that a face
//        far off size still gets a well-shaped tet;
//   P_ideal = G + d n, G the centroid, n the unit normal, and
//   d = sqrt(ℓ*² - mean |P_i - G|²), floored at 0.35 x the mean edge.
// For an equilateral face of edge h_E this is the regular tet's apex.
// The face (a, b, c) must be non-degenerate; n points to where
// orientation(a, b, c, ·) is positive.
IdealNode ideal_node(const Point& a, const Point& b, const Point& c, double size);

// The point at `fraction` of the full height (Stage 2 lowers P_ideal).
inline Point ideal_point_at(const IdealNode& node, double fraction) {
  return node.foot + (fraction * node.height) * node.unit_normal;
}

}  // namespace tetfront::stages
