// Abaqus / CalculiX input (.inp): the nodes, the tets as C3D4 (or C3D10) in
// the element set "domain", with regions an element set "region_L" per
// label L, and per boundary marker a node set and an element-face surface, so that
// boundary conditions (*BOUNDARY on the node set) and loads (*DSLOAD on the
// surface) can be put on the surface's parts.
#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "elements/second_order.h"
#include "io/abaqus_faces.h"
#include "io/atomic_writer.h"
#include "io/tet_mesh_io.h"

namespace tetfront::io {
namespace {

constexpr int kPerLine = 16;  // Abaqus reads at most 16 entries a data line

// The name of marker m's sets: boundary_m, or "boundary" when every marker is 1.
std::string set_name(int m, bool plain) {
  if (plain) return "boundary";
  return m >= 0 ? "boundary_" + std::to_string(m) : "boundary_minus_" + std::to_string(-m);
}

// Per boundary triangle, the tet that has it as a face and Abaqus's number
// of that face. Throws when a triangle is no tet's face.
std::vector<std::array<int, 2>> boundary_faces(const TetMesh& mesh, const std::string& path) {
  std::map<std::array<int, 3>, std::vector<int>> triangles_of;  // by vertex set
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    std::array<int, 3> f = mesh.boundary[i];
    std::sort(f.begin(), f.end());
    triangles_of[f].push_back(int(i));
  }
  std::vector<std::array<int, 2>> faces(mesh.boundary.size(), {-1, 0});
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> f{};
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != k) f[j++] = mesh.tets[t][i];
      std::sort(f.begin(), f.end());
      const auto it = triangles_of.find(f);
      if (it == triangles_of.end()) continue;
      for (int i : it->second)
        if (faces[i][0] < 0) faces[i] = {int(t), kAbaqusFaceOpposite[k]};
    }
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (faces[i][0] < 0)
      throw std::runtime_error(path + ": cannot write: boundary triangle " + std::to_string(i) +
                               " is no tet's face");
  return faces;
}

void write_nodes_and_tets(const TetMesh& mesh, AtomicWriter& out) {
  out.text("*HEADING\ntetfront\n*NODE\n");
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Point3& p = mesh.points[i];
    out.integer(i + 1LL).text(", ").real(p[0]).text(", ").real(p[1]).text(", ").real(p[2]).ch('\n');
  }
  out.text(is_second_order(mesh) ? "*ELEMENT, TYPE=C3D10, ELSET=domain\n"
                                 : "*ELEMENT, TYPE=C3D4, ELSET=domain\n");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    out.integer(t + 1LL);
    // C3D10's edge nodes: 1-2, 2-3, 3-1, 1-4, 2-4, 3-4, VTK's order.
    const elements::ElementNodes nodes = elements::tet_nodes(mesh, t, elements::kVtkTetEdges);
    for (std::size_t k = 0; k < nodes.size(); ++k) out.text(", ").integer(nodes[k] + 1LL);
    out.ch('\n');
  }
}

// A list of 1-based ids, kPerLine a line.
void write_ids(const std::vector<int>& ids, AtomicWriter& out) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out.integer(ids[i] + 1LL);
    out.text(i + 1 == ids.size() || (i + 1) % kPerLine == 0 ? "\n" : ", ");
  }
}

// Per region label, its tets' element set (none without tet_regions), so that
// a material (*SOLID SECTION, ELSET=region_L) can be put on each solid.
void write_region_sets(const TetMesh& mesh, AtomicWriter& out) {
  std::map<int, std::vector<int>> tets_of;  // label -> its tets, in order
  for (std::size_t t = 0; t < mesh.tet_regions.size(); ++t)
    tets_of[mesh.tet_regions[t]].push_back(int(t));
  for (const auto& [label, tets] : tets_of) {
    const long long l = label;
    out.text("*ELSET, ELSET=region_");
    out.text(l >= 0 ? std::to_string(l) : "minus_" + std::to_string(-l)).ch('\n');
    write_ids(tets, out);
  }
}

void write_boundary_sets(const TetMesh& mesh, const std::string& path, AtomicWriter& out) {
  const std::vector<std::array<int, 2>> faces = boundary_faces(mesh, path);
  std::map<int, std::vector<int>> triangles_of;  // marker -> its triangles, in order
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    triangles_of[mesh.boundary_markers.empty() ? 1 : mesh.boundary_markers[i]].push_back(int(i));
  const bool plain = triangles_of.size() == 1 && triangles_of.begin()->first == 1;
  for (const auto& [marker, triangles] : triangles_of) {
    const std::string name = set_name(marker, plain);
    std::vector<int> nodes;
    for (int i : triangles) {
      const elements::ElementNodes n = elements::triangle_nodes(mesh, i);
      for (std::size_t k = 0; k < n.size(); ++k) nodes.push_back(n[k]);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    out.text("*NSET, NSET=").text(name).ch('\n');
    write_ids(nodes, out);
    out.text("*SURFACE, NAME=").text(name).text(", TYPE=ELEMENT\n");
    for (int i : triangles)
      out.integer(faces[i][0] + 1LL).text(", S").integer(faces[i][1]).ch('\n');
  }
}

}  // namespace

void write_abaqus(const TetMesh& mesh, const std::string& path) {
  check_writable(mesh, path);
  AtomicWriter out(path);
  write_nodes_and_tets(mesh, out);
  write_region_sets(mesh, out);
  write_boundary_sets(mesh, path, out);
  out.commit();
}

}  // namespace tetfront::io
