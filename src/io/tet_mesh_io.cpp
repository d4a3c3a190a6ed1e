#include "io/tet_mesh_io.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "elements/second_order.h"
#include "elements/solid_regions.h"
#include "io/atomic_writer.h"
#include "io/inflate.h"
#include "io/read_whole_file.h"
#include "io/text_encoding.h"
#include "io/vtk_cells.h"
#include "quality/tet_metrics.h"

namespace tetfront::io {

void check_writable(const TetMesh& mesh, const std::string& path) {
  auto refuse = [&](const std::string& why) {
    throw std::runtime_error(path + ": cannot write: " + why);
  };
  const auto n = static_cast<long long>(mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    for (const double x : mesh.points[i])
      if (!std::isfinite(x)) refuse("vertex " + std::to_string(i) + " is not finite");
  auto check_cell = [&](const auto& cell, const char* kind, std::size_t i) {
    for (const int v : cell)
      if (v < 0 || v >= n)
        refuse(std::string(kind) + " " + std::to_string(i) + " has vertex " +
               std::to_string(v) + " of " + std::to_string(n));
  };
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) check_cell(mesh.tets[i], "tet", i);
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    check_cell(mesh.boundary[i], "boundary triangle", i);
  if (!mesh.boundary_markers.empty() && mesh.boundary_markers.size() != mesh.boundary.size())
    refuse("boundary_markers has " + std::to_string(mesh.boundary_markers.size()) +
           " entries for " + std::to_string(mesh.boundary.size()) + " boundary triangles");
  if (!mesh.tet_stage.empty() && mesh.tet_stage.size() != mesh.tets.size())
    refuse("tet_stage has " + std::to_string(mesh.tet_stage.size()) + " entries for " +
           std::to_string(mesh.tets.size()) + " tets");
  if (!mesh.tet_regions.empty() && mesh.tet_regions.size() != mesh.tets.size())
    refuse("tet_regions has " + std::to_string(mesh.tet_regions.size()) + " entries for " +
           std::to_string(mesh.tets.size()) + " tets");
  if (!is_second_order(mesh) && mesh.boundary_edge_nodes.empty()) return;
  if (mesh.tet_edge_nodes.size() != mesh.tets.size() ||
      mesh.boundary_edge_nodes.size() != mesh.boundary.size())
    refuse("a second-order mesh needs edge nodes for each of its " +
           std::to_string(mesh.tets.size()) + " tets and " + std::to_string(mesh.boundary.size()) +
           " boundary triangles, not " + std::to_string(mesh.tet_edge_nodes.size()) + " and " +
           std::to_string(mesh.boundary_edge_nodes.size()));
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) check_cell(mesh.tet_edge_nodes[i], "tet", i);
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    check_cell(mesh.boundary_edge_nodes[i], "boundary triangle", i);
}


namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// ---------------------------------------------------------------- writing

// Boundary triangle i's marker: 1 when the mesh has none.
int marker_of(const TetMesh& mesh, std::size_t i) {
  return mesh.boundary_markers.empty() ? 1 : mesh.boundary_markers[i];
}

int region_of(const TetMesh& mesh, std::size_t t) {
  return mesh.tet_regions.empty() ? 1 : mesh.tet_regions[t];
}

template <class Cell>
void put_cell_one_based(AtomicWriter& out, const Cell& cell) {
  for (std::size_t k = 0; k < cell.size(); ++k) {
    if (k) out.ch(' ');
    out.integer(cell[k] + 1LL);
  }
}

template <class Cell>
void put_cell(AtomicWriter& out, const Cell& cell) {
  for (std::size_t k = 0; k < cell.size(); ++k) {
    if (k) out.ch(' ');
    out.integer(cell[k]);
  }
}

void write_medit_body(const TetMesh& mesh, AtomicWriter& out) {
  if (is_second_order(mesh))
    throw std::runtime_error(out.path() + ": cannot write: " + kMeditSecondOrder);
  out.text("MeshVersionFormatted 2\nDimension 3\nVertices\n").integer(mesh.points.size()).ch('\n');
  for (const Point3& p : mesh.points)
    out.real(p[0]).ch(' ').real(p[1]).ch(' ').real(p[2]).text(" 0\n");
  if (!mesh.boundary.empty()) {
    out.text("Triangles\n").integer(mesh.boundary.size()).ch('\n');
    for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
      put_cell_one_based(out, mesh.boundary[i]);
      out.ch(' ').integer(marker_of(mesh, i)).ch('\n');
    }
  }
  if (!mesh.tets.empty()) {
    out.text("Tetrahedra\n").integer(mesh.tets.size()).ch('\n');
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      put_cell_one_based(out, mesh.tets[t]);
      out.ch(' ').integer(region_of(mesh, t)).ch('\n');
    }
  }
  out.text("End\n");
}

std::array<double, 6> bounding_box(const TetMesh& mesh) {
  if (mesh.points.empty()) return {0, 0, 0, 0, 0, 0};
  std::array<double, 6> box = {mesh.points[0][0], mesh.points[0][1], mesh.points[0][2],
                               mesh.points[0][0], mesh.points[0][1], mesh.points[0][2]};
  for (const Point3& p : mesh.points)
    for (int k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], p[k]);
      box[3 + k] = std::max(box[3 + k], p[k]);
    }
  return box;
}

// The boundary's surface entities in a .msh: one per distinct marker,
// ascending, tagged 1, 2, ...; each marker > 0 is also its physical tag.
struct GmshSurfaces {
  std::vector<int> markers;                  // of entity tag i + 1
  std::vector<std::vector<int>> triangles;   // per entity, in boundary order
};

GmshSurfaces gmsh_surfaces(const TetMesh& mesh) {
  GmshSurfaces g;
  if (mesh.boundary.empty()) return g;
  g.markers = mesh.boundary_markers.empty() ? std::vector<int>{1} : mesh.boundary_markers;
  std::sort(g.markers.begin(), g.markers.end());
  g.markers.erase(std::unique(g.markers.begin(), g.markers.end()), g.markers.end());
  g.triangles.resize(g.markers.size());
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    const auto at = std::lower_bound(g.markers.begin(), g.markers.end(), marker_of(mesh, i));
    g.triangles[at - g.markers.begin()].push_back(int(i));
  }
  return g;
}

// The volume entities of a .msh: one (tag 1, physical 2 "domain") for a mesh
// without regions, else one per distinct region label, ascending, tagged 1,
// 2, ...; each label > 0 is also its physical tag, named "region_L".
struct GmshVolumes {
  bool plain = true;                         // no tet_regions
  std::vector<int> labels;                   // of entity tag i + 1
  std::vector<std::vector<int>> tets;        // per entity, in tet order
  std::vector<std::vector<int>> surfaces;    // per entity, its bounding surface tags
};

