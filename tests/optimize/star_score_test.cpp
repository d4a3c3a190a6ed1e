// StarScore scores a vertex's star at other positions exactly as
// score_with_vertex_at does on the same tets, and the change stamps of
// TetComplex say which stars changed since a given moment.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "optimize/move_score.h"
#include "optimize/star_score.h"
#include "optimize/tet_complex.h"
#include "quality/tet_metrics.h"

using namespace tetfront;
using optimize::TetComplex;

namespace {

// A centre vertex 6 inside an octahedron, coned to its eight faces, with the
// tets' vertex order varied so that the centre takes every position.
TetMesh octahedron_star(const Point3& centre = {0.1, 0.2, 0.1}) {
  TetMesh m;
  m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, centre};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  auto pt = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  int k = 0;
  for (const auto& f : faces) {
    Tet t = {f[0], f[1], f[2], 6};
    std::swap(t[k % 4], t[3]);  // the centre at position k % 4
    ++k;
    if (CGAL::orientation(pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])) != CGAL::POSITIVE)
      std::swap(t[(k % 4 + 1) % 4], t[(k % 4 + 2) % 4]);
    m.tets.push_back(t);
  }
  return m;
}

std::vector<Tet> star_of(const TetComplex& m, int v) {
  std::vector<Tet> tets;
  for (int t : m.tets_around(v)) tets.push_back(m.tet(t));
  return tets;
}

}  // namespace

TEST_CASE("StarScore agrees with score_with_vertex_at", "[optimize]") {
  const TetComplex m(octahedron_star(), 6);
  for (int t = 0; t < m.tet_slots(); ++t) REQUIRE(m.objective(t) > 0);
  const optimize::StarScore star(m, 6);
  const std::vector<Tet> tets = star_of(m, 6);
  // Inside, near a face, on a face's plane, and outside the octahedron.
  for (const Point& x : {Point(0, 0, 0), Point(0.3, -0.2, 0.25), Point(0.3, 0.3, 0.4),
                         Point(0.5, 0.5, 0.0), Point(1.5, 0, 0)}) {
    CAPTURE(x);
    const optimize::TetsScore a = star.at(x, -1.0);
    const optimize::TetsScore b = optimize::score_with_vertex_at(m, tets, 6, x);
    REQUIRE(a.valid == b.valid);
    if (!a.valid) continue;
    CHECK(a.worst == Approx(b.worst).epsilon(1e-12));
    CHECK(a.eta_sum == Approx(b.eta_sum).epsilon(1e-12));
  }
  CHECK_FALSE(star.at(Point(1.5, 0, 0), -1.0).valid);  // inverted tets
  CHECK(star.at(Point(0, 0, 0), -1.0).valid);
}

TEST_CASE("StarScore stops below the floor", "[optimize]") {
  // The mesh starts flatter, so its η floor admits the flat tet.
  const TetComplex m(octahedron_star({0.3, 0.3, 0.39}), 6);
  const optimize::StarScore star(m, 6);
  const Point near_face(0.3, 0.3, 0.38);  // valid, with a flat tet
  const optimize::TetsScore s = star.at(near_face, -1.0);
  REQUIRE(s.valid);
  CHECK_FALSE(star.at(near_face, s.worst + 1e-6).valid);
  CHECK(star.at(near_face, s.worst - 1e-6).valid);
}

TEST_CASE("no move makes a tet below the mesh's starting worst η", "[optimize]") {
  const TetComplex m(octahedron_star(), 6);
  double worst_eta = 2;
  for (int t = 0; t < m.tet_slots(); ++t) worst_eta = std::min(worst_eta, m.eta(t));
  CHECK(m.floor().eta == worst_eta);
  // The sine floor is that of the mesh's smallest dihedral angle.
  double smallest = 180;
  for (int t = 0; t < m.tet_slots(); ++t) {
    const Tet& v = m.tet(t);
    for (double a : quality::dihedral_angles_deg(m.point(v[0]), m.point(v[1]), m.point(v[2]),
                                                 m.point(v[3])))
      smallest = std::min(smallest, a);
  }
  CHECK(m.floor().sine ==
        Approx(std::sin(smallest * M_PI / 180) / std::sin(std::acos(1.0 / 3))).epsilon(1e-12));
  const Point near_face(0.3, 0.3, 0.38);  // a tet flatter than any of the mesh's
  const optimize::TetsScore flat = optimize::score_with_vertex_at(
      TetComplex(octahedron_star({0.3, 0.3, 0.39}), 6), star_of(m, 6), 6, near_face);
  REQUIRE(flat.valid);  // positive, and allowed where the mesh started that flat
  CHECK_FALSE(optimize::StarScore(m, 6).at(near_face, -1.0).valid);
  CHECK_FALSE(optimize::score_with_vertex_at(m, star_of(m, 6), 6, near_face).valid);
  CHECK(optimize::StarScore(m, 6).at(Point(0, 0, 0), -1.0).valid);
}

TEST_CASE("change stamps: a noticed move changes its star, an unnoticed one not",
          "[optimize]") {
  TetComplex m(octahedron_star(), 6);
  const long start = m.changes();
  m.move_vertex(6, Point(0.05, 0.1, 0.05), false);
  CHECK(m.changes() == start);
  for (int v = 0; v < m.vertex_count(); ++v) CHECK(m.changed_at(v) <= start);
  CHECK(m.point(6) == Point(0.05, 0.1, 0.05));  // moved all the same, shapes refreshed
  const optimize::TetsScore s = optimize::score_with_vertex_at(m, star_of(m, 6), -1, Point());
  double worst = 2;
  for (int t : m.tets_around(6)) worst = std::min(worst, m.objective(t));
  CHECK(worst == s.worst);
  m.move_vertex(6, Point(0, 0, 0));
  CHECK(m.changes() > start);
  for (int v = 0; v < m.vertex_count(); ++v) CHECK(m.changed_at(v) > start);
}
