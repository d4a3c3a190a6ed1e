#include "optimize/move_score.h"

#include <algorithm>

#include "optimize/objective.h"

namespace tetfront::optimize {

TetsScore score_with_vertex_at(const TetComplex& mesh, const std::vector<Tet>& tets, int v,
                               const Point& x, double floor) {
  TetsScore s;
  for (const Tet& t : tets) {
    Point p[4];
    for (int i = 0; i < 4; ++i) p[i] = t[i] == v ? x : mesh.point(t[i]);
    // The inexact shape first: it rejects most candidates before the exact test.
    const TetShape shape = tet_shape(p[0], p[1], p[2], p[3]);
    if (!reaches(shape, floor, mesh.floor()) || !positive(p[0], p[1], p[2], p[3]))
      return TetsScore{};
    s.worst = std::min(s.worst, shape.objective);
    s.eta_sum += shape.eta;
  }
  s.valid = true;
  return s;
}

}  // namespace tetfront::optimize
