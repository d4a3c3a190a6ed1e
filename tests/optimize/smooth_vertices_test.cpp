// Smoothing moves only free vertices, keeps every tet positive, and raises
// the worst tet of a distorted star.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <utility>

#include "optimize/complex_support.h"
#include "optimize/smooth_vertices.h"
#include "optimize/tet_complex.h"

using namespace tetfront;
using optimize::TetComplex;
using tetfront_test::worst_objective;

namespace {

// An octahedron around a centre vertex 6: eight tets, each a face of the
// octahedron coned to the centre.
TetMesh octahedron_star(const Point3& centre) {
  TetMesh m;
  m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, centre};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  auto pt = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  for (const auto& f : faces) {
    Tet t = {f[0], f[1], f[2], 6};
    if (CGAL::orientation(pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])) != CGAL::POSITIVE)
      std::swap(t[0], t[1]);
    m.tets.push_back(t);
  }
  return m;
}

}  // namespace

TEST_CASE("a displaced centre moves back towards the middle", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 6);
  for (int t = 0; t < 8; ++t)
    REQUIRE(CGAL::orientation(m.point(m.tet(t)[0]), m.point(m.tet(t)[1]), m.point(m.tet(t)[2]),
                              m.point(m.tet(t)[3])) == CGAL::POSITIVE);
  const double before = worst_objective(m);
  const Point fixed_before = m.point(0);
  optimize::Smoother smoother(m);
  for (int sweep = 0; sweep < 10; ++sweep) smoother.sweep(m);
  CHECK(worst_objective(m) > before);
  const double centred = worst_objective(TetComplex(octahedron_star({0, 0, 0}), 7));  // the optimum
  CHECK(worst_objective(m) > centred - 1e-3);
  CHECK(std::sqrt((m.point(6) - CGAL::ORIGIN).squared_length()) < 0.05);
  for (int t = 0; t < 8; ++t)
    CHECK(CGAL::orientation(m.point(m.tet(t)[0]), m.point(m.tet(t)[1]), m.point(m.tet(t)[2]),
                            m.point(m.tet(t)[3])) == CGAL::POSITIVE);
  CHECK(std::memcmp(&fixed_before, &m.point(0), sizeof(Point)) == 0);
}

TEST_CASE("fixed vertices never move", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 7);  // all fixed
  optimize::Smoother smoother(m);
  CHECK(smoother.sweep(m) == 0);
  CHECK(m.point(6) == Point(0.4, 0.25, -0.15));
}

TEST_CASE("a sweep revisits only the vertices whose star changed", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 6);
  optimize::Smoother smoother(m);
  int sweeps = 0;
  while (smoother.sweep(m) > 0) REQUIRE(++sweeps < 50);
  const Point settled = m.point(6);
  const Point displaced(0.4, 0.25, -0.15);
  // An unnoticed move changes no star: the centre is not visited again.
  m.move_vertex(6, displaced, false);
  CHECK(smoother.sweep(m) == 0);
  CHECK(m.point(6) == displaced);
  // A noticed one does: the centre is visited and moves back.
  m.move_vertex(6, displaced);
  CHECK(smoother.sweep(m) == 1);
  CHECK((m.point(6) - settled).squared_length() < (displaced - settled).squared_length());
}
