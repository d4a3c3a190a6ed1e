#include "io/shell_orientation.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <algorithm>
#include <array>
#include <map>

namespace tetfront::io {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Mesh = CGAL::Surface_mesh<Point>;

// Face f's vertices, in its turning order, from its own halfedge.
std::array<Mesh::Vertex_index, 3> corners(const Mesh& mesh, Mesh::Face_index f) {
  const auto h = mesh.halfedge(f);
  return {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
}

// Whether b turns the way a does (a rotation of it).
bool same_turn(const std::array<Mesh::Vertex_index, 3>& a,
               const std::array<Mesh::Vertex_index, 3>& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3]) return true;
  return false;
}

}  // namespace

ShellOrientation shells_facing_wrong_way(const Mesh& mesh) {
  ShellOrientation out;
  Mesh oriented = mesh;
  PMP::orient_to_bound_a_volume(oriented);
  out.orientable = PMP::does_bound_a_volume(oriented) && PMP::is_outward_oriented(oriented);
  auto shell = oriented.add_property_map<Mesh::Face_index, std::size_t>("f:shell", 0).first;
  out.shells = PMP::connected_components(oriented, shell);
  std::map<std::size_t, WrongShell> wrong;  // by shell; faces come in index order
  for (const Mesh::Face_index f : mesh.faces()) {
    if (same_turn(corners(mesh, f), corners(oriented, f))) continue;
    ++wrong.try_emplace(shell[f], WrongShell{std::size_t(f.idx()), 0}).first->second.faces;
  }
  for (const auto& [id, w] : wrong) out.wrong.push_back(w);
  std::sort(out.wrong.begin(), out.wrong.end(),
            [](const WrongShell& a, const WrongShell& b) { return a.first_face < b.first_face; });
  return out;
}

}  // namespace tetfront::io
