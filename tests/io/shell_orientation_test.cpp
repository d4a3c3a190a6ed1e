// shells_facing_wrong_way: the shells that orienting to bound a volume
// reverses, each named by its lowest face, on a cube [0, 4]^3 with two
// cubic cavities (faces 0-11, 12-23 and 24-35).
#include <array>
#include <catch2/catch.hpp>
#include <cstddef>
#include <vector>

#include "io/shell_orientation.h"

using tetfront::io::shells_facing_wrong_way;
using tetfront::io::ShellOrientation;
using Mesh = CGAL::Surface_mesh<tetfront::Point>;

namespace {

// The outward cube [lo, hi]^3's triangles, on vertices first..first+7.
std::vector<std::array<int, 3>> cube(Mesh& mesh, double lo, double hi) {
  const int first = int(mesh.number_of_vertices());
  for (int i = 0; i < 8; ++i)
    mesh.add_vertex({i & 1 ? hi : lo, i >> 1 & 1 ? hi : lo, i >> 2 & 1 ? hi : lo});
  std::vector<std::array<int, 3>> t{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                    {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                    {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (auto& f : t)
    for (int& v : f) v += first;
  return t;
}

// The solid with its cavities; `reversed[s]` turns shell s (0: outer).
Mesh solid(std::array<bool, 3> reversed) {
  Mesh mesh;
  const std::array<std::array<double, 2>, 3> sides{{{0, 4}, {1, 2}, {2.5, 3.5}}};
  for (int s = 0; s < 3; ++s)
    for (std::array<int, 3> f : cube(mesh, sides[s][0], sides[s][1])) {
      // The cavities face into themselves unless reversed; the outer cube outward.
      if ((s > 0) != reversed[s]) std::swap(f[1], f[2]);
      mesh.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
    }
  return mesh;
}

}  // namespace

TEST_CASE("shells_facing_wrong_way names the shells that orienting reverses", "[io][orientation]") {
  SECTION("a valid solid: none") {
    const ShellOrientation o = shells_facing_wrong_way(solid({false, false, false}));
    CHECK(o.shells == 3);
    CHECK(o.orientable);
    CHECK(o.wrong.empty());
  }
  SECTION("the second cavity facing outward") {
    const ShellOrientation o = shells_facing_wrong_way(solid({false, false, true}));
    REQUIRE(o.wrong.size() == 1);
    CHECK(o.wrong[0].first_face == 24);
    CHECK(o.wrong[0].faces == 12);
  }
  SECTION("the outer cube inward and the first cavity outward") {
    const ShellOrientation o = shells_facing_wrong_way(solid({true, true, false}));
    CHECK(o.orientable);
    REQUIRE(o.wrong.size() == 2);
    CHECK(o.wrong[0].first_face == 0);
    CHECK(o.wrong[1].first_face == 12);
    CHECK(o.wrong[1].faces == 12);
  }
  SECTION("everything turned") {
    const ShellOrientation o = shells_facing_wrong_way(solid({true, true, true}));
    CHECK(o.wrong.size() == 3);
  }
}
