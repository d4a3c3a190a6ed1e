// Renumbering a tet mesh for the optimiser (boundary vertices first) and
// turning its boundary triangles outward, as `tetfront optimize` does with
// any mesher's file.
#include <catch2/catch.hpp>

#include <algorithm>

#include "optimize/boundary_first.h"

using namespace tetfront;

namespace {

// Two tets on the triangle (0, 1, 2), their apexes 3 above and 4 below:
// its six outer faces, outward; point 5 is used by no tet.
TetMesh bipyramid() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1}, {9, 9, 9}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  m.boundary = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 4, 1}, {1, 4, 2}, {2, 4, 0}};
  return m;
}

}  // namespace

TEST_CASE("boundary_vertices_first puts the boundary's vertices first, in index order",
          "[optimize][boundary_first]") {
  // A mesh whose interior vertex comes first: the octahedron around vertex 0.
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int x[2] = {1, 2}, y[2] = {3, 4}, z[2] = {5, 6};
  for (int a : x)
    for (int b : y)
      for (int c : z) m.tets.push_back({0, a, b, c});
  m.boundary = {{1, 3, 5}};  // enough to name the fixed vertices
  m.boundary_markers = {7};
  m.tet_stage.assign(m.tets.size(), 2);
  const optimize::BoundaryFirst b = optimize::boundary_vertices_first(m);
  CHECK(b.boundary_vertices == 3);
  // 1, 3, 5 become 0, 1, 2; then 0, 2, 4, 6 become 3, 4, 5, 6.
  CHECK(b.mesh.points == std::vector<Point3>{m.points[1], m.points[3], m.points[5], m.points[0],
                                             m.points[2], m.points[4], m.points[6]});
  CHECK(b.mesh.boundary == std::vector<Triangle>{{0, 1, 2}});
  CHECK(b.mesh.tets.front() == Tet{3, 0, 1, 2});
  CHECK(b.mesh.tets.back() == Tet{3, 4, 5, 6});
  CHECK(b.mesh.boundary_markers == m.boundary_markers);
  CHECK(b.mesh.tet_stage == m.tet_stage);
}

TEST_CASE("outward_boundary turns each boundary triangle as its tet's outer face",
          "[optimize][boundary_first]") {
  TetMesh m = bipyramid();
  const std::vector<Triangle> outward = m.boundary;
  CHECK(optimize::outward_boundary(m) == outward);  // already outward: unchanged
  for (Triangle& t : m.boundary) std::swap(t[1], t[2]);  // as TetGen writes them
  const std::vector<Triangle> inward = m.boundary;
  const std::vector<Triangle> turned = optimize::outward_boundary(m);
  // Each reversed back: (a, c, b) -> (a, b, c).
  CHECK(turned == outward);
  // Half of them inward: only those are reversed.
  for (std::size_t i = 0; i < m.boundary.size(); i += 2) m.boundary[i] = outward[i];
  CHECK(optimize::outward_boundary(m) == outward);
  CHECK(m.boundary != inward);
  // A triangle that is no tet's face is left for the check to name.
  m.boundary.push_back({0, 3, 4});
  CHECK(optimize::outward_boundary(m).back() == Triangle{0, 3, 4});
}

TEST_CASE("prepare_to_optimize rebuilds a missing boundary and refuses an invalid mesh",
          "[optimize][boundary_first]") {
  TetMesh m = bipyramid();
  m.points.pop_back();  // the unused point: a defect of its own
  const std::vector<Triangle> outward = m.boundary;
  m.boundary.clear();
  optimize::prepare_to_optimize(m, "m");
  std::vector<Triangle> rebuilt = m.boundary, expected = outward;
  auto canonical = [](std::vector<Triangle>& ts) {
    for (Triangle& t : ts) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(ts.begin(), ts.end());
  };
  canonical(rebuilt);
  canonical(expected);
  CHECK(rebuilt == expected);
  TetMesh inverted = bipyramid();
  inverted.points.pop_back();
  std::swap(inverted.tets[1][0], inverted.tets[1][1]);
  CHECK_THROWS_WITH(optimize::prepare_to_optimize(inverted, "x.mesh"),
                    Catch::Matchers::StartsWith("x.mesh: error: not a valid tet mesh to optimise: 1 inverted tets"));
  TetMesh unused = bipyramid();  // point 5 is used by no tet
  CHECK_THROWS_WITH(optimize::prepare_to_optimize(unused, "u.mesh"),
                    Catch::Matchers::Contains("1 vertices used by no tet, the first: vertex 5"));
  TetMesh empty;
  CHECK_THROWS_WITH(optimize::prepare_to_optimize(empty, "e.mesh"),
                    "e.mesh: error: no tets to optimise");
}

TEST_CASE("prepare_to_optimize appends the boundary faces the triangles lack, marker 0",
          "[optimize][boundary_first]") {
  TetMesh m = bipyramid();
  m.points.pop_back();
  const std::vector<Triangle> all = m.boundary;
  m.boundary.resize(2);  // as Gmsh writes only the surfaces in physical groups
  m.boundary_markers = {7, 7};
  CHECK(optimize::prepare_to_optimize(m, "m") == 4);
  CHECK(m.boundary_markers == std::vector<int>{7, 7, 0, 0, 0, 0});
  REQUIRE(m.boundary.size() == all.size());
  CHECK(std::vector<Triangle>(m.boundary.begin(), m.boundary.begin() + 2) ==
        std::vector<Triangle>(all.begin(), all.begin() + 2));
  m.boundary.resize(3);
  m.boundary_markers.clear();  // no markers: none are added
  CHECK(optimize::prepare_to_optimize(m, "m") == 3);
  CHECK(m.boundary_markers.empty());
  CHECK(m.boundary.size() == 6);
}

TEST_CASE("prepare_to_optimize keeps a listed face between regions, refuses one within a region",
          "[optimize][boundary_first][regions]") {
  TetMesh m = bipyramid();
  m.points.pop_back();
  m.boundary.push_back({0, 2, 1});  // the face the two tets share
  m.tet_regions = {3, 5};
  CHECK(optimize::listed_interfaces(m) == std::vector<char>{0, 0, 0, 0, 0, 0, 1});
  TetMesh two_regions = m;
  CHECK(optimize::prepare_to_optimize(two_regions, "m") == 0);
  CHECK(two_regions.boundary.size() == 7);
  TetMesh one_region = m;
  one_region.tet_regions = {3, 3};
  CHECK(optimize::listed_interfaces(one_region) == std::vector<char>(7, 0));
  CHECK_THROWS_WITH(optimize::prepare_to_optimize(one_region, "one.msh"),
                    "one.msh: error: not a valid tet mesh to optimise: surface triangle 6 is a "
                    "face of two tets of one region; tetfront optimize keeps listed faces of two "
                    "tets only between regions");
}