GmshVolumes gmsh_volumes(const TetMesh& mesh, const GmshSurfaces& surfaces) {
  GmshVolumes g;
  g.plain = mesh.tet_regions.empty();
  g.labels = g.plain ? std::vector<int>{1} : mesh.tet_regions;
  std::sort(g.labels.begin(), g.labels.end());
  g.labels.erase(std::unique(g.labels.begin(), g.labels.end()), g.labels.end());
  const auto entity = [&](int label) {
    return std::lower_bound(g.labels.begin(), g.labels.end(), label) - g.labels.begin();
  };
  g.tets.resize(g.labels.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    g.tets[entity(region_of(mesh, t))].push_back(int(t));
  g.surfaces.resize(g.labels.size());
  if (g.plain) {
    for (std::size_t e = 0; e < surfaces.markers.size(); ++e) g.surfaces[0].push_back(int(e) + 1);
    return g;
  }
  const std::vector<int> regions = elements::triangle_regions(mesh);
  for (std::size_t e = 0; e < surfaces.markers.size(); ++e) {
    std::vector<int> labels;
    for (int i : surfaces.triangles[e]) labels.push_back(regions[i]);
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    for (int label : labels) g.surfaces[entity(label)].push_back(int(e) + 1);
  }
  return g;
}

// Gmsh 4.1: a surface entity per marker (gmsh_surfaces) holding its boundary
// triangles, a volume entity per region (gmsh_volumes) bounded by the
// surfaces of its triangles and holding its tets; the nodes are all on
// volume 1. Physical names: "boundary" when every marker is 1 (or none are
// given), else "boundary_M" per marker M > 0; the volume is physical 2,
// "domain", or per region label L > 0 physical L, "region_L".
void write_gmsh_header(const TetMesh& mesh, const GmshSurfaces& surfaces,
                       const GmshVolumes& volumes, AtomicWriter& out) {
  const bool plain = surfaces.markers.size() == 1 && surfaces.markers[0] == 1;
  std::vector<int> physical;
  for (int m : surfaces.markers)
    if (m > 0) physical.push_back(m);
  std::vector<int> volume_physical;
  for (int label : volumes.labels)
    if (volumes.plain || label > 0) volume_physical.push_back(volumes.plain ? 2 : label);
  out.text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  out.text("$PhysicalNames\n").integer(physical.size() + volume_physical.size()).ch('\n');
  for (int m : physical) {
    out.text("2 ").integer(m).text(" \"boundary");
    if (!plain) out.ch('_').integer(m);
    out.text("\"\n");
  }
  for (int tag : volume_physical) {
    out.text("3 ").integer(tag);
    if (volumes.plain) out.text(" \"domain\"\n");
    else out.text(" \"region_").integer(tag).text("\"\n");
  }
  out.text("$EndPhysicalNames\n");
  const auto box = bounding_box(mesh);
  auto put_box = [&] {
    for (const double x : box) out.ch(' ').real(x);
  };
  out.text("$Entities\n0 0 ").integer(surfaces.markers.size()).ch(' ');
  out.integer(volumes.labels.size()).ch('\n');
  for (std::size_t e = 0; e < surfaces.markers.size(); ++e) {
    const int m = surfaces.markers[e];
    out.integer(e + 1LL);
    put_box();
    if (m > 0) out.text(" 1 ").integer(m).text(" 0\n");  // its physical tag, no bounding curves
    else out.text(" 0 0\n");
  }
  for (std::size_t e = 0; e < volumes.labels.size(); ++e) {
    const int label = volumes.labels[e];
    out.integer(e + 1LL);
    put_box();
    if (volumes.plain) out.text(" 1 2 ");
    else if (label > 0) out.text(" 1 ").integer(label).ch(' ');
    else out.text(" 0 ");
    out.integer(volumes.surfaces[e].size());  // bounded by its surfaces
    for (int tag : volumes.surfaces[e]) out.ch(' ').integer(tag);
    out.ch('\n');
  }
  out.text("$EndEntities\n");
}

void write_gmsh_body(const TetMesh& mesh, AtomicWriter& out) {
  const GmshSurfaces surfaces = gmsh_surfaces(mesh);
  const GmshVolumes volumes = gmsh_volumes(mesh, surfaces);
  write_gmsh_header(mesh, surfaces, volumes, out);
  const long long n = mesh.points.size();
  out.text("$Nodes\n").integer(n ? 1 : 0).ch(' ').integer(n).ch(' ');
  out.integer(n ? 1 : 0).ch(' ').integer(n).ch('\n');
  if (n) {
    out.text("3 1 0 ").integer(n).ch('\n');
    for (long long i = 1; i <= n; ++i) out.integer(i).ch('\n');
    for (const Point3& p : mesh.points)
      out.real(p[0]).ch(' ').real(p[1]).ch(' ').real(p[2]).ch('\n');
  }
  out.text("$EndNodes\n");

  const long long triangles = mesh.boundary.size(), tets = mesh.tets.size();
  const bool second = is_second_order(mesh);
  long long tet_blocks = 0;
  for (const std::vector<int>& block : volumes.tets) tet_blocks += !block.empty();
  const long long blocks = (long long)surfaces.markers.size() + tet_blocks;
  out.text("$Elements\n").integer(blocks).ch(' ').integer(triangles + tets).ch(' ');
  out.integer(triangles + tets ? 1 : 0).ch(' ').integer(triangles + tets).ch('\n');
  long long tag = 0;
  for (std::size_t e = 0; e < surfaces.markers.size(); ++e) {
    out.text("2 ").integer(e + 1LL).text(second ? " 9 " : " 2 ");  // 6- or 3-node triangles
    out.integer(surfaces.triangles[e].size()).ch('\n');
    for (int i : surfaces.triangles[e]) {
      out.integer(++tag).ch(' ');
      put_cell_one_based(out, elements::triangle_nodes(mesh, i));
      out.ch('\n');
    }
  }
  for (std::size_t e = 0; e < volumes.tets.size(); ++e) {
    if (volumes.tets[e].empty()) continue;
    out.text("3 ").integer(e + 1LL).text(second ? " 11 " : " 4 ");  // 10- or 4-node tets
    out.integer(volumes.tets[e].size()).ch('\n');
    for (int t : volumes.tets[e]) {
      out.integer(++tag).ch(' ');
      put_cell_one_based(out, elements::tet_nodes(mesh, t, elements::kGmshTetEdges));
      out.ch('\n');
    }
  }
  out.text("$EndElements\n");
}

struct TetQuality {
  double sigma_min, rho, eta, min_dihedral;  // σ_min, ρ, η, degrees
};

// A metric that overflows (huge coordinates) is written as 0, the worst
// value: VTK's ASCII reader cannot read "nan".
double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

TetQuality tet_quality(const TetMesh& mesh, const Tet& t) {
  auto point = [&](int v) {
    const Point3& p = mesh.points[v];
    return Point(p[0], p[1], p[2]);
  };
  const Point a = point(t[0]), b = point(t[1]), c = point(t[2]), d = point(t[3]);
  const auto dihedrals = quality::dihedral_angles_deg(a, b, c, d);
  return {finite_or_zero(quality::sigma_min(a, b, c, d)),
          finite_or_zero(quality::radius_ratio(a, b, c, d)),
          finite_or_zero(quality::mean_ratio(a, b, c, d)),
          finite_or_zero(*std::min_element(dihedrals.begin(), dihedrals.end()))};
}

void open_array(AtomicWriter& out, const char* type, const char* name) {
  out.text("        <DataArray type=\"").text(type).text("\" Name=\"").text(name);
  out.text("\" format=\"ascii\">\n");
}
void close_array(AtomicWriter& out) { out.text("        </DataArray>\n"); }

void write_vtu_cells(const TetMesh& mesh, AtomicWriter& out) {
  out.text("      <Cells>\n");
  const bool second = is_second_order(mesh);
  open_array(out, "Int64", "connectivity");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    put_cell(out, elements::tet_nodes(mesh, t, elements::kVtkTetEdges));
    out.ch('\n');
  }
  close_array(out);
  open_array(out, "Int64", "offsets");
  for (std::size_t i = 1; i <= mesh.tets.size(); ++i) out.integer((second ? 10 : 4) * i).ch('\n');
  close_array(out);
  open_array(out, "UInt8", "types");
  // VTK_QUADRATIC_TETRA or VTK_TETRA
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) out.text(second ? "24\n" : "10\n");
  close_array(out);
  out.text("      </Cells>\n");
}

void write_vtu_cell_data(const TetMesh& mesh, AtomicWriter& out) {
  std::vector<TetQuality> quality;
  quality.reserve(mesh.tets.size());
  for (const Tet& t : mesh.tets) quality.push_back(tet_quality(mesh, t));
  out.text("      <CellData Scalars=\"sigma_min\">\n");
  const std::pair<const char*, double TetQuality::*> arrays[] = {
      {"sigma_min", &TetQuality::sigma_min},
      {"rho", &TetQuality::rho},
      {"eta", &TetQuality::eta},
      {"min_dihedral", &TetQuality::min_dihedral}};
  for (const auto& [name, field] : arrays) {
    open_array(out, "Float64", name);
    for (const TetQuality& q : quality) out.shortest(q.*field).ch('\n');
    close_array(out);
  }
  open_array(out, "Int32", "stage");
  for (std::size_t i = 0; i < mesh.tets.size(); ++i)
    out.integer(mesh.tet_stage.empty() ? 0 : mesh.tet_stage[i]).ch('\n');
  close_array(out);
  if (!mesh.tet_regions.empty()) {
    open_array(out, "Int32", "region");
    for (int r : mesh.tet_regions) out.integer(r).ch('\n');
    close_array(out);
  }
  out.text("      </CellData>\n");
}

void write_vtu_body(const TetMesh& mesh, AtomicWriter& out) {
  out.text("<?xml version=\"1.0\"?>\n");
  out.text("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n");
  out.text("  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"").integer(mesh.points.size());
  out.text("\" NumberOfCells=\"").integer(mesh.tets.size()).text("\">\n");
  out.text("      <Points>\n");
  out.text("        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const Point3& p : mesh.points)
    out.real(p[0]).ch(' ').real(p[1]).ch(' ').real(p[2]).ch('\n');
  close_array(out);
  out.text("      </Points>\n");
  write_vtu_cells(mesh, out);
  write_vtu_cell_data(mesh, out);
  out.text("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
}

// VTK legacy 4.2: the tets (VTK_TETRA) and then the boundary triangles
// (VTK_TRIANGLE), 0-based; cell data only for a mesh with boundary markers
// or regions: "boundary_marker", 0 on the tets, and "region", 0 on the
// triangles (.vtu has the quality arrays).
void write_vtk_body(const TetMesh& mesh, AtomicWriter& out) {
  out.text("# vtk DataFile Version 4.2\ntetfront\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ")
      .integer(mesh.points.size()).text(" double\n");
  for (const Point3& p : mesh.points) out.real(p[0]).ch(' ').real(p[1]).ch(' ').real(p[2]).ch('\n');
  const bool second = is_second_order(mesh);
  const std::size_t cells = mesh.tets.size() + mesh.boundary.size();
  const std::size_t tet_nodes = second ? 10 : 4, triangle_nodes = second ? 6 : 3;
  out.text("CELLS ").integer(cells).ch(' ')
      .integer((tet_nodes + 1) * mesh.tets.size() + (triangle_nodes + 1) * mesh.boundary.size())
      .ch('\n');
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    out.integer(tet_nodes).ch(' ');
    put_cell(out, elements::tet_nodes(mesh, t, elements::kVtkTetEdges));
    out.ch('\n');
  }
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    out.integer(triangle_nodes).ch(' ');
    put_cell(out, elements::triangle_nodes(mesh, i));
    out.ch('\n');
  }
  out.text("CELL_TYPES ").integer(cells).ch('\n');
  // VTK_QUADRATIC_TETRA and VTK_QUADRATIC_TRIANGLE, or VTK_TETRA and VTK_TRIANGLE
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) out.text(second ? "24\n" : "10\n");
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) out.text(second ? "22\n" : "5\n");
  if (mesh.boundary_markers.empty() && mesh.tet_regions.empty()) return;
  out.text("CELL_DATA ").integer(cells).ch('\n');
  if (!mesh.boundary_markers.empty()) {
    out.text("SCALARS boundary_marker int 1\nLOOKUP_TABLE default\n");
    for (std::size_t i = 0; i < mesh.tets.size(); ++i) out.text("0\n");
    for (int m : mesh.boundary_markers) out.integer(m).ch('\n');
  }
  if (!mesh.tet_regions.empty()) {
    out.text("SCALARS region int 1\nLOOKUP_TABLE default\n");
    for (int r : mesh.tet_regions) out.integer(r).ch('\n');
    for (std::size_t i = 0; i < mesh.boundary.size(); ++i) out.text("0\n");
  }
}

// TetGen's files, numbered from 1 (its default without -z): .node "i x y z",
// .ele "i a b c d" (positively oriented, as TetGen's own; with regions "i a b
// c d r", one attribute, as TetGen -A writes), .face "i a b c m"
// (m the boundary marker, 1 when the mesh has none; the input triangles as
// given, outward, where TetGen writes its own faces inward).
void write_tetgen_node(const TetMesh& mesh, AtomicWriter& out) {
  out.integer(mesh.points.size()).text(" 3 0 0\n");
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Point3& p = mesh.points[i];
    out.integer(i + 1LL).ch(' ').real(p[0]).ch(' ').real(p[1]).ch(' ').real(p[2]).ch('\n');
  }
}
void write_tetgen_ele(const TetMesh& mesh, AtomicWriter& out) {
  const bool regions = !mesh.tet_regions.empty();
  out.integer(mesh.tets.size()).text(is_second_order(mesh) ? " 10 " : " 4 ");
  out.text(regions ? "1\n" : "0\n");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    out.integer(t + 1LL).ch(' ');
    put_cell_one_based(out, elements::tet_nodes(mesh, t, elements::kTetgenTetEdges));
    if (regions) out.ch(' ').integer(mesh.tet_regions[t]);
    out.ch('\n');
  }
}
// A second-order mesh's faces have their edge nodes too, as TetGen -o2 writes.
void write_tetgen_face(const TetMesh& mesh, AtomicWriter& out) {
  out.integer(mesh.boundary.size()).text(" 1\n");
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    out.integer(i + 1LL).ch(' ');
    put_cell_one_based(out, elements::triangle_nodes(mesh, i));
    out.ch(' ').integer(marker_of(mesh, i)).ch('\n');
  }
}

template <class Body>
void write_atomically(const TetMesh& mesh, const std::string& path, Body body) {
  check_writable(mesh, path);
  AtomicWriter out(path);
  body(mesh, out);
  out.commit();
}

// ---------------------------------------------------------------- reading

// The token as it may appear in a one-line message: printable, short.
std::string printable(std::string_view token) {
  std::string out;
  for (const char c : token.substr(0, 32))
    out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (token.size() > 32) out += "...";
  return out;
}

