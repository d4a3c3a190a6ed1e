#include "optimize/remove_edges.h"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "optimize/objective.h"
#include "optimize/move_score.h"

namespace tetfront::optimize {
namespace {

// The two tets made from link triangle (i, j, k): their worst objective (-1
// unless both are positively oriented, exact, and reach `floor`) and their
// sum of η. Below `floor` a triangle can serve no acceptable triangulation.
struct TriangleShape {
  double worst = -1, eta_sum = 0;
};

TriangleShape triangle_shape(const TetComplex& m, int a, int b, const std::vector<int>& r, int i,
                             int j, int k, double floor) {
  const Point &pa = m.point(a), &pb = m.point(b);
  const Point &pi = m.point(r[i]), &pj = m.point(r[j]), &pk = m.point(r[k]);
  const TetShape below = tet_shape(pi, pj, pk, pb);
  if (!reaches(below, floor, m.floor()) || !positive(pi, pj, pk, pb)) return {};
  const TetShape above = tet_shape(pk, pj, pi, pa);
  if (!reaches(above, floor, m.floor()) || !positive(pk, pj, pi, pa)) return {};
  return {std::min(below.objective, above.objective), below.eta + above.eta};
}

// Every link triangle's shape, indexed [i][j][k] for i < j < k; fixed-size
// arrays, as this runs for every edge of every poor tet.
template <class T>
using LinkTable = std::array<std::array<std::array<T, kMaxEdgeRing>, kMaxEdgeRing>, kMaxEdgeRing>;
template <class T>
using LinkSquare = std::array<std::array<T, kMaxEdgeRing>, kMaxEdgeRing>;

struct ShapeTable {
  int n = 0;
  LinkTable<TriangleShape> shape;
};

void fill_shape_table(const TetComplex& m, int a, int b, const std::vector<int>& r, double floor,
                      ShapeTable& table) {
  table.n = int(r.size());
  for (int i = 0; i < table.n; ++i)
    for (int j = i + 1; j < table.n; ++j)
      for (int k = j + 1; k < table.n; ++k)
        table.shape[i][j][k] = triangle_shape(m, a, b, r, i, j, k, floor);
}

struct Triangulation {
  double worst = -1;    // its worst objective
  double eta_sum = -1;  // its sum of η; -1 when none qualifies
  std::vector<std::array<int, 3>> triangles;  // link indices
};

// Best triangulation of the link polygon: by its worst tet (max-min) when
// `floor` < 0, else by its sum of η among those whose tets all reach `floor`.
Triangulation best_triangulation(const ShapeTable& table, double floor) {
  const int n = table.n;
  const bool by_sum = floor >= 0;
  // value[i][k]: best worst-objective (or η sum) of polygon r_i .. r_k.
  LinkSquare<double> value;
  LinkSquare<int> split;
  for (int i = 0; i + 1 < n; ++i) value[i][i + 1] = by_sum ? 0.0 : 2.0;
  for (int span = 2; span < n; ++span)
    for (int i = 0; i + span < n; ++i) {
      const int k = i + span;
      value[i][k] = -1.0;
      split[i][k] = -1;
      for (int j = i + 1; j < k; ++j) {
        const TriangleShape& t = table.shape[i][j][k];
        if (value[i][j] < 0 || value[j][k] < 0 || t.worst <= 0) continue;
        if (by_sum && t.worst < floor) continue;
        const double v = by_sum ? value[i][j] + value[j][k] + t.eta_sum
                                : std::min({value[i][j], value[j][k], t.worst});
        if (v > value[i][k]) value[i][k] = v, split[i][k] = j;
      }
    }
  Triangulation result;
  if (value[0][n - 1] < 0) return result;
  result.worst = 2.0;
  result.eta_sum = 0;
  std::vector<std::array<int, 2>> pending = {{0, n - 1}};
  while (!pending.empty()) {
    const auto [i, k] = pending.back();
    pending.pop_back();
    if (k - i < 2) continue;
    const int j = split[i][k];
    result.triangles.push_back({i, j, k});
    result.worst = std::min(result.worst, table.shape[i][j][k].worst);
    result.eta_sum += table.shape[i][j][k].eta_sum;
    pending.push_back({i, j});
    pending.push_back({j, k});
  }
  return result;
}

}  // namespace

std::optional<Replacement> plan_edge_removal(const TetComplex& m, int a, int b,
                                             double mean_eta) {
  const std::vector<int> ring = m.tets_around_edge(a, b);
  if (ring.size() < 3 || int(ring.size()) > kMaxEdgeRing) return std::nullopt;
  const std::vector<int> link = closed_edge_link(m, a, b, ring);
  if (link.empty()) return std::nullopt;
  double old_worst = 2.0, old_eta_sum = 0;
  for (int t : ring) old_worst = std::min(old_worst, m.objective(t)), old_eta_sum += m.eta(t);
  ShapeTable table;
  fill_shape_table(m, a, b, link, acceptable_floor(old_worst), table);
  Triangulation tri = best_triangulation(table, -1.0);
  // The flip changes the tet count by n - 4.
  const double added = double(2 * (int(ring.size()) - 2)) - double(ring.size());
  if (!worst_pays(m, old_worst, old_eta_sum, tri.worst, tri.eta_sum, added)) {
    // No gain for the worst tet: take a gain in the mesh's mean η that
    // keeps it: the η sum must gain more than mean_eta per added tet.
    tri = best_triangulation(table, acceptable_floor(old_worst));
    if (!mean_gains(old_worst, old_eta_sum, tri.worst, tri.eta_sum, added, mean_eta))
      return std::nullopt;
  }
  // No triangulation of the link has all its tets positive. (Its scores
  // are then -1, which mean_gains can still accept when the ring holds a tet
  // too flat for its inexact shape, objective -1: the ring would be removed
  // and nothing put in its place.)
  if (tri.triangles.empty()) return std::nullopt;
  Replacement r;
  r.old = ring;
  for (const auto& [i, j, k] : tri.triangles) {
    r.fresh.push_back({link[i], link[j], link[k], b});
    r.fresh.push_back({link[k], link[j], link[i], a});
  }
  return r;
}

bool remove_edge(TetComplex& m, int a, int b, double mean_eta) {
  const std::optional<Replacement> r = plan_edge_removal(m, a, b, mean_eta);
  if (r) m.apply(*r, kOptimizedStage);
  return bool(r);
}

}  // namespace tetfront::optimize
