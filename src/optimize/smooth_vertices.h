// Quality-driven smoothing of the free (interior) vertices: each vertex moves
// to the best of a few candidate positions on the segments towards targets
// (the mean of its incident tets' ideal apexes, its neighbours' centroid and,
// in a poor star, the ideal apex of its worst tet) and along the gradient of
// its star's η, judged by the worst objective of its star.
#pragma once
#include <vector>

#include "optimize/move_score.h"
#include "optimize/tet_complex.h"

namespace tetfront::optimize {

// Smoothing sweeps over the free vertices, in index order, each visiting
// those whose star changed since their last visit. A move is taken when it
// raises the star's minimum objective, or keeps that minimum above
// min(old minimum, kComfortableObjective) while raising the star's sum.
// Every incident tet stays positively oriented (exact).
class Smoother {
 public:
  explicit Smoother(const TetComplex& mesh);
  int sweep(TetComplex& mesh);  // returns the number of vertices moved

 private:
  std::vector<long> visited_at_;  // per vertex, mesh.changes() after its last visit
};

// Moves free vertex v once as a sweep does; true when it moved.
bool smooth_vertex(TetComplex& mesh, int v);

// The apex of the regular tet on triangle (p, q, r) (of its mean edge), on
// the side of the triangle's plane where `side` lies.
Point ideal_apex(const Point& p, const Point& q, const Point& r, const Point& side);

}  // namespace tetfront::optimize
