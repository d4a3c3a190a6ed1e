// Second-order (10-node) tets: the edge nodes, and the orders in which the
// file formats list them. A format lists a tet's corners, then its six edge
// nodes; kXxxTetEdges[k] is the edge (an index into kTetEdges, the order of
// TetMesh::tet_edge_nodes) of the format's k-th edge node. Triangles list
// edges 01, 12, 20 in every format here, as TetMesh::boundary_edge_nodes.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "tetfront/mesh.h"

namespace tetfront::elements {

// A triangle's edges, in the order of TetMesh::boundary_edge_nodes.
inline constexpr int kTriangleEdges[3][2] = {{0, 1}, {1, 2}, {2, 0}};

// An edge (a, b) as one key, whichever way round.
inline std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// Gmsh's 11 (10-node tetrahedron): 01, 12, 02, 03, 23, 13.
inline constexpr int kGmshTetEdges[6] = {0, 3, 1, 2, 5, 4};
// VTK_QUADRATIC_TETRA (24): 01, 12, 02, 03, 13, 23.
inline constexpr int kVtkTetEdges[6] = {0, 3, 1, 2, 4, 5};
// TetGen's -o2 .ele: 23, 03, 01, 12, 13, 02 (read off tetgen 1.6's output).
inline constexpr int kTetgenTetEdges[6] = {5, 2, 0, 3, 4, 1};

// A tet's nodes in a format's order: 4 corners, or 10 for a second-order mesh.
struct ElementNodes {
  std::array<int, 10> v{};
  int n = 0;
  std::size_t size() const { return std::size_t(n); }
  int operator[](std::size_t k) const { return v[k]; }
};
ElementNodes tet_nodes(const TetMesh& mesh, std::size_t t, const int (&edge_order)[6]);
// TetMesh::tet_edge_nodes' own order, kTetEdges'.
inline constexpr int kOwnTetEdges[6] = {0, 1, 2, 3, 4, 5};
// Second-order tet t's 10 nodes as points, corners then edge nodes in
// kTetEdges' order (numerics/p2_jacobian.h's); its indices must be in range.
std::array<Point3, 10> tet_node_points(const TetMesh& mesh, std::size_t t);
ElementNodes triangle_nodes(const TetMesh& mesh, std::size_t i);

// For readers, before adding a tet (or triangle) that is second-order or
// not: why it does not fit the elements read so far, or null.
const char* mixed_tet_order(const TetMesh& mesh, bool second_order);
const char* mixed_triangle_order(const TetMesh& mesh, bool second_order);

// For readers, once every element is read: 3-node boundary triangles of a
// second-order mesh (TetMesh::boundary rebuilt from the tets, or a file
// that lists only corners) get the edge nodes of the tets' edges. Returns
// what is wrong, or empty: 6-node triangles with 4-node tets, or a boundary
// edge that no tet has.
std::string finish_second_order(TetMesh& mesh);

}  // namespace tetfront::elements
