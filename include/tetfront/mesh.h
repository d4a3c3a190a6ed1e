// Plain mesh types of the public API: no CGAL types, so that callers (and the
// future Python module) need not include CGAL.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace tetfront {

using Point3 = std::array<double, 3>;
using Triangle = std::array<int, 3>;  // 0-based vertex indices
using Tet = std::array<int, 4>;       // 0-based vertex indices

// A closed triangle surface. Triangles are oriented outward (right-hand rule).
// - triangle_markers: a marker per triangle (a boundary condition's surface
//   id: a Medit reference, a Gmsh physical or entity tag, an OBJ group, an
//   STL solid), carried to TetMesh::boundary_markers; empty when the input
//   has none, which the writers take as marker 1 everywhere.
// - region_seeds: TetGen's region list (a .poly's part 4, as `tetgen -A`
//   reads it): a point strictly inside a solid and the label its tets get.
//   Solids without a seed are numbered after the largest label (at least 0):
//   +1, +2, ... in the order of their first triangle. Empty: the solids are
//   numbered 1, 2, ... (TetMesh::tet_regions).
struct RegionSeed {
  Point3 point;
  int label = 0;
};

struct SurfaceMesh {
  std::vector<Point3> points;
  std::vector<Triangle> triangles;
  std::vector<int> triangle_markers;
  std::vector<RegionSeed> region_seeds;
};

// A tetrahedral mesh.
// - points: the input surface's vertices come first, in input order and
//   bit-exact, followed by the interior (Steiner) vertices.
// - tets: positively oriented, i.e. orientation(p0, p1, p2, p3) > 0.
// - boundary: the boundary triangles, oriented outward.
// - boundary_markers: a marker per boundary triangle, or empty (marker 1
//   everywhere); a mesh of a SurfaceMesh has its triangle_markers.
// - tet_stage: the step that made each tet (may be empty): 1 or 2 for the
//   advancing front's stages, 3 for a tet made by the optimisation's moves.
// - tet_regions: a region label per tet, or empty (label 1 everywhere). A
//   mesh of a SurfaceMesh with several solids (closed shells that are not
//   each other's cavities) labels their tets 1, 2, ... in the order of each
//   solid's first input triangle; with one solid it is empty. Written as
//   Medit's tet reference, VTK's "region" cell data, TetGen's tet attribute,
//   a Gmsh volume entity and physical group per label, an Abaqus element set
//   per label; kept by the optimisation (a new tet takes its old tets' label).
// - tet_edge_nodes, boundary_edge_nodes: empty for a linear mesh. A
//   second-order (10-node) mesh has a node per edge, shared by the elements
//   around it: per tet, the nodes of its edges in kTetEdges order; per
//   boundary triangle, those of its edges 01, 12, 20. Edge nodes are points
//   too, used by no tet corner (make_second_order puts them after the
//   corners, at the edges' midpoints).
struct TetMesh {
  std::vector<Point3> points;
  std::vector<Tet> tets;
  std::vector<Triangle> boundary;
  std::vector<int> boundary_markers;
  std::vector<std::uint8_t> tet_stage;
  std::vector<int> tet_regions;
  std::vector<std::array<int, 6>> tet_edge_nodes;
  std::vector<std::array<int, 3>> boundary_edge_nodes;
};

// The corners of a tet's edges, in the order of TetMesh::tet_edge_nodes.
inline constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

inline bool is_second_order(const TetMesh& mesh) { return !mesh.tet_edge_nodes.empty(); }

}  // namespace tetfront
