#include "optimize/flip_faces.h"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "optimize/objective.h"
#include "optimize/move_score.h"

namespace tetfront::optimize {
namespace {

// The other tet on face (p, q, r), or -1 on the boundary.
int neighbour_across(const TetComplex& m, int t, int p, int q, int r) {
  for (int u : m.tets_around_edge(p, q)) {
    if (u == t) continue;
    const Tet& v = m.tet(u);
    if (std::find(v.begin(), v.end(), r) != v.end()) return u;
  }
  return -1;
}

}  // namespace

std::optional<Replacement> plan_face_flip_2_3(const TetComplex& m, int t, int corner,
                                              double mean_eta) {
  const Tet& tet = m.tet(t);
  const int d = tet[corner];
  std::array<int, 3> face{};
  for (int i = 0, k = 0; i < 4; ++i)
    if (i != corner) face[k++] = tet[i];
  if (!positive(m.point(face[0]), m.point(face[1]), m.point(face[2]), m.point(d)))
    std::swap(face[1], face[2]);  // now d is on the face's positive side
  const int other = neighbour_across(m, t, face[0], face[1], face[2]);
  if (other < 0) return std::nullopt;
  int e = -1;
  for (int u : m.tet(other))
    if (u != face[0] && u != face[1] && u != face[2]) e = u;
  Replacement r;
  r.old = {t, other};
  for (int i = 0; i < 3; ++i) r.fresh.push_back({face[i], face[(i + 1) % 3], e, d});
  const double old_worst = std::min(m.objective(t), m.objective(other));
  const TetsScore score =
      score_with_vertex_at(m, r.fresh, -1, Point(), acceptable_floor(old_worst));
  if (!move_pays(m, old_worst, m.eta(t) + m.eta(other), score, 1.0, mean_eta))
    return std::nullopt;
  return r;
}

bool flip_face_2_3(TetComplex& m, int t, int corner, double mean_eta) {
  const std::optional<Replacement> r = plan_face_flip_2_3(m, t, corner, mean_eta);
  if (r) m.apply(*r, kOptimizedStage);
  return bool(r);
}

}  // namespace tetfront::optimize
