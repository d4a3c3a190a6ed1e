// The star of a free vertex set up for scoring many positions of that
// vertex, as smoothing does (some thirty per visit): the face opposite the
// vertex in each tet, its normal, area and edges, is computed once, so a
// position costs three edge vectors and three cross products per tet.
#pragma once
#include <vector>

#include "optimize/move_score.h"
#include "optimize/tet_complex.h"

namespace tetfront::optimize {

class StarScore {
 public:
  StarScore(const TetComplex& mesh, int v);

  // The star with v at x, as score_with_vertex_at(mesh, star of v, v, x, floor):
  // invalid at the first tet below `floor` (or the mesh's floor) or not
  // positively oriented (exact).
  TetsScore at(const Point& x, double floor) const;

 private:
  // Tet (p, q, r, v) positively oriented, with its fixed parts.
  struct Face {
    Point p, q, r;
    Vector pq, pr, qr;
    Vector normal;  // (q - p) x (r - p), towards v's side
    double normal2, pq2, pr2, qr2;
  };
  std::vector<Face> faces_;
  ShapeFloor floor_;  // the mesh's
};

}  // namespace tetfront::optimize