// Whitespace-separated tokens with line numbers for the messages. With a
// comment character, the rest of a line from it is skipped.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& name, char comment = '\0', int line = 1)
      : text_(text), name_(name), comment_(comment), line_(line), token_line_(line) {}

  // Skips blanks and comments; true when nothing is left.
  bool at_end() {
    skip_blanks();
    return pos_ == text_.size();
  }

  std::string_view token(const char* expected) {
    // At the end, the message names the line of the last token read.
    if (at_end()) fail(std::string("unexpected end of file, expected ") + expected);
    token_line_ = line_;
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !is_blank(text_[pos_]) && !is_comment(text_[pos_])) ++pos_;
    return text_.substr(begin, pos_ - begin);
  }

  // A finite number; a leading '+' is allowed.
  double real(const char* what) {
    const std::string_view t = token(what);
    const std::string_view digits = !t.empty() && t[0] == '+' ? t.substr(1) : t;
    double value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value))
      fail(std::string("expected ") + what + " (a finite number), found '" + printable(t) + "'");
    return value;
  }

  std::int64_t integer(const char* what, std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t hi = std::numeric_limits<std::int64_t>::max()) {
    const std::string_view t = token(what);
    const std::string_view digits = !t.empty() && t[0] == '+' ? t.substr(1) : t;
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size())
      fail(std::string("expected ") + what + " (an integer), found '" + printable(t) + "'");
    if (value < lo || value > hi)
      fail(std::string(what) + " " + std::to_string(value) + " is out of range [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return value;
  }

  std::size_t count(const char* what) {
    return static_cast<std::size_t>(integer(what, 0, INT_MAX));
  }

  void expect(std::string_view keyword) {
    const std::string expected(keyword);
    const std::string_view t = token(expected.c_str());
    if (t != keyword) fail("expected " + expected + ", found '" + printable(t) + "'");
  }

  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

  // Moves to `pos`, counting the lines passed (for scanners that search).
  void advance_to(std::size_t pos) {
    pos = std::min(pos, text_.size());
    line_ += static_cast<int>(std::count(text_.begin() + pos_, text_.begin() + pos, '\n'));
    pos_ = pos;
    token_line_ = line_;
  }

  std::size_t pos() const { return pos_; }
  std::string_view text() const { return text_; }
  int line() const { return line_; }
  int token_line() const { return token_line_; }
  const std::string& name() const { return name_; }
  std::size_t remaining() const { return text_.size() - pos_; }

  [[noreturn]] void fail(const std::string& message) const { fail_at(token_line_, message); }
  [[noreturn]] void fail_at(int line, const std::string& message) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": error: " + message);
  }

 private:
  bool is_comment(char c) const { return comment_ != '\0' && c == comment_; }
  static bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  void skip_blanks() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (is_blank(c)) {
        ++pos_;
      } else if (is_comment(c)) {
        skip_line();
      } else {
        break;
      }
    }
  }

  std::string_view text_;
  const std::string& name_;
  char comment_;
  std::size_t pos_ = 0;
  int line_, token_line_;
};

// A claimed count is not trusted for memory: every item takes at least two
// bytes of text, which bounds what is worth reserving.
template <class Vector>
void reserve_capped(Vector& v, std::size_t claimed, const Cursor& in) {
  v.reserve(std::min(claimed, in.remaining() / 2 + 1));
}


// Outward faces of a positively oriented tet (a, b, c, d), opposite each vertex.
constexpr int kOutwardFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// The faces used by exactly one tet, in tet order.
std::vector<Triangle> boundary_of(const std::vector<Tet>& tets) {
  struct Face {
    std::array<int, 3> key;  // sorted vertices
    std::size_t slot;        // 4 * tet + face
  };
  std::vector<Face> faces;
  faces.reserve(4 * tets.size());
  for (std::size_t i = 0; i < tets.size(); ++i)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key = {tets[i][kOutwardFaces[f][0]], tets[i][kOutwardFaces[f][1]],
                                tets[i][kOutwardFaces[f][2]]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, 4 * i + f});
    }
  std::sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.key < y.key; });
  std::vector<std::size_t> single;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j == i + 1) single.push_back(faces[i].slot);
    i = j;
  }
  std::sort(single.begin(), single.end());
  std::vector<Triangle> boundary;
  boundary.reserve(single.size());
  for (const std::size_t slot : single) {
    const Tet& t = tets[slot / 4];
    const int* f = kOutwardFaces[slot % 4];
    boundary.push_back({t[f[0]], t[f[1]], t[f[2]]});
  }
  return boundary;
}

}  // namespace

void complete_boundary(TetMesh& mesh, const std::string& name) {
  if (mesh.boundary.empty()) mesh.boundary = boundary_of(mesh.tets);
  // Label 1 on every tet is TetMesh::tet_regions' empty (so a plain mesh
  // is written back plain); any other label is kept as given, one on every
  // tet too: a Medit file's reference 5 is written back as 5.
  const std::vector<int>& r = mesh.tet_regions;
  if (r.size() != mesh.tets.size() ||
      std::all_of(r.begin(), r.end(), [](int label) { return label == 1; }))
    mesh.tet_regions.clear();
  const std::string wrong = elements::finish_second_order(mesh);
  if (!wrong.empty()) throw InputError(name + ": error: " + wrong);
}

namespace {

// The largest vertex index met so far and its line: elements may come before
// the vertices, so the range is checked at the end.
struct IndexBound {
  std::int64_t max = -1;
  int line = 0;
  void note(std::int64_t index, int at_line) {
    if (index > max) {
      max = index;
      line = at_line;
    }
  }
  void check(const Cursor& in, std::size_t vertex_count, std::int64_t base) const {
    if (max - base >= static_cast<std::int64_t>(vertex_count))
      in.fail_at(line, "vertex index " + std::to_string(max) + " out of range (" +
                           std::to_string(vertex_count) + " vertices)");
  }
};

// ----- Medit

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Sections read past: integers (or numbers) per entry.
int medit_skipped_entry_size(const std::string& keyword) {
  static constexpr std::pair<const char*, int> kSkipped[] = {
      {"edges", 3},          {"corners", 1},           {"ridges", 1},
      {"requiredvertices", 1}, {"requirededges", 1},   {"requiredtriangles", 1},
      {"requiredtetrahedra", 1}, {"normals", 3},       {"normalatvertices", 2},
      {"tangents", 3},       {"tangentatvertices", 2}, {"tangentatedges", 3},
      {"quadrilaterals", 5}};
  for (const auto& [name, size] : kSkipped)
    if (keyword == name) return size;
  return -1;
}

// The cells of a section and, when `refs`, their references.
template <std::size_t N>
void read_medit_cells(Cursor& in, std::vector<std::array<int, N>>& cells, IndexBound& bound,
                      std::vector<int>* refs = nullptr) {
  const std::size_t count = in.count("an element count");
  reserve_capped(cells, count, in);
  for (std::size_t i = 0; i < count; ++i) {
    std::array<int, N> cell;
    for (std::size_t k = 0; k < N; ++k) {
      const std::int64_t v = in.integer("a vertex index", 1, INT_MAX);
      bound.note(v, in.token_line());
      cell[k] = static_cast<int>(v - 1);
    }
    const std::int64_t ref = in.integer("a reference", INT_MIN, INT_MAX);
    if (refs) refs->push_back(static_cast<int>(ref));
    cells.push_back(cell);
  }
}

void read_medit_vertices(Cursor& in, std::vector<Point3>& points) {
  const std::size_t count = in.count("a vertex count");
  reserve_capped(points, count, in);
  for (std::size_t i = 0; i < count; ++i) {
    const double x = in.real("a coordinate");
    const double y = in.real("a coordinate");
    const double z = in.real("a coordinate");
    in.integer("a reference");
    points.push_back({x, y, z});
  }
}

void skip_medit_section(Cursor& in, int entry_size) {
  const std::size_t count = in.count("an entry count");
  for (std::size_t i = 0; i < count * static_cast<std::size_t>(entry_size); ++i)
    in.token("an entry");
}

// ----- Gmsh

// Node tags to vertex indices: the identity 1..N when the tags are that
// (as almost always), else a sorted table.
class NodeTags {
 public:
  // `fail` reports a duplicate tag (it must not return).
  template <class Fail>
  NodeTags(const std::vector<std::int64_t>& tags, Fail fail) {
    for (std::size_t i = 0; i < tags.size() && identity_; ++i)
      identity_ = tags[i] == static_cast<std::int64_t>(i) + 1;
    count_ = tags.size();
    if (identity_) return;
    sorted_.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i) sorted_.emplace_back(tags[i], static_cast<int>(i));
    std::sort(sorted_.begin(), sorted_.end());
    for (std::size_t i = 1; i < sorted_.size(); ++i)
      if (sorted_[i].first == sorted_[i - 1].first)
        fail("duplicate node tag " + std::to_string(sorted_[i].first));
  }
  // -1 for an unknown tag.
  int index_of(std::int64_t tag) const {
    if (identity_) return tag >= 1 && tag <= static_cast<std::int64_t>(count_) ? int(tag - 1) : -1;
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(),
                                     std::make_pair(tag, std::numeric_limits<int>::min()));
    return it != sorted_.end() && it->first == tag ? it->second : -1;
  }

 private:
  bool identity_ = true;
  std::size_t count_ = 0;
  std::vector<std::pair<std::int64_t, int>> sorted_;
};

enum class GmshVersion { v2, v41 };

struct GmshNodes {
  std::vector<std::int64_t> tags;
  std::vector<Point3> points;
};

void read_gmsh_point(Cursor& in, GmshNodes& nodes, int extra_values) {
  const double x = in.real("a coordinate");
  const double y = in.real("a coordinate");
  const double z = in.real("a coordinate");
  for (int k = 0; k < extra_values; ++k) in.real("a parametric coordinate");
  nodes.points.push_back({x, y, z});
}

GmshNodes read_gmsh_nodes(Cursor& in, GmshVersion version) {
  GmshNodes nodes;
  if (version == GmshVersion::v2) {
    const std::size_t count = in.count("a node count");
    reserve_capped(nodes.tags, count, in);
    reserve_capped(nodes.points, count, in);
    for (std::size_t i = 0; i < count; ++i) {
      nodes.tags.push_back(in.integer("a node tag", 1));
      read_gmsh_point(in, nodes, 0);
    }
    return nodes;
  }
  const std::size_t blocks = in.count("an entity block count");
  const std::size_t total = in.count("a node count");
  in.integer("a minimum node tag");
  in.integer("a maximum node tag");
  reserve_capped(nodes.tags, total, in);
  reserve_capped(nodes.points, total, in);
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto dim = static_cast<int>(in.integer("an entity dimension", 0, 3));
    in.integer("an entity tag");
    const bool parametric = in.integer("a parametric flag", 0, 1) == 1;
    const std::size_t count = in.count("a node count");
    for (std::size_t i = 0; i < count; ++i) nodes.tags.push_back(in.integer("a node tag", 1));
    for (std::size_t i = 0; i < count; ++i) read_gmsh_point(in, nodes, parametric ? dim : 0);
  }
  if (nodes.tags.size() != total)
    in.fail("$Nodes declares " + std::to_string(total) + " nodes but has " +
            std::to_string(nodes.tags.size()));
  return nodes;
}

