#include "elements/second_order.h"

#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "tetfront/tetfront.h"

namespace tetfront {

using elements::edge_key;
using elements::kTriangleEdges;

TetMesh make_second_order(const TetMesh& linear) {
  if (is_second_order(linear)) throw std::invalid_argument("the mesh is already second-order");
  TetMesh mesh = linear;
  std::unordered_map<std::uint64_t, int> node_of_edge;
  node_of_edge.reserve(2 * linear.tets.size() + linear.boundary.size());
  // The midpoint of (a, b), added on the edge's first use.
  const auto node = [&](int a, int b) {
    const auto [it, added] = node_of_edge.emplace(edge_key(a, b), int(mesh.points.size()));
    if (added) {
      const Point3 &p = linear.points[a], &q = linear.points[b];
      // Halves first: the same double as (p + q) / 2, but for coordinates
      // whose sum would overflow.
      mesh.points.push_back(
          {0.5 * p[0] + 0.5 * q[0], 0.5 * p[1] + 0.5 * q[1], 0.5 * p[2] + 0.5 * q[2]});
    }
    return it->second;
  };
  mesh.tet_edge_nodes.reserve(linear.tets.size());
  for (const Tet& t : linear.tets) {
    std::array<int, 6> nodes{};
    for (int e = 0; e < 6; ++e) nodes[e] = node(t[kTetEdges[e][0]], t[kTetEdges[e][1]]);
    mesh.tet_edge_nodes.push_back(nodes);
  }
  mesh.boundary_edge_nodes.reserve(linear.boundary.size());
  for (const Triangle& f : linear.boundary) {
    std::array<int, 3> nodes{};
    for (int e = 0; e < 3; ++e) nodes[e] = node(f[kTriangleEdges[e][0]], f[kTriangleEdges[e][1]]);
    mesh.boundary_edge_nodes.push_back(nodes);
  }
  return mesh;
}

namespace elements {

ElementNodes tet_nodes(const TetMesh& mesh, std::size_t t, const int (&edge_order)[6]) {
  ElementNodes out;
  for (int v : mesh.tets[t]) out.v[out.n++] = v;
  if (is_second_order(mesh))
    for (int k = 0; k < 6; ++k) out.v[out.n++] = mesh.tet_edge_nodes[t][edge_order[k]];
  return out;
}

std::array<Point3, 10> tet_node_points(const TetMesh& mesh, std::size_t t) {
  const ElementNodes nodes = tet_nodes(mesh, t, kOwnTetEdges);
  std::array<Point3, 10> points{};
  for (std::size_t k = 0; k < nodes.size() && k < 10; ++k) points[k] = mesh.points[nodes[k]];
  return points;
}

ElementNodes triangle_nodes(const TetMesh& mesh, std::size_t i) {
  ElementNodes out;
  for (int v : mesh.boundary[i]) out.v[out.n++] = v;
  if (is_second_order(mesh))
    for (int k = 0; k < 3; ++k) out.v[out.n++] = mesh.boundary_edge_nodes[i][k];
  return out;
}

const char* mixed_tet_order(const TetMesh& mesh, bool second_order) {
  if (mesh.tets.empty() || second_order == is_second_order(mesh)) return nullptr;
  return second_order ? "a 10-node tet after 4-node ones" : "a 4-node tet after 10-node ones";
}

const char* mixed_triangle_order(const TetMesh& mesh, bool second_order) {
  if (mesh.boundary.empty() || second_order == !mesh.boundary_edge_nodes.empty()) return nullptr;
  return second_order ? "a 6-node triangle after 3-node ones" : "a 3-node triangle after 6-node ones";
}

std::string finish_second_order(TetMesh& mesh) {
  if (!is_second_order(mesh)) {
    if (mesh.boundary_edge_nodes.empty()) return "";
    return mesh.tets.empty() ? "6-node (second-order) triangles and no tets: a surface must be "
                               "linear, 3-node triangles"
                             : "6-node triangles with 4-node tets";
  }
  if (!mesh.boundary_edge_nodes.empty()) return "";
  std::unordered_map<std::uint64_t, int> node_of_edge;
  node_of_edge.reserve(2 * mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int e = 0; e < 6; ++e)
      node_of_edge.emplace(edge_key(mesh.tets[t][kTetEdges[e][0]], mesh.tets[t][kTetEdges[e][1]]),
                           mesh.tet_edge_nodes[t][e]);
  mesh.boundary_edge_nodes.reserve(mesh.boundary.size());
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    std::array<int, 3> nodes{};
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.boundary[i][kTriangleEdges[e][0]], b = mesh.boundary[i][kTriangleEdges[e][1]];
      const auto it = node_of_edge.find(edge_key(a, b));
      if (it == node_of_edge.end()) {
        mesh.boundary_edge_nodes.clear();
        return "boundary triangle " + std::to_string(i) + "'s edge (" + std::to_string(a) + ", " +
               std::to_string(b) + ") is no tet's edge, so it has no edge node";
      }
      nodes[e] = it->second;
    }
    mesh.boundary_edge_nodes.push_back(nodes);
  }
  return "";
}

}  // namespace elements
}  // namespace tetfront
