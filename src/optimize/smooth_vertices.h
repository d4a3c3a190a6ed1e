// Quality-driven smoothing of the free (interior) vertices: each vertex moves
// to the best of a few candidate positions on the segments towards targets
// (the mean of its incident tets' ideal apexes, its neighbours' centroid and,
// in a poor star, the ideal apex of its worst tet) and along the gradient of
// its star's η, judged by the worst objective of its star.
#pragma once
#include <vector>

#include "optimize/move_score.h"
#include "optimize/tet_complex.h"
#include "parallel/lag_backoff.h"

namespace tetfront::optimize {

// Smoothing sweeps over the free vertices, in index order, each visiting
// those whose star changed since their last visit. A move is taken when it
// raises the star's minimum objective, or keeps that minimum above
// min(old minimum, kComfortableObjective) while raising the star's sum.
// Every incident tet stays positively oriented (exact).
//
// A large mesh is swept in two halves at once, on two threads: the free
// vertices below and above the median x, less those below it with a free
// neighbour above it, which are swept after both (in index order each). The
// halves share no tet and read no vertex the other moves, and each keeps its
// change stamps until both are done: the result does not depend on timing,
// nor on the machine's cores. With threads = 1 the halves run one after
// the other, with the same result; so do they for a while after the lower
// half's thread kept this one waiting longer than its own half took.
class Smoother {
 public:
  explicit Smoother(const TetComplex& mesh, int threads = 2);
  int sweep(TetComplex& mesh);  // returns the number of vertices moved

 private:
  std::vector<long> visited_at_;  // per vertex, mesh.changes() after its last visit
  int threads_;
  // Sweeps whose halves run one after the other since the lower half's
  // thread lagged (it had no core: parallel::LagBackoff).
  parallel::LagBackoff backoff_{1};
  int alone_sweeps_ = 0;
};

// Below this many free vertices a sweep runs on one thread: the split and
// the thread cost more than they save.
constexpr int kMinVerticesToSplit = 4000;

// A sweep's free vertices (those with tets) in three lists, each in index
// order: below the median x (ties by index) without those with a free
// neighbour at or above it, at or above it, and the rest (the separator,
// swept after both). With fewer than kMinVerticesToSplit, all are the
// separator: the sweep is sequential.
struct Halves {
  std::vector<int> lower, upper, separator;
};
Halves split_at_median_x(const TetComplex& mesh);

// Moves free vertex v once as a sweep does; true when it moved. With
// `touched`, the move's change stamps are deferred (TetComplex::move_vertex_deferred).
bool smooth_vertex(TetComplex& mesh, int v, std::vector<int>* touched = nullptr);

// The apex of the regular tet on triangle (p, q, r) (of its mean edge), on
// the side of the triangle's plane where `side` lies.
Point ideal_apex(const Point& p, const Point& q, const Point& r, const Point& side);

}  // namespace tetfront::optimize