template <std::size_t N>
std::array<int, N> read_gmsh_cell(Cursor& in, const NodeTags& tags) {
  std::array<int, N> cell;
  for (std::size_t k = 0; k < N; ++k) {
    const std::int64_t tag = in.integer("a node tag");
    cell[k] = tags.index_of(tag);
    if (cell[k] < 0) in.fail("unknown node tag " + std::to_string(tag));
  }
  return cell;
}

// Adds a tet (Gmsh type 4 or 11) or triangle (2 or 9, with `marker`) whose
// node indices `v` are in Gmsh's order; or returns why not (it mixes orders).
const char* add_gmsh_cell(TetMesh& mesh, std::int64_t type, const int* v, int marker) {
  if (type == 4 || type == 11) {
    const char* mixed = elements::mixed_tet_order(mesh, type == 11);
    if (mixed) return mixed;
    mesh.tets.push_back({v[0], v[1], v[2], v[3]});
    mesh.tet_regions.push_back(marker);
    if (type == 4) return nullptr;
    std::array<int, 6> edges{};
    for (int k = 0; k < 6; ++k) edges[elements::kGmshTetEdges[k]] = v[4 + k];
    mesh.tet_edge_nodes.push_back(edges);
  } else {
    const char* mixed = elements::mixed_triangle_order(mesh, type == 9);
    if (mixed) return mixed;
    mesh.boundary.push_back({v[0], v[1], v[2]});
    mesh.boundary_markers.push_back(marker);
    if (type == 9) mesh.boundary_edge_nodes.push_back({v[3], v[4], v[5]});
  }
  return nullptr;
}

// Points and lines (linear or curved) carry nothing a tet mesh needs.
bool is_gmsh_point_or_line(std::int64_t type) {
  return type == 15 || type == 1 || type == 8 || type == 26 || type == 27 || type == 28;
}

// Reads one element of `type` after its tag: a tet, a triangle (with
// `marker`), or a point or line that is skipped (the rest of its line).
void read_gmsh_element(Cursor& in, std::int64_t type, bool skippable, const NodeTags& tags,
                       int marker, TetMesh& mesh) {
  if (type == 4) {
    if (const char* mixed = elements::mixed_tet_order(mesh, false)) in.fail(mixed);
    mesh.tets.push_back(read_gmsh_cell<4>(in, tags));
    mesh.tet_regions.push_back(marker);
  } else if (type == 11) {
    if (const char* mixed = add_gmsh_cell(mesh, type, read_gmsh_cell<10>(in, tags).data(), marker))
      in.fail(mixed);
  } else if (type == 2) {
    if (const char* mixed = elements::mixed_triangle_order(mesh, false)) in.fail(mixed);
    mesh.boundary.push_back(read_gmsh_cell<3>(in, tags));
    mesh.boundary_markers.push_back(marker);
  } else if (type == 9) {
    if (const char* mixed = add_gmsh_cell(mesh, type, read_gmsh_cell<6>(in, tags).data(), marker))
      in.fail(mixed);
  } else if (skippable) {
    in.skip_line();
  } else {
    in.fail("element type " + std::to_string(type) +
            " is not supported (tets and triangles, linear or 10- and 6-node, points and lines are)");
  }
}

// 4.1 surface and volume entities, by (dimension, tag), to their first
// physical tags, from $Entities.
using GmshPhysicals = std::map<std::pair<int, std::int64_t>, std::int64_t>;

// Skips a 4.1 $Entities entry's box (or point) and reads its physical tags
// (the first kept) and, unless a point, its bounding entities.
std::optional<std::int64_t> read_gmsh_entity(Cursor& in, bool point) {
  for (int k = 0; k < (point ? 3 : 6); ++k) in.real("an entity coordinate");
  std::optional<std::int64_t> first;
  const std::size_t physicals = in.count("a physical tag count");
  for (std::size_t k = 0; k < physicals; ++k) {
    const std::int64_t tag = in.integer("a physical tag", INT_MIN, INT_MAX);
    if (!first) first = tag;
  }
  if (!point) {
    const std::size_t bounding = in.count("a bounding entity count");
    for (std::size_t k = 0; k < bounding; ++k) in.integer("a bounding entity tag");
  }
  return first;
}

GmshPhysicals read_gmsh_entities(Cursor& in) {
  std::size_t counts[4];
  for (std::size_t& c : counts) c = in.count("an entity count");
  GmshPhysicals surfaces;
  for (int dim = 0; dim < 4; ++dim)
    for (std::size_t i = 0; i < counts[dim]; ++i) {
      const std::int64_t tag = in.integer("an entity tag", INT_MIN, INT_MAX);
      const std::optional<std::int64_t> physical = read_gmsh_entity(in, dim == 0);
      if (dim >= 2 && physical) surfaces[{dim, tag}] = *physical;
    }
  return surfaces;
}

// A triangle's marker in 2.2: its physical tag (the first), else, where
// that is 0 or absent, its elementary tag (the second); 1 with no tags.
int gmsh_v2_marker(const std::int64_t* element_tags, std::size_t count) {
  if (count >= 1 && element_tags[0] != 0) return int(element_tags[0]);
  if (count >= 2) return int(element_tags[1]);
  return 1;
}

// The marker of a 4.1 surface entity, or the region of a volume entity: its
// first physical tag ($Entities), else its own tag.
int gmsh_v41_marker(const GmshPhysicals& physicals, int dim, std::int64_t entity) {
  const auto it = physicals.find({dim, entity});
  return int(it != physicals.end() ? it->second : entity);
}

void read_gmsh_elements(Cursor& in, GmshVersion version, const NodeTags& tags,
                        const GmshPhysicals& physicals, TetMesh& mesh) {
  if (version == GmshVersion::v2) {
    const std::size_t count = in.count("an element count");
    reserve_capped(mesh.tets, count, in);
    for (std::size_t i = 0; i < count; ++i) {
      in.integer("an element tag");
      const std::int64_t type = in.integer("an element type");
      const std::size_t tag_count = in.count("a tag count");
      std::int64_t first_tags[2] = {0, 0};  // physical, elementary: ints in Gmsh
      for (std::size_t k = 0; k < tag_count; ++k) {
        if (k < 2) first_tags[k] = in.integer("an element tag value", INT_MIN, INT_MAX);
        else in.integer("an element tag value");
      }
      read_gmsh_element(in, type, is_gmsh_point_or_line(type), tags,
                        gmsh_v2_marker(first_tags, std::min<std::size_t>(tag_count, 2)), mesh);
    }
    return;
  }
  const std::size_t blocks = in.count("an entity block count");
  const std::size_t total = in.count("an element count");
  in.integer("a minimum element tag");
  in.integer("a maximum element tag");
  reserve_capped(mesh.tets, total, in);
  std::size_t seen = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::int64_t dim = in.integer("an entity dimension", 0, 3);
    const std::int64_t entity = in.integer("an entity tag", INT_MIN, INT_MAX);
    const std::int64_t type = in.integer("an element type");
    const std::size_t count = in.count("an element count");
    const bool skippable = dim <= 1 || is_gmsh_point_or_line(type);
    const int marker = gmsh_v41_marker(physicals, int(dim), entity);
    for (std::size_t i = 0; i < count; ++i) {
      in.integer("an element tag");
      read_gmsh_element(in, type, skippable, tags, marker, mesh);
    }
    seen += count;
  }
  if (seen != total)
    in.fail("$Elements declares " + std::to_string(total) + " elements but has " +
            std::to_string(seen));
}

struct GmshFormat {
  GmshVersion version;
  bool binary = false;
  int data_size = 8;           // bytes of a size_t field (4.1 binary)
  bool swap_bytes = false;     // binary written with the other byte order
};

GmshFormat read_gmsh_format(Cursor& in) {
  in.expect("$MeshFormat");
  const std::string_view version = in.token("a format version");
  GmshFormat result;
  if (version == "4.1") {
    result.version = GmshVersion::v41;
  } else if (version == "2" || version == "2.0" || version == "2.1" || version == "2.2" ||
             version == "2.000000") {  // Netgen's Gmsh2 export writes 2.000000
    result.version = GmshVersion::v2;
  } else {
    in.fail("unsupported .msh version '" + printable(version) + "' (4.1 and 2.2 are read)");
  }
  result.binary = in.integer("a file type", 0, 1) == 1;
  result.data_size = static_cast<int>(in.integer("a data size"));
  if (result.binary) {
    if (result.data_size != 4 && result.data_size != 8)
      in.fail("binary data size " + std::to_string(result.data_size) + " is not supported (4 or 8)");
    // After the line, the integer 1 in the writer's byte order.
    std::size_t at = in.pos();
    if (at < in.text().size() && in.text()[at] == '\r') ++at;
    if (at >= in.text().size() || in.text()[at] != '\n' || in.text().size() - at - 1 < 4)
      in.fail("binary .msh header truncated");
    unsigned char one[4];
    std::memcpy(one, in.text().data() + at + 1, 4);
    if (one[0] == 1 && one[1] == 0 && one[2] == 0 && one[3] == 0) result.swap_bytes = false;
    else if (one[0] == 0 && one[1] == 0 && one[2] == 0 && one[3] == 1) result.swap_bytes = true;
    else in.fail("binary .msh header has no integer 1 after the format line");
    in.advance_to(at + 5);
  }
  in.expect("$EndMeshFormat");
  return result;
}

void skip_gmsh_section(Cursor& in, std::string_view section) {
  const std::string end = "$End" + std::string(section.substr(1));
  const int start = in.token_line();
  while (!in.at_end())
    if (in.token("a section end") == end) return;
  in.fail_at(start, "section " + printable(section) + " has no " + printable(end));
}

// ----- Gmsh binary

