// The edge nodes of a second-order (10-node) tet mesh.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "check/mesh_checks.h"
#include "elements/second_order.h"

namespace tetfront::check {
namespace {

using elements::edge_key;
using elements::kTriangleEdges;

std::string element_name(long long k) {  // tet k, or boundary triangle -1 - k
  return k >= 0 ? "tet " + std::to_string(k) : "boundary triangle " + std::to_string(-1 - k);
}

// |m - (a + b) / 2| / |b - a|: 0 on a straight-sided element. In halves
// and by hypot, so that huge coordinates do not overflow.
double midpoint_offset(const Point3& a, const Point3& b, const Point3& m) {
  double d[3], e[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = m[k] - (0.5 * a[k] + 0.5 * b[k]);
    e[k] = 0.5 * b[k] - 0.5 * a[k];  // half the edge
  }
  const double half = std::hypot(e[0], e[1], e[2]);
  return half > 0 ? 0.5 * std::hypot(d[0], d[1], d[2]) / half : 0.0;
}

class EdgeNodeCheck {
 public:
  EdgeNodeCheck(const MeshState& s, DefectLog& log)
      : s_(s), log_(log),
        out_of_range_(log.open("edge_node_index_out_of_range",
                               "elements with an edge node index out of range")),
        not_shared_(log.open("edge_nodes_not_shared",
                             "edges whose elements name different edge nodes")),
        corner_(log.open("edge_nodes_at_corners", "edge nodes that are also tet corners")) {}

  void run() {
    is_corner_.assign(s_.mesh.points.size(), 0);
    for (std::size_t t = 0; t < s_.mesh.tets.size(); ++t)
      if (s_.indices_ok[t])
        for (int v : s_.mesh.tets[t]) is_corner_[v] = 1;
    for (std::size_t t = 0; t < s_.mesh.tets.size(); ++t) {
      if (!s_.indices_ok[t] || !in_range(s_.mesh.tet_edge_nodes[t], (long long)t)) continue;
      for (int e = 0; e < 6; ++e)
        visit(s_.mesh.tets[t][kTetEdges[e][0]], s_.mesh.tets[t][kTetEdges[e][1]],
              s_.mesh.tet_edge_nodes[t][e], (long long)t);
    }
    for (std::size_t i = 0; i < s_.mesh.boundary.size(); ++i) {
      const Triangle& f = s_.mesh.boundary[i];
      const long long name = -1 - (long long)i;
      if (!corners_in_range(f) || !in_range(s_.mesh.boundary_edge_nodes[i], name)) continue;
      for (int e = 0; e < 3; ++e)
        visit(f[kTriangleEdges[e][0]], f[kTriangleEdges[e][1]], s_.mesh.boundary_edge_nodes[i][e],
              name);
    }
    log_.figure("edge_nodes", std::to_string(first_.size()), double(first_.size()));
    log_.figure("edge_node_max_offset", shortest(max_offset_), max_offset_);
  }

 private:
  struct First {
    int node;
    long long element;
    bool conflicted;
  };

  bool corners_in_range(const Triangle& f) const {
    return std::all_of(f.begin(), f.end(),
                       [&](int v) { return v >= 0 && v < (long long)s_.mesh.points.size(); });
  }

  template <class Nodes>
  bool in_range(const Nodes& nodes, long long element) {
    const long long n = (long long)s_.mesh.points.size();
    for (int v : nodes)
      if (v < 0 || v >= n) {
        log_.note(out_of_range_, {element}, [&] {
          return element_name(element) + " has edge node " + std::to_string(v) + " of " +
                 std::to_string(n);
        });
        return false;
      }
    return true;
  }

  void visit(int a, int b, int node, long long element) {
    const auto [it, added] = first_.emplace(edge_key(a, b), First{node, element, false});
    if (added) {
      max_offset_ = std::max(max_offset_, midpoint_offset(s_.mesh.points[a], s_.mesh.points[b],
                                                          s_.mesh.points[node]));
      if (is_corner_[node])
        log_.note(corner_, {node}, [&] {
          return "node " + std::to_string(node) + " of edge (" + edge_text(a, b) + ") in " +
                 element_name(element) + " is a tet corner";
        });
      return;
    }
    First& first = it->second;
    if (first.node == node || first.conflicted) return;
    first.conflicted = true;  // counted once per edge
    log_.note(not_shared_, {std::min(a, b), std::max(a, b)}, [&] {
      return "edge (" + edge_text(a, b) + "): " + element_name(first.element) + " has node " +
             std::to_string(first.node) + ", " + element_name(element) + " node " +
             std::to_string(node);
    });
    for (long long e : {first.element, element})
      if (e >= 0) log_.mark_tet(int(e));
  }

  static std::string edge_text(int a, int b) {
    return std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b));
  }

  const MeshState& s_;
  DefectLog& log_;
  int out_of_range_, not_shared_, corner_;
  std::vector<char> is_corner_;
  std::unordered_map<std::uint64_t, First> first_;
  double max_offset_ = 0;
};

}  // namespace

void check_edge_nodes(const MeshState& state, DefectLog& log) {
  const TetMesh& m = state.mesh;
  if (!is_second_order(m) && m.boundary_edge_nodes.empty()) return;
  if (m.tet_edge_nodes.size() != m.tets.size() ||
      m.boundary_edge_nodes.size() != m.boundary.size())
    throw std::invalid_argument(
        "check_tet_mesh: a second-order mesh needs edge nodes per tet and per boundary triangle");
  EdgeNodeCheck(state, log).run();
}

}  // namespace tetfront::check
