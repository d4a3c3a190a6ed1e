#include "optimize/split_edges.h"

#include <algorithm>
#include <vector>

#include "optimize/move_score.h"
#include "optimize/smooth_vertices.h"

namespace tetfront::optimize {
namespace {

constexpr double kMinSplitGain = 0.01;  // in objective

// Each ring tet with `end` replaced by the new vertex `m`, in both ways.
std::vector<Tet> split_tets(const TetComplex& mesh, const std::vector<int>& ring, int a, int b,
                            int m) {
  std::vector<Tet> fresh;
  for (int t : ring)
    for (int end : {a, b}) {
      Tet n = mesh.tet(t);
      std::replace(n.begin(), n.end(), end, m);
      fresh.push_back(n);
    }
  return fresh;
}

// Where the new vertex may start: the edge's midpoint, the mean of the ideal
// apexes over the cavity's faces, and half way between them.
std::vector<Point> start_positions(const TetComplex& mesh, const std::vector<int>& link, int a,
                                   int b) {
  const Point middle = CGAL::midpoint(mesh.point(a), mesh.point(b));
  Vector sum(0, 0, 0);
  const int n = int(link.size());
  for (int i = 0; i < n; ++i) {
    const Point& r0 = mesh.point(link[i]);
    const Point& r1 = mesh.point(link[(i + 1) % n]);
    sum = sum + (ideal_apex(mesh.point(a), r0, r1, mesh.point(b)) - CGAL::ORIGIN);
    sum = sum + (ideal_apex(mesh.point(b), r0, r1, mesh.point(a)) - CGAL::ORIGIN);
  }
  const Point apexes = CGAL::ORIGIN + sum / double(2 * n);
  return {middle, apexes, CGAL::midpoint(middle, apexes)};
}

}  // namespace

bool split_edge(TetComplex& mesh, int a, int b) {
  const std::vector<int> ring = mesh.tets_around_edge(a, b);
  if (!mesh.one_region(ring)) return false;
  const std::vector<int> link = closed_edge_link(mesh, a, b, ring);
  if (link.empty()) return false;
  double old_worst = 2.0, old_eta_sum = 0;
  std::vector<Tet> old_tets;
  for (int t : ring) {
    old_worst = std::min(old_worst, mesh.objective(t));
    old_eta_sum += mesh.eta(t);
    old_tets.push_back(mesh.tet(t));
  }
  const int m = mesh.vertex_count();  // the index add_vertex will give
  const std::vector<Tet> fresh = split_tets(mesh, ring, a, b, m);
  double best = -1.0;
  Point start;
  for (const Point& x : start_positions(mesh, link, a, b)) {
    const TetsScore score = score_with_vertex_at(mesh, fresh, m, x);
    const double w = score.valid ? score.worst : -1.0;
    if (w > best) best = w, start = x;
  }
  if (best <= 0) return false;
  mesh.add_vertex(start);
  mesh.replace(ring, fresh, kOptimizedStage);
  int smoothings = 0;
  while (smoothings < 3 && smooth_vertex(mesh, m)) ++smoothings;
  const std::vector<int> star = mesh.tets_around(m);  // a copy: replace() edits the list
  double new_worst = 2.0, new_eta_sum = 0;
  for (int t : star) {
    new_worst = std::min(new_worst, mesh.objective(t));
    new_eta_sum += mesh.eta(t);
  }
  // A split adds a vertex and n tets: it must be worth it.
  const double added = double(star.size()) - double(ring.size());
  if (new_worst > old_worst + kMinSplitGain &&
      keeps_mean_floor(mesh, old_eta_sum, new_eta_sum, added))
    return true;
  mesh.replace(star, old_tets, kOptimizedStage);  // undo; m is left unused
  return false;
}

}  // namespace tetfront::optimize