// Binary .msh data after the header: raw values in the writer's byte order,
// between ASCII section names (and, in 2.2, ASCII counts). Messages name the
// byte offset.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view bytes, std::size_t pos, const std::string& name, bool swap)
      : bytes_(bytes), name_(name), pos_(pos), swap_(swap) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(name_ + ":byte " + std::to_string(pos_) + ": error: " + message);
  }

  template <class T>
  T get(const char* what) {
    if (remaining() < sizeof(T)) fail(std::string("unexpected end of file in ") + what);
    char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + pos_, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  // A size_t field of 4.1, of `size` bytes, as at most INT_MAX.
  std::size_t size_field(int size, const char* what) {
    const std::uint64_t v = size == 8 ? get<std::uint64_t>(what) : get<std::uint32_t>(what);
    if (v > static_cast<std::uint64_t>(INT_MAX)) fail(std::string(what) + " " + std::to_string(v) + " is too large");
    return static_cast<std::size_t>(v);
  }

  // The next blank-separated ASCII word (a section name or a 2.2 count).
  std::string_view word(const char* what) {
    skip_blanks();
    if (pos_ == bytes_.size()) fail(std::string("unexpected end of file, expected ") + what);
    const std::size_t begin = pos_;
    while (pos_ < bytes_.size() && !is_blank(bytes_[pos_])) ++pos_;
    return bytes_.substr(begin, pos_ - begin);
  }

  std::size_t ascii_count(const char* what) {
    const std::string_view w = word(what);
    std::size_t n = 0;
    const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), n);
    if (error != std::errc() || end != w.data() + w.size() || n > std::size_t(INT_MAX))
      fail(std::string("expected ") + what + ", found '" + printable(w) + "'");
    end_line();
    return n;
  }

  // The one newline that ends a section name's or a count's line: binary
  // data follows, and may begin with bytes that look blank.
  void end_line() {
    if (pos_ < bytes_.size() && bytes_[pos_] == '\r') ++pos_;
    if (pos_ < bytes_.size() && bytes_[pos_] == '\n') ++pos_;
  }

  void expect(std::string_view keyword) {
    const std::string expected(keyword);
    if (word(expected.c_str()) != keyword) fail("expected " + expected);
  }

  // Moves past the next `marker`, for sections that are not read.
  void skip_past(std::string_view marker) {
    const std::size_t at = bytes_.find(marker, pos_);
    if (at == std::string_view::npos) fail("no " + std::string(marker));
    pos_ = at + marker.size();
  }

  bool at_end() {
    skip_blanks();
    return pos_ == bytes_.size();
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  // Fails unless `count` items of `bytes_each` bytes can still follow.
  void require(std::size_t count, std::size_t bytes_each, const char* what) const {
    if (bytes_each > 0 && count > remaining() / bytes_each)
      fail(std::string(what) + " truncated (" + std::to_string(count) + " declared)");
  }

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_blanks() {
    while (pos_ < bytes_.size() && is_blank(bytes_[pos_])) ++pos_;
  }

  std::string_view bytes_;
  const std::string& name_;
  std::size_t pos_;
  bool swap_;
};

// Nodes of the linear and curved points and lines (skipped), triangles and
// tets; -1 for any other element type.
int gmsh_nodes_per_element(std::int64_t type) {
  switch (type) {
    case 15: return 1;
    case 1: return 2;
    case 8: return 3;
    case 26: return 4;
    case 27: return 5;
    case 28: return 6;
    case 2: return 3;
    case 4: return 4;
    case 9: return 6;
    case 11: return 10;
    default: return -1;
  }
}

int checked_nodes_per_element(BinaryCursor& in, std::int64_t type) {
  const int nodes = gmsh_nodes_per_element(type);
  if (nodes < 0)
    in.fail("element type " + std::to_string(type) +
            " is not supported (tets and triangles, linear or 10- and 6-node, points and lines are)");
  return nodes;
}

// One element's node tags, kept when it is a tet or a triangle (with
// `marker`).
void add_gmsh_element(BinaryCursor& in, std::int64_t type, const std::int64_t* node_tags,
                      const NodeTags& tags, int marker, TetMesh& mesh) {
  if (type != 4 && type != 2 && type != 11 && type != 9) return;
  int v[10];
  for (int k = 0; k < gmsh_nodes_per_element(type); ++k) {
    v[k] = tags.index_of(node_tags[k]);
    if (v[k] < 0) in.fail("unknown node tag " + std::to_string(node_tags[k]));
  }
  if (const char* mixed = add_gmsh_cell(mesh, type, v, marker)) in.fail(mixed);
}

GmshNodes read_gmsh_binary_nodes(BinaryCursor& in, const GmshFormat& f) {
  GmshNodes nodes;
  if (f.version == GmshVersion::v2) {
    const std::size_t count = in.ascii_count("a node count");
    in.require(count, 4 + 24, "$Nodes");
    nodes.tags.reserve(count);
    nodes.points.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      nodes.tags.push_back(in.get<std::int32_t>("a node tag"));
      const double x = in.get<double>("a coordinate"), y = in.get<double>("a coordinate");
      nodes.points.push_back({x, y, in.get<double>("a coordinate")});
    }
    return nodes;
  }
  const std::size_t blocks = in.size_field(f.data_size, "an entity block count");
  const std::size_t total = in.size_field(f.data_size, "a node count");
  in.size_field(f.data_size, "a minimum node tag");
  in.size_field(f.data_size, "a maximum node tag");
  in.require(total, f.data_size + 24, "$Nodes");
  nodes.tags.reserve(total);
  nodes.points.reserve(total);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::int32_t dim = in.get<std::int32_t>("an entity dimension");
    in.get<std::int32_t>("an entity tag");
    const std::int32_t parametric = in.get<std::int32_t>("a parametric flag");
    if (dim < 0 || dim > 3 || parametric < 0 || parametric > 1) in.fail("bad node block header");
    const std::size_t count = in.size_field(f.data_size, "a node count");
    if (count > total - nodes.tags.size()) in.fail("node blocks hold more than the declared " + std::to_string(total));
    const std::size_t values = 3 + (parametric ? dim : 0);
    in.require(count, f.data_size + 8 * values, "a node block");
    for (std::size_t i = 0; i < count; ++i) nodes.tags.push_back(static_cast<std::int64_t>(in.size_field(f.data_size, "a node tag")));
    for (std::size_t i = 0; i < count; ++i) {
      const double x = in.get<double>("a coordinate"), y = in.get<double>("a coordinate");
      nodes.points.push_back({x, y, in.get<double>("a coordinate")});
      for (std::size_t k = 3; k < values; ++k) in.get<double>("a parametric coordinate");
    }
  }
  if (nodes.tags.size() != total)
    in.fail("$Nodes declares " + std::to_string(total) + " nodes but has " + std::to_string(nodes.tags.size()));
  return nodes;
}

// 2.2: blocks of elements of one type, each with its tags and nodes as int32.
void read_gmsh_binary_elements_v2(BinaryCursor& in, const NodeTags& tags, TetMesh& mesh) {
  const std::size_t count = in.ascii_count("an element count");
  for (std::size_t seen = 0; seen < count;) {
    const std::int32_t type = in.get<std::int32_t>("an element type");
    const std::int32_t follow = in.get<std::int32_t>("an element count");
    const std::int32_t tag_count = in.get<std::int32_t>("a tag count");
    const int nodes = checked_nodes_per_element(in, type);
    if (follow < 0 || static_cast<std::size_t>(follow) > count - seen || tag_count < 0)
      in.fail("bad element block header");
    const std::size_t ints = 1 + static_cast<std::size_t>(tag_count) + nodes;
    in.require(follow, 4 * ints, "an element block");
    for (std::int32_t i = 0; i < follow; ++i) {
      std::int64_t node_tags[10];
      std::int64_t element_tags[2] = {0, 0};
      for (std::size_t k = 0; k < ints; ++k) {
        const std::int32_t v = in.get<std::int32_t>("an element");
        if (k + nodes >= ints) node_tags[k + nodes - ints] = v;
        else if (k >= 1 && k <= 2) element_tags[k - 1] = v;
      }
      add_gmsh_element(in, type, node_tags, tags,
                       gmsh_v2_marker(element_tags, std::min<std::size_t>(tag_count, 2)), mesh);
    }
    seen += static_cast<std::size_t>(follow);
  }
}

// $Entities of a binary 4.1 file (as read_gmsh_entities): int tags,
// double coordinates, size_t counts.
GmshPhysicals read_gmsh_binary_entities(BinaryCursor& in, const GmshFormat& f) {
  std::size_t counts[4];
  for (std::size_t& c : counts) c = in.size_field(f.data_size, "an entity count");
  GmshPhysicals surfaces;
  for (int dim = 0; dim < 4; ++dim)
    for (std::size_t i = 0; i < counts[dim]; ++i) {
      const std::int32_t tag = in.get<std::int32_t>("an entity tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in.get<double>("an entity coordinate");
      const std::size_t physicals = in.size_field(f.data_size, "a physical tag count");
      in.require(physicals, 4, "physical tags");
      for (std::size_t k = 0; k < physicals; ++k) {
        const std::int32_t physical = in.get<std::int32_t>("a physical tag");
        if (dim >= 2 && k == 0) surfaces[{dim, tag}] = physical;
      }
      if (dim == 0) continue;
      const std::size_t bounding = in.size_field(f.data_size, "a bounding entity count");
      in.require(bounding, 4, "bounding entity tags");
      for (std::size_t k = 0; k < bounding; ++k) in.get<std::int32_t>("a bounding entity tag");
    }
  return surfaces;
}

void read_gmsh_binary_elements_v41(BinaryCursor& in, const GmshFormat& f, const NodeTags& tags,
                                   const GmshPhysicals& physicals, TetMesh& mesh) {
  const std::size_t blocks = in.size_field(f.data_size, "an entity block count");
  const std::size_t total = in.size_field(f.data_size, "an element count");
  in.size_field(f.data_size, "a minimum element tag");
  in.size_field(f.data_size, "a maximum element tag");
  std::size_t seen = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::int32_t dim = in.get<std::int32_t>("an entity dimension");
    const int marker = gmsh_v41_marker(physicals, dim, in.get<std::int32_t>("an entity tag"));
    const std::int32_t type = in.get<std::int32_t>("an element type");
    const int nodes = checked_nodes_per_element(in, type);
    const std::size_t count = in.size_field(f.data_size, "an element count");
    if (count > total - seen) in.fail("element blocks hold more than the declared " + std::to_string(total));
    in.require(count, f.data_size * (1 + nodes), "an element block");
    for (std::size_t i = 0; i < count; ++i) {
      in.size_field(f.data_size, "an element tag");
      std::int64_t node_tags[10];
      for (int k = 0; k < nodes; ++k) node_tags[k] = static_cast<std::int64_t>(in.size_field(f.data_size, "a node tag"));
      add_gmsh_element(in, type, node_tags, tags, marker, mesh);
    }
    seen += count;
  }
  if (seen != total)
    in.fail("$Elements declares " + std::to_string(total) + " elements but has " + std::to_string(seen));
}

