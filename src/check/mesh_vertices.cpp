// Vertex checks of a tet mesh.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "check/mesh_checks.h"

namespace tetfront::check {
namespace {

void check_indices(MeshState& s, DefectLog& log) {
  const int bad = log.open("vertex_index_out_of_range", "tets with a vertex index out of range");
  const long long n = static_cast<long long>(s.mesh.points.size());
  s.indices_ok.assign(s.mesh.tets.size(), 1);
  for (std::size_t t = 0; t < s.mesh.tets.size(); ++t) {
    const Tet& v = s.mesh.tets[t];
    if (std::all_of(v.begin(), v.end(), [&](int i) { return i >= 0 && i < n; })) continue;
    s.indices_ok[t] = 0;
    log.note(bad, {static_cast<long long>(t)}, [&] {
      return "tet " + std::to_string(t) + " has vertices " +
             index_list({v[0], v[1], v[2], v[3]}) + " of " + std::to_string(n);
    });
  }
}

void check_finite(MeshState& s, DefectLog& log) {
  const int nonfinite = log.open("nonfinite_vertices", "vertices with non-finite coordinates");
  s.finite.assign(s.mesh.points.size(), 1);
  for (std::size_t v = 0; v < s.mesh.points.size(); ++v) {
    const Point3& p = s.mesh.points[v];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    s.finite[v] = 0;
    log.note(nonfinite, {static_cast<long long>(v)},
             [&] { return "vertex " + std::to_string(v) + " at " + coordinates(p); });
  }
}

// Identical as doubles: -0 and +0 are one position. Non-finite vertices
// are left alone (they take part in no geometric check).
void check_identical(MeshState& s, DefectLog& log) {
  const int identical = log.open("duplicate_vertices", "vertices at identical coordinates");
  const auto& p = s.mesh.points;
  std::vector<int> order;
  order.reserve(p.size());
  for (std::size_t v = 0; v < p.size(); ++v)
    if (s.finite[v]) order.push_back(static_cast<int>(v));
  std::sort(order.begin(), order.end(), [&](int a, int b) { return p[a] < p[b] || (p[a] == p[b] && a < b); });
  s.canonical.resize(p.size());
  std::iota(s.canonical.begin(), s.canonical.end(), 0);
  std::vector<std::pair<int, int>> twins;  // (later vertex, its canonical)
  for (std::size_t b = 0, e = 0; b < order.size(); b = e) {
    while (e < order.size() && p[order[e]] == p[order[b]]) ++e;
    for (std::size_t i = b + 1; i < e; ++i) {
      s.canonical[order[i]] = order[b];
      twins.emplace_back(order[i], order[b]);
    }
  }
  std::sort(twins.begin(), twins.end());
  for (const auto& [v, first] : twins)
    log.note(identical, {first, v}, [&, v = v, first = first] {
      return "vertices " + std::to_string(first) + " and " + std::to_string(v) + " at " +
             coordinates(p[v]);
    });
}

void check_unused(const MeshState& s, DefectLog& log) {
  const int unused = log.open("unused_vertices", "vertices used by no tet");
  std::vector<char> used(s.mesh.points.size(), 0);
  for (std::size_t t = 0; t < s.mesh.tets.size(); ++t)
    if (s.indices_ok[t])
      for (const int v : s.mesh.tets[t]) used[v] = 1;
  // A second-order mesh's edge nodes are used too (check_edge_nodes
  // reports those out of range).
  const auto use = [&](const auto& nodes) {
    for (const int v : nodes)
      if (v >= 0 && v < static_cast<long long>(used.size())) used[v] = 1;
  };
  for (const auto& nodes : s.mesh.tet_edge_nodes) use(nodes);
  for (const auto& nodes : s.mesh.boundary_edge_nodes) use(nodes);
  for (std::size_t v = 0; v < used.size(); ++v)
    if (!used[v])
      log.note(unused, {static_cast<long long>(v)}, [&] {
        return "vertex " + std::to_string(v) + " at " + coordinates(s.mesh.points[v]);
      });
}

}  // namespace

void check_vertices(MeshState& state, DefectLog& log) {
  check_indices(state, log);
  check_finite(state, log);
  state.points.reserve(state.mesh.points.size());
  for (const Point3& p : state.mesh.points) state.points.emplace_back(p[0], p[1], p[2]);
  check_identical(state, log);
  check_unused(state, log);
}

}  // namespace tetfront::check
