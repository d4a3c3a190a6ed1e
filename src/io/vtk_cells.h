// The VTK cells a tet mesh is made of, for the .vtu and .vtk readers:
// VTK_TETRA (10) and VTK_TRIANGLE (5), and their second-order forms
// VTK_QUADRATIC_TETRA (24) and VTK_QUADRATIC_TRIANGLE (22).
#pragma once
#include <array>
#include <cstdint>

#include "elements/second_order.h"
#include "tetfront/mesh.h"

namespace tetfront::io {

enum class VtkCellKind { tet, triangle, other };

// Vertices, lines and quadratic edges (VTK 1-4 and 21): nothing a tet mesh
// needs, skipped by the readers.
inline bool is_vtk_point_or_line(std::int64_t type) {
  return (type >= 1 && type <= 4) || type == 21;
}

// Adds cell `v` (`size` point ids) of VTK `type` to the mesh when it is one
// of those (with its number of points), and says which it was. `mixed`
// gets why it was not added when it would mix first- and second-order
// cells (else null).
template <class Id>
VtkCellKind add_vtk_cell(TetMesh& mesh, std::int64_t type, const Id* v, std::int64_t size,
                         const char*& mixed) {
  mixed = nullptr;
  const bool tet = (type == 10 && size == 4) || (type == 24 && size == 10);
  const bool triangle = (type == 5 && size == 3) || (type == 22 && size == 6);
  if (tet) {
    if ((mixed = elements::mixed_tet_order(mesh, type == 24))) return VtkCellKind::other;
    mesh.tets.push_back({int(v[0]), int(v[1]), int(v[2]), int(v[3])});
    if (type == 24) {
      std::array<int, 6> edges{};
      for (int k = 0; k < 6; ++k) edges[elements::kVtkTetEdges[k]] = int(v[4 + k]);
      mesh.tet_edge_nodes.push_back(edges);
    }
    return VtkCellKind::tet;
  }
  if (triangle) {
    if ((mixed = elements::mixed_triangle_order(mesh, type == 22))) return VtkCellKind::other;
    mesh.boundary.push_back({int(v[0]), int(v[1]), int(v[2])});
    if (type == 22) mesh.boundary_edge_nodes.push_back({int(v[3]), int(v[4]), int(v[5])});
    return VtkCellKind::triangle;
  }
  return VtkCellKind::other;
}

}  // namespace tetfront::io