// The sections after $EndMeshFormat, which ends at `pos`.
TetMesh parse_gmsh_binary(std::string_view bytes, std::size_t pos, const GmshFormat& f,
                          const std::string& name) {
  BinaryCursor in(bytes, pos, name, f.swap_bytes);
  TetMesh mesh;
  std::optional<NodeTags> tags;
  GmshPhysicals physicals;  // set by $Entities (4.1)
  bool have_elements = false;
  while (!in.at_end()) {
    const std::string_view section = in.word("a section");
    if (section.empty() || section[0] != '$') in.fail("expected a $Section, found '" + printable(section) + "'");
    in.end_line();
    if (section == "$Nodes") {
      if (tags) in.fail("a second $Nodes section");
      GmshNodes nodes = read_gmsh_binary_nodes(in, f);
      tags.emplace(nodes.tags, [&](const std::string& what) { in.fail(what); });
      mesh.points = std::move(nodes.points);
      in.expect("$EndNodes");
    } else if (section == "$Elements") {
      if (!tags) in.fail("$Elements before $Nodes");
      if (have_elements) in.fail("a second $Elements section");
      if (f.version == GmshVersion::v2) read_gmsh_binary_elements_v2(in, *tags, mesh);
      else read_gmsh_binary_elements_v41(in, f, *tags, physicals, mesh);
      in.expect("$EndElements");
      have_elements = true;
    } else if (section == "$Entities" && f.version == GmshVersion::v41) {
      if (have_elements) in.fail("$Entities after $Elements");
      physicals = read_gmsh_binary_entities(in, f);
      in.expect("$EndEntities");
    } else {
      in.skip_past("$End" + std::string(section.substr(1)));
    }
  }
  complete_boundary(mesh, name);
  return mesh;
}

// ----- VTU

struct XmlTag {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  bool closing = false, self_closing = false;
  int line = 0;

  const std::string* attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
};

// Scans the markup of a VTK XML file: tags and their attributes, skipping
// declarations and comments. Entities in attribute values are not decoded
// (VTK's names and numbers have none).
class XmlScanner {
 public:
  explicit XmlScanner(Cursor& in) : in_(in) {}

  // The next tag, or false at the end of the text.
  bool next(XmlTag& tag) {
    const std::string_view text = in_.text();
    for (;;) {
      const std::size_t open = text.find('<', in_.pos());
      if (open == std::string_view::npos) return false;
      in_.advance_to(open);
      if (skip_special("<?", "?>") || skip_special("<!--", "-->") || skip_special("<!", ">"))
        continue;
      return read_tag(tag);
    }
  }

 private:
  bool skip_special(std::string_view open, std::string_view close) {
    const std::string_view text = in_.text();
    if (text.substr(in_.pos(), open.size()) != open) return false;
    const std::size_t end = text.find(close, in_.pos() + open.size());
    if (end == std::string_view::npos) in_.fail_at(in_.line(), "unterminated " + std::string(open));
    in_.advance_to(end + close.size());
    return true;
  }

  static bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' ||
           c == '.';
  }

  bool read_tag(XmlTag& tag) {
    const std::string_view text = in_.text();
    const std::size_t end = text.find('>', in_.pos());
    if (end == std::string_view::npos) in_.fail_at(in_.line(), "unterminated tag");
    tag = XmlTag();
    tag.line = in_.line();
    std::size_t p = in_.pos() + 1;
    std::size_t stop = end;
    if (text[p] == '/') {
      tag.closing = true;
      ++p;
    }
    if (stop > p && text[stop - 1] == '/') {
      tag.self_closing = true;
      --stop;
    }
    const std::size_t name_begin = p;
    while (p < stop && is_name_char(text[p])) ++p;
    tag.name = std::string(text.substr(name_begin, p - name_begin));
    if (tag.name.empty()) in_.fail_at(tag.line, "malformed tag");
    read_attributes(text.substr(p, stop - p), tag);
    in_.advance_to(end + 1);
    return true;
  }

  void read_attributes(std::string_view s, XmlTag& tag) {
    std::size_t p = 0;
    auto skip_space = [&] {
      while (p < s.size() && std::isspace(static_cast<unsigned char>(s[p]))) ++p;
    };
    for (skip_space(); p < s.size(); skip_space()) {
      const std::size_t key_begin = p;
      while (p < s.size() && is_name_char(s[p])) ++p;
      const std::string_view key = s.substr(key_begin, p - key_begin);
      skip_space();
      if (key.empty() || p >= s.size() || s[p] != '=')
        in_.fail_at(tag.line, "malformed attribute in <" + tag.name + ">");
      ++p;
      skip_space();
      if (p >= s.size() || (s[p] != '"' && s[p] != '\''))
        in_.fail_at(tag.line, "unquoted attribute " + printable(key));
      const std::size_t close = s.find(s[p], p + 1);
      if (close == std::string_view::npos)
        in_.fail_at(tag.line, "unterminated attribute " + printable(key));
      tag.attributes.emplace_back(std::string(key), std::string(s.substr(p + 1, close - p - 1)));
      p = close + 1;
    }
  }

  Cursor& in_;
};

std::size_t attribute_count(const Cursor& in, const XmlTag& tag, const char* key) {
  const std::string* value = tag.attribute(key);
  if (!value) in.fail_at(tag.line, "<" + tag.name + "> has no " + key);
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(value->data(), value->data() + value->size(), n);
  if (error != std::errc() || end != value->data() + value->size() || n > std::size_t(INT_MAX))
    in.fail_at(tag.line, std::string("bad ") + key + " '" + printable(*value) + "'");
  return n;
}

// Where a DataArray's values are: its text (ASCII numbers or base64), or an
// offset into the AppendedData.
struct ArraySource {
  enum class Kind { none, ascii, base64, appended };
  Kind kind = Kind::none;
  std::string_view text;
  std::size_t offset = 0;
  std::string type;  // the DataArray's type, e.g. Float64
  int line = 0;
};

// The binary layout that <VTKFile> and <AppendedData> declare.
struct VtuBinary {
  bool swap = false;  // BigEndian data
  int header_size = 4;
  bool compressed = false;
  bool have_appended = false, appended_raw = false;
  std::size_t appended_begin = 0;  // the byte after AppendedData's '_'
};

ArraySource array_source(Cursor& in, const XmlTag& tag) {
  const std::string* format = tag.attribute("format");
  const std::string* type = tag.attribute("type");
  ArraySource source;
  source.type = type ? *type : "";
  source.line = tag.line;
  if (format && *format == "appended") {
    source.kind = ArraySource::Kind::appended;
    source.offset = attribute_count(in, tag, "offset");
  } else if (format && (*format == "ascii" || *format == "binary")) {
    source.kind = *format == "ascii" ? ArraySource::Kind::ascii : ArraySource::Kind::base64;
  } else {
    in.fail_at(tag.line, "DataArray format must be ascii, binary or appended");
  }
  if (tag.self_closing) return source;
  const std::size_t begin = in.pos();
  const std::size_t end = in.text().find('<', begin);
  if (end == std::string_view::npos) in.fail_at(tag.line, "unterminated DataArray");
  source.text = in.text().substr(begin, end - begin);
  in.advance_to(end);
  return source;
}

struct VtuArrays {
  std::size_t point_count = 0, cell_count = 0;
  bool have_piece = false;
  ArraySource coordinates_source, connectivity_source, offsets_source, types_source, stage_source,
      region_source;
  std::vector<double> coordinates;
  std::vector<std::int64_t> connectivity, offsets, types, stage, region;
  int points_line = 0, cells_line = 0, stage_line = 0, region_line = 0;
};

// Base64 in groups of four characters, blanks skipped; a group may end in
// '=' padding anywhere, as when a writer encodes the header and the data
// apart. Decodes until `out` holds `want` bytes or the text ends.
void decode_base64(const Cursor& in, int line, std::string_view text, std::size_t& pos,
                   std::size_t want, std::string& out) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  while (out.size() < want) {
    int group[4], count = 0, padding = 0;
    while (count < 4 && pos < text.size()) {
      const char c = text[pos++];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
      if (c == '=' && count >= 2) {
        group[count++] = 0;
        ++padding;
      } else if (padding == 0 && value(c) >= 0) {
        group[count++] = value(c);
      } else {
        in.fail_at(line, "bad base64 character '" + printable(std::string_view(&c, 1)) + "'");
      }
    }
    if (count == 0) return;
    if (count < 4) in.fail_at(line, "base64 data ends inside a group");
    const std::uint32_t bits = group[0] << 18 | group[1] << 12 | group[2] << 6 | group[3];
    const char bytes[3] = {char(bits >> 16), char(bits >> 8 & 0xff), char(bits & 0xff)};
    out.append(bytes, 3 - padding);
  }
}

// The byte count in a binary array's header.
std::uint64_t header_count(std::string_view header, const VtuBinary& b) {
  std::uint64_t count = 0;
  for (std::size_t k = 0; k < header.size(); ++k) {
    const std::size_t at = b.swap ? k : header.size() - 1 - k;  // most significant first
    count = count << 8 | static_cast<unsigned char>(header[at]);
  }
  return count;
}

// The header words of a binary array, `count` of them from `at` in `bytes`.
std::vector<std::uint64_t> header_words(std::string_view bytes, std::size_t at, std::size_t count,
                                        const VtuBinary& b) {
  std::vector<std::uint64_t> words;
  const std::size_t size = static_cast<std::size_t>(b.header_size);
  for (std::size_t i = 0; i < count; ++i) words.push_back(header_count(bytes.substr(at + i * size, size), b));
  return words;
}

// Deflate makes at most about 1,032 bytes of one compressed byte.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

// A vtkZLibDataCompressor array: the header [blocks, block size, last
// block's size (0: full), the compressed size of each block], then each
// block's zlib stream. more(n) returns the array's bytes (raw, or decoded
// from base64 so far) with at least n of them when the file holds them.
template <class More>
std::string inflate_blocks(const Cursor& in, const ArraySource& s, const VtuBinary& b, More more) {
  const std::size_t word = static_cast<std::size_t>(b.header_size);
  std::string_view bytes = more(3 * word);
  if (bytes.size() < 3 * word) in.fail_at(s.line, "compressed data header truncated");
  const std::vector<std::uint64_t> head = header_words(bytes, 0, 3, b);
  const std::uint64_t blocks = head[0], block_size = head[1], last_size = head[2];
  if (blocks > in.text().size()) in.fail_at(s.line, "compressed data header claims more blocks than the file holds");
  const std::size_t header = (3 + static_cast<std::size_t>(blocks)) * word;
  bytes = more(header);
  if (bytes.size() < header) in.fail_at(s.line, "compressed data header truncated");
  const std::vector<std::uint64_t> sizes = header_words(bytes, 3 * word, std::size_t(blocks), b);
  std::uint64_t total = 0;
  for (const std::uint64_t c : sizes) {
    total += c;
    if (c > in.text().size() || total > in.text().size())
      in.fail_at(s.line, "compressed blocks larger than the file");
  }
  bytes = more(header + static_cast<std::size_t>(total));
  if (bytes.size() < header + total) in.fail_at(s.line, "compressed data truncated");
  std::string out;
  std::size_t at = header;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const std::uint64_t size = k + 1 == sizes.size() && last_size != 0 ? last_size : block_size;
    if (size > kMaxDeflateRatio * sizes[k] + 64)
      in.fail_at(s.line, "compressed block " + std::to_string(k) + " claims " + std::to_string(size) +
                             " bytes, more than its " + std::to_string(sizes[k]) + " can hold");
    try {
      out += zlib_inflate(bytes.substr(at, static_cast<std::size_t>(sizes[k])), static_cast<std::size_t>(size));
    } catch (const InflateError& e) {
      in.fail_at(s.line, "compressed block " + std::to_string(k) + ": " + e.what());
    }
    at += static_cast<std::size_t>(sizes[k]);
  }
  return out;
}

