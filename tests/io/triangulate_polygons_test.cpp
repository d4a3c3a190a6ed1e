// Polygon faces split into triangles of their corners (--triangulate):
// convex, concave, tilted, with corners in line; what cannot be split.
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "io/triangulate_polygons.h"
#include "io/validate_surface.h"
#include "test_support.h"
#include "tetfront/result.h"

namespace io = tetfront::io;
using tetfront::Point3;

namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

// One polygon face of the given corners, on line 7, marker 4.
io::Soup polygon(const std::vector<Point3>& corners) {
  io::Soup soup;
  soup.points = corners;
  soup.point_lines.assign(corners.size(), 0);
  io::SoupFace face;
  face.line = 7;
  for (long long i = 0; i < static_cast<long long>(corners.size()); ++i) face.vertices.push_back(i);
  soup.faces.push_back(face);
  soup.face_markers = {4};
  return soup;
}

// A point of the plane z = x + 2 y (tilted: no coordinate plane holds it).
Point3 tilted(double x, double y) { return {x, y, x + 2 * y}; }

Exact::Point_3 exact(const Point3& p) { return {p[0], p[1], p[2]}; }

// The triangles' vector areas, exactly: each must be a positive multiple of
// the polygon's normal, and they must add up to the polygon's (which then
// they tile, as none overlaps another: see no_corner_inside).
void check_tiles(const io::Soup& soup, const std::vector<Point3>& corners) {
  Exact::Vector_3 whole(0, 0, 0), sum(0, 0, 0);
  const Exact::Point_3 o = exact(corners[0]);
  for (std::size_t i = 1; i + 1 < corners.size(); ++i)
    whole = whole + CGAL::cross_product(exact(corners[i]) - o, exact(corners[i + 1]) - o);
  for (const io::SoupFace& f : soup.faces) {
    REQUIRE(f.vertices.size() == 3);
    const Exact::Point_3 a = exact(soup.points[f.vertices[0]]), b = exact(soup.points[f.vertices[1]]),
                         c = exact(soup.points[f.vertices[2]]);
    const Exact::Vector_3 n = CGAL::cross_product(b - a, c - a);
    CHECK(n * whole > 0);                                     // same turn as the polygon
    CHECK(CGAL::cross_product(n, whole) == CGAL::NULL_VECTOR);  // in its plane
    sum = sum + n;
  }
  CHECK(sum == whole);
}

std::string error_of(io::Soup soup) {
  try {
    io::triangulate_polygons(soup, "p.off");
  } catch (const tetfront::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a convex quad gives two triangles, line and marker kept", "[io][triangulate]") {
  const std::vector<Point3> quad = {tilted(0, 0), tilted(1, 0), tilted(1, 1), tilted(0, 1)};
  io::Soup soup = polygon(quad);
  const io::PolygonSplit split = io::triangulate_polygons(soup, "p.off");
  CHECK(split.polygons == 1);
  CHECK(split.triangles == 2);
  CHECK(split.not_planar == 0);
  REQUIRE(soup.faces.size() == 2);
  CHECK(soup.face_markers == std::vector<int>{4, 4});
  CHECK(soup.faces[0].line == 7);
  CHECK(soup.faces[1].line == 7);
  check_tiles(soup, quad);
}

TEST_CASE("concave polygons and corners in line", "[io][triangulate]") {
  SECTION("an L of six corners, tilted: four triangles that tile it") {
    const std::vector<Point3> l = {tilted(0, 0), tilted(2, 0), tilted(2, 1),
                                   tilted(1, 1), tilted(1, 2), tilted(0, 2)};
    io::Soup soup = polygon(l);
    CHECK(io::triangulate_polygons(soup, "p.off").triangles == 4);
    check_tiles(soup, l);
  }
  SECTION("a square with a corner in the middle of each side uses every corner") {
    const std::vector<Point3> s = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                   {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}};
    io::Soup soup = polygon(s);
    CHECK(io::triangulate_polygons(soup, "p.off").triangles == 6);
    check_tiles(soup, s);  // no triangle is flat: each has a positive area
    std::vector<int> used(s.size(), 0);
    for (const io::SoupFace& f : soup.faces)
      for (long long v : f.vertices) used[v] = 1;
    CHECK(used == std::vector<int>(s.size(), 1));
  }
  SECTION("a comb: its gaps' corners (5, 1), (3, 1), (1, 1) lie on one line") {
    std::vector<Point3> comb = {{0, 0, 0}, {6, 0, 0}};
    for (int i = 6; i >= 0; --i) comb.push_back({double(i), i % 2 ? 1.0 : 3.0, 0});
    io::Soup soup = polygon(comb);
    io::triangulate_polygons(soup, "p.off");
    check_tiles(soup, comb);
  }
}

TEST_CASE("planarity is counted, exactly", "[io][triangulate]") {
  io::Soup soup = polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 1e-300}, {0, 1, 0}});
  CHECK(io::triangulate_polygons(soup, "p.off").not_planar == 1);
}

TEST_CASE("what cannot be split is refused, naming the face and its line", "[io][triangulate]") {
  const std::string bow_tie = error_of(polygon({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}));
  CHECK(bow_tie ==
        "p.off:7: error: face 0 (4 corners) cannot be split into triangles: it is not a simple "
        "polygon in its plane");
  CHECK(error_of(polygon({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}})) ==
        "p.off:7: error: face 0 (4 corners) cannot be split into triangles: it is not a simple "
        "polygon in its plane");
  // Triangles, and faces the validation names (an index out of range), stay.
  io::Soup soup = polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  soup.faces[0].vertices[3] = 9;
  soup.faces.push_back(io::SoupFace{{0, 1, 2}, 8});
  soup.face_markers.push_back(5);
  const io::PolygonSplit split = io::triangulate_polygons(soup, "p.off");
  CHECK(split.polygons == 0);
  CHECK(soup.faces.size() == 2);
  CHECK(soup.faces[0].vertices.size() == 4);
  CHECK(soup.face_markers == std::vector<int>{4, 5});
}

TEST_CASE("the quad cube meshes with --triangulate, and is refused without", "[io][triangulate][cli]") {
  tetfront_test::TempDir dir, scratch("s");
  const std::string off = dir.file("quads.off");
  std::ofstream(off) << "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                        "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const tetfront_test::Run refused =
      tetfront_test::run_cli({"mesh", off, "-o", dir.file("a.mesh"), "-q"}, scratch);
  CHECK(refused.exit_code == 3);
  CHECK_THAT(refused.err, Catch::Matchers::Contains(
                              "quads.off:11: error: non-triangular face (4 vertices) at face 0: only "
                              "triangles are supported (tetfront mesh --triangulate splits polygons)"));
  const tetfront_test::Run split =
      tetfront_test::run_cli({"mesh", off, "-o", dir.file("b.mesh"), "-q", "--triangulate"}, scratch);
  INFO(split.out << split.err);
  CHECK(split.exit_code == 0);
  CHECK_THAT(split.out, Catch::Matchers::Contains(
                            "triangulate: 6 polygons split into 12 triangles (0 with corners off "
                            "their plane)"));
  CHECK_THAT(split.out, Catch::Matchers::Contains("certified"));
}
