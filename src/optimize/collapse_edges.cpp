#include "optimize/collapse_edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "optimize/objective.h"
#include "optimize/move_score.h"

namespace tetfront::optimize {
namespace {

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

template <class T>
std::size_t common(const std::vector<T>& a, const std::vector<T>& b) {
  std::size_t n = 0;
  for (auto i = a.begin(), j = b.begin(); i != a.end() && j != b.end();) {
    if (*i < *j) ++i;
    else if (*j < *i) ++j;
    else ++n, ++i, ++j;
  }
  return n;
}

// The link of vertex w, as sorted vertex, edge and triangle lists.
struct Link {
  std::vector<int> vertices;
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 3>> triangles;
};

Link link_of(const TetComplex& m, int w) {
  Link link;
  for (int t : m.tets_around(w)) {
    std::array<int, 3> f{};
    for (int i = 0, k = 0; i < 4; ++i)
      if (m.tet(t)[i] != w) f[k++] = m.tet(t)[i];
    std::sort(f.begin(), f.end());
    link.triangles.push_back(f);
    link.edges.push_back({f[0], f[1]});
    link.edges.push_back({f[0], f[2]});
    link.edges.push_back({f[1], f[2]});
    link.vertices.insert(link.vertices.end(), f.begin(), f.end());
  }
  sort_unique(link.vertices);
  sort_unique(link.edges);
  sort_unique(link.triangles);
  return link;
}

// Lk(u) ∩ Lk(v) = Lk(uv): the common link vertices are the ring's, the
// common link edges the ring's opposite edges, and no triangle is common.
bool link_condition(const TetComplex& m, int u, int v, const std::vector<int>& ring) {
  const Link lu = link_of(m, u), lv = link_of(m, v);
  std::vector<int> ring_vertices;
  std::vector<std::array<int, 2>> ring_edges;
  for (int t : ring) {
    std::array<int, 2> e{};
    for (int i = 0, k = 0; i < 4; ++i)
      if (m.tet(t)[i] != u && m.tet(t)[i] != v) e[k++] = m.tet(t)[i];
    std::sort(e.begin(), e.end());
    ring_edges.push_back(e);
    ring_vertices.insert(ring_vertices.end(), e.begin(), e.end());
  }
  sort_unique(ring_vertices);
  sort_unique(ring_edges);
  return common(lu.vertices, lv.vertices) == ring_vertices.size() &&
         common(lu.edges, lv.edges) == ring_edges.size() &&
         common(lu.triangles, lv.triangles) == 0;
}

double mean_edge_around(const TetComplex& m, int u) {
  double sum = 0;
  int count = 0;
  for (int t : m.tets_around(u))
    for (int w : m.tet(t))
      if (w != u) sum += std::sqrt((m.point(w) - m.point(u)).squared_length()), ++count;
  return count > 0 ? sum / count : 0.0;
}

// Whether edge uv is shorter than kShortEdge times the mean edge around u.
// The mean's square is at most the mean of the squares: that bound, free of
// roots, settles most edges (they are not short).
bool is_short_edge(const TetComplex& m, int u, int v) {
  const double length2 = (m.point(v) - m.point(u)).squared_length();
  double sum2 = 0;
  int count = 0;
  for (int t : m.tets_around(u))
    for (int w : m.tet(t))
      if (w != u) sum2 += (m.point(w) - m.point(u)).squared_length(), ++count;
  if (count == 0 || length2 >= kShortEdge * kShortEdge * (sum2 / count)) return false;
  return std::sqrt(length2) < kShortEdge * mean_edge_around(m, u);
}

}  // namespace

std::optional<Replacement> plan_edge_collapse(const TetComplex& m, int u, int v,
                                              double mean_eta, bool any_length) {
  if (m.is_fixed(u)) return std::nullopt;
  if (!any_length && !is_short_edge(m, u, v)) return std::nullopt;
  const std::vector<int> star = m.tets_around(u);
  const std::vector<int> ring = m.tets_around_edge(u, v);
  if (ring.empty()) return std::nullopt;
  // The merged vertex's tets: u's outside the ring with v for u, and v's
  // outside the ring; they replace the union of both stars.
  std::vector<Tet> fresh;
  double old_worst = 2.0, old_eta_sum = 0;
  for (int t : star) {
    old_worst = std::min(old_worst, m.objective(t));
    old_eta_sum += m.eta(t);
    if (std::find(ring.begin(), ring.end(), t) != ring.end()) continue;
    Tet n = m.tet(t);
    std::replace(n.begin(), n.end(), u, v);
    fresh.push_back(n);
  }
  std::vector<Tet> merged = fresh;
  for (int t : m.tets_around(v)) {
    if (std::find(ring.begin(), ring.end(), t) != ring.end()) continue;
    old_worst = std::min(old_worst, m.objective(t));
    old_eta_sum += m.eta(t);
    merged.push_back(m.tet(t));
  }
  const double added = -double(ring.size());
  // v stays, or (when free) moves to the edge's midpoint.
  std::vector<Point> positions = {m.point(v)};
  if (!m.is_fixed(v)) positions.push_back(CGAL::midpoint(m.point(u), m.point(v)));
  for (const Point& x : positions) {
    const TetsScore score =
        score_with_vertex_at(m, merged, v, x, acceptable_floor(old_worst));
    if (!move_pays(m, old_worst, old_eta_sum, score, added, mean_eta)) continue;
    // The topology test last: it costs more than the shapes, which reject most.
    if (!link_condition(m, u, v, ring)) return std::nullopt;
    return Replacement{star, fresh, v, x};
  }
  return std::nullopt;
}

bool collapse_edge(TetComplex& m, int u, int v, double mean_eta, bool any_length) {
  const std::optional<Replacement> r = plan_edge_collapse(m, u, v, mean_eta, any_length);
  if (r) m.apply(*r, kOptimizedStage);
  return bool(r);
}

}  // namespace tetfront::optimize