// A binary array's data: after a header that holds its byte count, raw
// (appended raw) or base64 (inline, or appended base64); compressed, the
// blocks of inflate_blocks.
std::string binary_block(const Cursor& in, const ArraySource& s, const VtuBinary& b) {
  const std::size_t header = static_cast<std::size_t>(b.header_size);
  std::string_view text = s.text;
  if (s.kind == ArraySource::Kind::appended) {
    if (!b.have_appended) in.fail_at(s.line, "format=\"appended\" but no <AppendedData>");
    if (s.offset > in.text().size() - b.appended_begin) in.fail_at(s.line, "appended offset beyond the file");
    text = in.text().substr(b.appended_begin + s.offset);
    if (b.appended_raw) {
      if (b.compressed) return inflate_blocks(in, s, b, [&](std::size_t) { return text; });
      if (text.size() < header) in.fail_at(s.line, "appended data truncated");
      const std::uint64_t count = header_count(text.substr(0, header), b);
      if (count > text.size() - header) in.fail_at(s.line, "appended data truncated");
      return std::string(text.substr(header, static_cast<std::size_t>(count)));
    }
  }
  std::string bytes;
  std::size_t pos = 0;
  if (b.compressed)
    return inflate_blocks(in, s, b, [&](std::size_t want) {
      decode_base64(in, s.line, text, pos, want, bytes);
      return std::string_view(bytes);
    });
  decode_base64(in, s.line, text, pos, header, bytes);
  if (bytes.size() < header) in.fail_at(s.line, "binary data truncated");
  const std::uint64_t count = header_count(std::string_view(bytes).substr(0, header), b);
  if (count > text.size()) in.fail_at(s.line, "binary header claims more bytes than the file holds");
  decode_base64(in, s.line, text, pos, header + static_cast<std::size_t>(count), bytes);
  if (bytes.size() < header + count) in.fail_at(s.line, "binary data truncated");
  return bytes.substr(header, static_cast<std::size_t>(count));
}

// The values of a binary array of VTK type `type`, as doubles or integers.
template <class Out>
std::vector<Out> binary_values(const Cursor& in, const ArraySource& s, const VtuBinary& b) {
  const std::string data = binary_block(in, s, b);
  const std::string& t = s.type;
  const int size = t == "Int8" || t == "UInt8" ? 1 : t == "Int16" || t == "UInt16" ? 2
                 : t == "Int32" || t == "UInt32" || t == "Float32" ? 4
                 : t == "Int64" || t == "UInt64" || t == "Float64" ? 8 : 0;
  if (size == 0) in.fail_at(s.line, "DataArray type '" + printable(t) + "' is not supported");
  const bool real = t[0] == 'F';
  if (real && std::is_integral<Out>::value) in.fail_at(s.line, "expected an integer DataArray, found " + t);
  if (data.size() % size != 0) in.fail_at(s.line, "binary data is not a whole number of " + t);
  std::vector<Out> values;
  values.reserve(data.size() / size);
  for (std::size_t i = 0; i < data.size(); i += size) {
    unsigned char raw[8];
    std::memcpy(raw, data.data() + i, size);
    if (b.swap) std::reverse(raw, raw + size);
    std::uint64_t bits = 0;
    for (int k = size - 1; k >= 0; --k) bits = bits << 8 | raw[k];
    if (real) {
      double x;
      if (size == 8) {
        std::memcpy(&x, &bits, 8);
      } else {
        const auto b32 = static_cast<std::uint32_t>(bits);
        float f;
        std::memcpy(&f, &b32, 4);
        x = f;
      }
      values.push_back(static_cast<Out>(x));
    } else if (t[0] == 'U') {
      if (bits > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        in.fail_at(s.line, "value " + std::to_string(bits) + " is out of range");
      values.push_back(static_cast<Out>(bits));
    } else {
      const int unused = 64 - 8 * size;  // sign-extend
      values.push_back(static_cast<Out>(static_cast<std::int64_t>(bits << unused) >> unused));
    }
  }
  return values;
}

std::vector<double> read_reals(const Cursor& file, const ArraySource& a, const VtuBinary& b,
                               std::size_t expected) {
  if (a.kind == ArraySource::Kind::none) return {};
  if (a.kind != ArraySource::Kind::ascii) {
    std::vector<double> values = binary_values<double>(file, a, b);
    for (const double x : values)
      if (!std::isfinite(x)) file.fail_at(a.line, "a non-finite coordinate");
    return values;
  }
  Cursor in(a.text, file.name(), '\0', a.line);
  std::vector<double> values;
  reserve_capped(values, expected, in);
  while (!in.at_end()) values.push_back(in.real("a coordinate"));
  return values;
}

std::vector<std::int64_t> read_integers(const Cursor& file, const ArraySource& a, const VtuBinary& b,
                                        std::size_t expected, const char* what, std::int64_t lo,
                                        std::int64_t hi) {
  if (a.kind == ArraySource::Kind::none) return {};
  if (a.kind != ArraySource::Kind::ascii) {
    std::vector<std::int64_t> values = binary_values<std::int64_t>(file, a, b);
    for (const std::int64_t v : values)
      if (v < lo || v > hi)
        file.fail_at(a.line, std::string(what) + " " + std::to_string(v) + " is out of range [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return values;
  }
  Cursor in(a.text, file.name(), '\0', a.line);
  std::vector<std::int64_t> values;
  reserve_capped(values, expected, in);
  while (!in.at_end()) values.push_back(in.integer(what, lo, hi));
  return values;
}

// Whether a DataArray holds integers (a "region" of reals, another tool's, is
// not read as labels).
bool integer_array(const XmlTag& tag) {
  const std::string* type = tag.attribute("type");
  return type && (type->rfind("Int", 0) == 0 || type->rfind("UInt", 0) == 0);
}

void read_vtu_array(Cursor& in, const XmlTag& tag, const std::string& parent, VtuArrays& a) {
  if (!a.have_piece) in.fail_at(tag.line, "DataArray outside a <Piece>");
  const std::string* name_attr = tag.attribute("Name");
  const std::string name = name_attr ? *name_attr : "";
  if (parent == "Points") {
    const std::string* components = tag.attribute("NumberOfComponents");
    if (!components || *components != "3")
      in.fail_at(tag.line, "Points need NumberOfComponents=\"3\"");
    a.points_line = tag.line;
    a.coordinates_source = array_source(in, tag);
  } else if (parent == "Cells" && name == "connectivity") {
    a.connectivity_source = array_source(in, tag);
  } else if (parent == "Cells" && name == "offsets") {
    a.cells_line = tag.line;
    a.offsets_source = array_source(in, tag);
  } else if (parent == "Cells" && name == "types") {
    a.types_source = array_source(in, tag);
  } else if (parent == "CellData" && name == "stage") {
    a.stage_line = tag.line;
    a.stage_source = array_source(in, tag);
  } else if (parent == "CellData" && name == "region" && integer_array(tag)) {
    a.region_line = tag.line;
    a.region_source = array_source(in, tag);
  }
}

void decode_vtu_arrays(const Cursor& in, const VtuBinary& b, VtuArrays& a) {
  const std::int64_t max_index = static_cast<std::int64_t>(a.point_count) - 1;
  a.coordinates = read_reals(in, a.coordinates_source, b, 3 * a.point_count);
  a.connectivity = read_integers(in, a.connectivity_source, b, 4 * a.cell_count, "a vertex index", 0, max_index);
  a.offsets = read_integers(in, a.offsets_source, b, a.cell_count, "an offset", 0,
                            std::numeric_limits<std::int64_t>::max());
  a.types = read_integers(in, a.types_source, b, a.cell_count, "a cell type", 0, 255);
  a.stage = read_integers(in, a.stage_source, b, a.cell_count, "a stage", 0, 255);
  a.region = read_integers(in, a.region_source, b, a.cell_count, "a region", INT_MIN, INT_MAX);
}

// VTKFile's byte_order, header_type and compressor.
void read_vtu_binary_layout(const Cursor& in, const XmlTag& tag, VtuBinary& b) {
  if (const std::string* order = tag.attribute("byte_order")) {
    if (*order != "LittleEndian" && *order != "BigEndian")
      in.fail_at(tag.line, "bad byte_order '" + printable(*order) + "'");
    b.swap = *order == "BigEndian";
  }
  if (const std::string* header = tag.attribute("header_type")) {
    if (*header != "UInt32" && *header != "UInt64")
      in.fail_at(tag.line, "bad header_type '" + printable(*header) + "'");
    b.header_size = *header == "UInt64" ? 8 : 4;
  }
  const std::string* compressor = tag.attribute("compressor");
  b.compressed = compressor && !compressor->empty();
  if (b.compressed && *compressor != "vtkZLibDataCompressor")
    in.fail_at(tag.line, "compressor '" + printable(*compressor) +
                             "' is not supported (vtkZLibDataCompressor is)");
}

// <AppendedData encoding="raw|base64">_DATA: the data runs to the end of
// the file (raw bytes may look like markup), so scanning stops there.
void read_vtu_appended(Cursor& in, const XmlTag& tag, VtuBinary& b) {
  const std::string* encoding = tag.attribute("encoding");
  if (!encoding || (*encoding != "raw" && *encoding != "base64"))
    in.fail_at(tag.line, "AppendedData encoding must be raw or base64");
  const std::size_t underscore = in.text().find('_', in.pos());
  if (underscore == std::string_view::npos) in.fail_at(tag.line, "AppendedData has no '_'");
  b.have_appended = true;
  b.appended_raw = *encoding == "raw";
  b.appended_begin = underscore + 1;
}

VtuArrays scan_vtu(Cursor& in) {
  XmlScanner scanner(in);
  VtuArrays arrays;
  VtuBinary binary;
  std::vector<std::string> open;  // enclosing elements
  bool seen_vtkfile = false;
  XmlTag tag;
  while (!binary.have_appended && scanner.next(tag)) {
    if (tag.closing) {
      if (open.empty() || open.back() != tag.name)
        in.fail_at(tag.line, "unexpected </" + printable(tag.name) + ">");
      open.pop_back();
      continue;
    }
    if (tag.name == "VTKFile") {
      const std::string* type = tag.attribute("type");
      if (!type || *type != "UnstructuredGrid")
        in.fail_at(tag.line, "not a VTK UnstructuredGrid file");
      read_vtu_binary_layout(in, tag, binary);
      seen_vtkfile = true;
    } else if (tag.name == "Piece") {
      if (arrays.have_piece) in.fail_at(tag.line, "more than one <Piece> is not supported");
      arrays.have_piece = true;
      arrays.point_count = attribute_count(in, tag, "NumberOfPoints");
      arrays.cell_count = attribute_count(in, tag, "NumberOfCells");
      // Where a missing array is reported.
      arrays.points_line = arrays.cells_line = arrays.stage_line = arrays.region_line = tag.line;
    } else if (tag.name == "AppendedData") {
      read_vtu_appended(in, tag, binary);
    } else if (tag.name == "DataArray") {
      read_vtu_array(in, tag, open.empty() ? "" : open.back(), arrays);
    }
    if (!tag.self_closing && !binary.have_appended) open.push_back(tag.name);
  }
  if (!seen_vtkfile) in.fail_at(in.line(), "no <VTKFile> element");
  // With appended data, VTKFile and AppendedData close after the data.
  if (!binary.have_appended && !open.empty()) in.fail_at(in.line(), "unclosed <" + printable(open.back()) + ">");
  if (!arrays.have_piece) in.fail_at(in.line(), "no <Piece> element");
  decode_vtu_arrays(in, binary, arrays);
  return arrays;
}

// VTK cell types that carry nothing a tet mesh needs: vertices and lines.

TetMesh assemble_vtu(const Cursor& in, const VtuArrays& a) {
  TetMesh mesh;
  if (a.coordinates.size() != 3 * a.point_count)
    in.fail_at(a.points_line, "Points hold " + std::to_string(a.coordinates.size()) + " numbers for " +
                      std::to_string(a.point_count) + " points");
  mesh.points.reserve(a.point_count);
  for (std::size_t i = 0; i < a.point_count; ++i)
    mesh.points.push_back({a.coordinates[3 * i], a.coordinates[3 * i + 1], a.coordinates[3 * i + 2]});
  if (a.offsets.size() != a.cell_count || a.types.size() != a.cell_count)
    in.fail_at(a.cells_line, "Cells need offsets and types for each of the " +
                                 std::to_string(a.cell_count) + " cells");
  std::vector<std::uint8_t> stage;
  const bool has_stage = !a.stage.empty();
  if (has_stage && a.stage.size() != a.cell_count)
    in.fail_at(a.stage_line, "stage has " + std::to_string(a.stage.size()) + " values for " +
                                 std::to_string(a.cell_count) + " cells");
  const bool has_region = !a.region.empty();
  if (has_region && a.region.size() != a.cell_count)
    in.fail_at(a.region_line, "region has " + std::to_string(a.region.size()) + " values for " +
                                  std::to_string(a.cell_count) + " cells");
  std::int64_t begin = 0;
  for (std::size_t i = 0; i < a.cell_count; ++i) {
    const std::int64_t end = a.offsets[i];
    if (end < begin || end > static_cast<std::int64_t>(a.connectivity.size()))
      in.fail_at(a.cells_line, "offsets are not increasing within the connectivity");
    const std::int64_t size = end - begin;
    const std::int64_t* v = a.connectivity.data() + begin;
    const char* mixed = nullptr;
    const VtkCellKind kind = add_vtk_cell(mesh, a.types[i], v, size, mixed);
    if (mixed) in.fail_at(a.cells_line, "cell " + std::to_string(i) + ": " + mixed);
    if (kind == VtkCellKind::tet && has_stage)
      stage.push_back(static_cast<std::uint8_t>(a.stage[i]));
    if (kind == VtkCellKind::tet && has_region)
      mesh.tet_regions.push_back(static_cast<int>(a.region[i]));
    if (kind == VtkCellKind::other && !is_vtk_point_or_line(a.types[i]))
      in.fail_at(a.cells_line, "cell " + std::to_string(i) + " of type " +
                                   std::to_string(a.types[i]) + " with " + std::to_string(size) +
                                   " vertices is not supported (tets and triangles, linear or "
                                   "quadratic, points, lines are)");
    begin = end;
  }
  if (std::any_of(stage.begin(), stage.end(), [](std::uint8_t s) { return s != 0; }))
    mesh.tet_stage = std::move(stage);
  return mesh;
}

template <class Parse>
TetMesh read_with(const std::string& path, Parse parse) {
  const std::string text = read_whole_file(path);
  return parse(text, path);
}

}  // namespace

bool is_medit_path(const std::string& path) { return lower_extension(path) == ".mesh"; }

bool is_tet_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".mesh" || ext == ".msh" || ext == ".vtu";
}

