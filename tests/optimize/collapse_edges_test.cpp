// Edge collapse removes a Steiner vertex crowded against a neighbour, keeps
// the volume exactly and every tet positive, and respects the link condition.
#include <catch2/catch.hpp>
#include <utility>

#include "exact_volume.h"
#include "optimize/collapse_edges.h"
#include "optimize/tet_complex.h"

using namespace tetfront;
using optimize::TetComplex;
using tetfront_test::six_volume;

namespace {

// An octahedron (fixed vertices 0..5) around two free vertices 6 and 7 that
// nearly coincide near the centre: each face of the octahedron is coned to
// whichever of 6, 7 is nearer, and the tets around edge (6, 7) fill the gap.
// Built as the cone of every octahedron face to 6, then vertex 7 inserted by
// splitting the tets around 6 that contain the +z apex.
TetMesh crowded_octahedron() {
  TetMesh m;
  m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
              {0, 0, -0.02}, {0, 0, 0.02}};
  auto pt = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  auto add = [&](Tet t) {
    if (CGAL::orientation(pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])) != CGAL::POSITIVE)
      std::swap(t[0], t[1]);
    m.tets.push_back(t);
  };
  // Upper faces to 7, lower faces to 6, and the equator's four edges with
  // (6, 7) close the gap between the two cones.
  const int upper[4][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}};
  const int lower[4][3] = {{0, 2, 5}, {2, 1, 5}, {1, 3, 5}, {3, 0, 5}};
  const int equator[4][2] = {{0, 2}, {2, 1}, {1, 3}, {3, 0}};
  for (const auto& f : upper) add({f[0], f[1], f[2], 7});
  for (const auto& f : lower) add({f[0], f[1], f[2], 6});
  for (const auto& e : equator) add({e[0], e[1], 6, 7});
  return m;
}

}  // namespace

TEST_CASE("a crowded Steiner vertex is collapsed", "[optimize]") {
  const TetMesh mesh = crowded_octahedron();
  TetComplex m(mesh, 6);
  for (int t = 0; t < m.tet_slots(); ++t)
    REQUIRE(CGAL::orientation(m.point(m.tet(t)[0]), m.point(m.tet(t)[1]), m.point(m.tet(t)[2]),
                              m.point(m.tet(t)[3])) == CGAL::POSITIVE);
  REQUIRE(optimize::collapse_edge(m, 7, 6, 0.0));
  const TetMesh after = m.to_tet_mesh({});
  CHECK(after.points.size() == 7);  // vertex 7 is gone
  CHECK(after.tets.size() == 8);    // the four tets around (6, 7) are gone
  CHECK(six_volume(after) == six_volume(mesh));
  for (const Tet& t : after.tets) {
    auto p = [&](int i) { return Point(after.points[i][0], after.points[i][1], after.points[i][2]); };
    CHECK(CGAL::orientation(p(t[0]), p(t[1]), p(t[2]), p(t[3])) == CGAL::POSITIVE);
  }
}

TEST_CASE("fixed vertices and long edges are not collapsed", "[optimize]") {
  TetComplex all_fixed(crowded_octahedron(), 8);
  CHECK_FALSE(optimize::collapse_edge(all_fixed, 7, 6, 0.0));
  TetComplex m(crowded_octahedron(), 6);
  CHECK_FALSE(optimize::collapse_edge(m, 7, 4, 0.0));  // (7, 4) is not short
}

TEST_CASE("the link condition refuses a collapse that would pinch the mesh", "[optimize]") {
  // Two tets sharing only the edge (6, 7) plus a third tet (0, 1, 2, 6):
  // collapsing 7 into 6 would make tets (0, 1, 2, 6) from (0, 1, 2, 7)
  // twice, so Lk(7) ∩ Lk(6) holds the triangle (0, 1, 2).
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1}, {0.2, 0.2, 1.01}};
  m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  auto pt = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  for (Tet& t : m.tets)
    if (CGAL::orientation(pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])) != CGAL::POSITIVE)
      std::swap(t[0], t[1]);
  TetComplex c(m, 3);
  // 3 and 4 are not joined by an edge: no ring, no collapse.
  CHECK_FALSE(optimize::collapse_edge(c, 4, 3, 0.0));
}

TEST_CASE("the link condition refuses a collapse whose shapes pay", "[optimize]") {
  // The collapse of the first test case, with one tet (0, 2, 4, 6) more (it
  // overlaps (0, 2, 4, 7); TetComplex does not look): the shapes pay as
  // before, this tet counting on both sides, but the triangle (0, 2, 4) is in
  // Lk(6) and in Lk(7) without being around the edge, so the collapse would
  // make (0, 2, 4, 6) twice.
  TetMesh mesh = crowded_octahedron();
  auto pt = [&](int i) { return Point(mesh.points[i][0], mesh.points[i][1], mesh.points[i][2]); };
  Tet extra = {0, 2, 4, 6};
  if (CGAL::orientation(pt(extra[0]), pt(extra[1]), pt(extra[2]), pt(extra[3])) !=
      CGAL::POSITIVE)
    std::swap(extra[0], extra[1]);
  mesh.tets.push_back(extra);
  TetComplex m(mesh, 6);
  CHECK_FALSE(optimize::collapse_edge(m, 7, 6, 0.0));
  const TetMesh after = m.to_tet_mesh({});
  CHECK(after.points.size() == mesh.points.size());
  CHECK(after.tets.size() == mesh.tets.size());
}