void write_medit(const TetMesh& mesh, const std::string& path) {
  write_atomically(mesh, path, write_medit_body);
}
void write_gmsh(const TetMesh& mesh, const std::string& path) {
  write_atomically(mesh, path, write_gmsh_body);
}
void write_vtu(const TetMesh& mesh, const std::string& path) {
  write_atomically(mesh, path, write_vtu_body);
}

void write_vtk_legacy(const TetMesh& mesh, const std::string& path) {
  write_atomically(mesh, path, write_vtk_body);
}

void write_tetgen(const TetMesh& mesh, const std::string& path) {
  check_writable(mesh, path);
  AtomicWriter node(sibling_path(path, ".node", ".NODE"));
  AtomicWriter ele(sibling_path(path, ".ele", ".ELE"));
  AtomicWriter face(sibling_path(path, ".face", ".FACE"));
  write_tetgen_node(mesh, node);
  write_tetgen_ele(mesh, ele);
  write_tetgen_face(mesh, face);
  AtomicWriter* files[] = {&node, &ele, &face};
  for (AtomicWriter* f : files) f->finish();
  // A rename that fails takes back those made before it: all three or none.
  std::vector<std::string> published;
  try {
    for (AtomicWriter* f : files) {
      f->publish();
      published.push_back(f->path());
    }
  } catch (...) {
    for (const std::string& done : published) std::remove(done.c_str());
    throw;
  }
}

std::string sibling_path(const std::string& path, const char* lower, const char* upper) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool is_upper = !ext.empty() && std::isupper(static_cast<unsigned char>(ext.back()));
  return std::filesystem::path(path).replace_extension(is_upper ? upper : lower).string();
}

bool is_written_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return is_tet_mesh_extension(path) || ext == ".vtk" || ext == ".node" || ext == ".ele" ||
         ext == ".inp";
}

void write_tet_mesh(const TetMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mesh") return write_medit(mesh, path);
  if (ext == ".msh") return write_gmsh(mesh, path);
  if (ext == ".vtu") return write_vtu(mesh, path);
  if (ext == ".vtk") return write_vtk_legacy(mesh, path);
  if (ext == ".node" || ext == ".ele") return write_tetgen(mesh, path);
  if (ext == ".inp") return write_abaqus(mesh, path);
  throw std::runtime_error(path +
                           ": cannot write: unknown extension (.mesh, .msh, .vtu, .vtk, "
                           ".node/.ele, .inp are written)");
}

TetMesh parse_medit(std::string_view text, const std::string& name) {
  Cursor in(without_utf8_bom(text), name, '#');
  TetMesh mesh;
  IndexBound bound;
  bool have_vertices = false;
  while (!in.at_end()) {
    const std::string keyword = lowercase(in.token("a keyword"));
    if (keyword == "end") break;
    if (keyword == "meshversionformatted") {
      in.integer("a format version", 1, 4);
    } else if (keyword == "dimension") {
      if (in.integer("a dimension") != 3) in.fail("only Dimension 3 is supported");
    } else if (keyword == "vertices") {
      if (have_vertices) in.fail("a second Vertices section");
      have_vertices = true;
      read_medit_vertices(in, mesh.points);
    } else if (keyword == "triangles") {
      read_medit_cells(in, mesh.boundary, bound, &mesh.boundary_markers);
    } else if (keyword == "tetrahedra") {
      read_medit_cells(in, mesh.tets, bound, &mesh.tet_regions);
    } else if (keyword == "hexahedra" || keyword == "prisms" || keyword == "pyramids") {
      in.fail("non-tetrahedral volume elements (" + keyword + ") are not supported");
    } else if (const int size = medit_skipped_entry_size(keyword); size >= 0) {
      skip_medit_section(in, size);
    } else {
      in.fail("unknown keyword '" + printable(keyword) + "'");
    }
  }
  bound.check(in, mesh.points.size(), 1);
  complete_boundary(mesh, name);
  return mesh;
}

TetMesh parse_gmsh(std::string_view file, const std::string& name) {
  const std::string_view text = without_utf8_bom(file);  // binary offsets count from here
  Cursor in(text, name);
  const GmshFormat format = read_gmsh_format(in);
  if (format.binary) return parse_gmsh_binary(text, in.pos(), format, name);
  const GmshVersion version = format.version;
  TetMesh mesh;
  std::optional<NodeTags> tags;  // set by $Nodes
  GmshPhysicals physicals;       // set by $Entities (4.1)
  bool have_elements = false;
  while (!in.at_end()) {
    const std::string_view section = in.token("a section");
    const int section_line = in.token_line();
    if (section.empty() || section[0] != '$') in.fail("expected a $Section, found '" + printable(section) + "'");
    if (section == "$Nodes") {
      if (tags) in.fail("a second $Nodes section");
      GmshNodes nodes = read_gmsh_nodes(in, version);
      in.expect("$EndNodes");
      tags.emplace(nodes.tags, [&](const std::string& what) { in.fail_at(section_line, what); });
      mesh.points = std::move(nodes.points);
    } else if (section == "$Elements") {
      if (!tags) in.fail("$Elements before $Nodes");
      if (have_elements) in.fail("a second $Elements section");
      read_gmsh_elements(in, version, *tags, physicals, mesh);
      in.expect("$EndElements");
      have_elements = true;
    } else if (section == "$Entities" && version == GmshVersion::v41) {
      if (have_elements) in.fail("$Entities after $Elements");
      physicals = read_gmsh_entities(in);
      in.expect("$EndEntities");
    } else {
      skip_gmsh_section(in, section);
    }
  }
  complete_boundary(mesh, name);
  return mesh;
}

TetMesh parse_vtu(std::string_view text, const std::string& name) {
  Cursor in(text, name);
  const VtuArrays arrays = scan_vtu(in);
  TetMesh mesh = assemble_vtu(in, arrays);
  complete_boundary(mesh, name);
  return mesh;
}

TetMesh read_medit(const std::string& path) { return read_with(path, parse_medit); }
TetMesh read_gmsh(const std::string& path) { return read_with(path, parse_gmsh); }
TetMesh read_vtu(const std::string& path) { return read_with(path, parse_vtu); }

TetMesh read_tet_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mesh") return read_medit(path);
  if (ext == ".msh") return read_gmsh(path);
  if (ext == ".vtu") return read_vtu(path);
  throw InputError(path + ": error: unknown extension (.mesh, .msh, .vtu are read)");
}

}  // namespace tetfront::io
