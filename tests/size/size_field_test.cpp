// The size field h(x): uniform, graded (exact at surface vertices, the
// gradation bound, the cap) and the "sizes vary" rule.
#include <algorithm>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "graded_shell.h"
#include "size/size_field.h"

using tetfront::Point;
using tetfront::SurfaceMesh;
using tetfront::size::SizeField;

namespace {

double distance(const Point& a, const tetfront::Point3& b) {
  return std::sqrt(CGAL::squared_distance(a, Point(b[0], b[1], b[2])));
}

// The definition, by brute force over every vertex.
double brute_force(const SurfaceMesh& s, const std::vector<double>& h_v, double slope,
                   double cap, const Point& x) {
  double best = cap;
  for (std::size_t v = 0; v < s.points.size(); ++v)
    best = std::min(best, h_v[v] + slope * distance(x, s.points[v]));
  return best;
}

}  // namespace

TEST_CASE("size field: uniform is h_E everywhere, scaled by restarts", "[size]") {
  const SizeField f = SizeField::uniform(0.25);
  CHECK(f.is_uniform());
  CHECK(f.at(Point(3, -1, 7)) == 0.25);
  CHECK(f.at_vertex(12) == 0.25);
  CHECK(f.scaled(1.1).at(Point(0, 0, 0)) == 0.25 * 1.1);
}

TEST_CASE("size field: vertex sizes are mean incident edge lengths", "[size]") {
  SurfaceMesh tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  const std::vector<double> h = tetfront::size::vertex_edge_sizes(tet);
  CHECK(h[0] == Approx(1.0));                          // three unit edges
  CHECK(h[1] == Approx((1 + 2 * std::sqrt(2.0)) / 3));  // one unit edge, two diagonals
}

TEST_CASE("size field: graded is the cone minimum, exactly", "[size]") {
  const SurfaceMesh s = tetfront_test::graded_shell_surface(2);
  const std::vector<double> h_v = tetfront::size::vertex_edge_sizes(s);
  REQUIRE(tetfront::size::sizes_vary(s, h_v));
  const double gradation = 1.3, cap = 0.25;  // below the outer sphere's h_v
  const SizeField f = SizeField::graded(s, h_v, gradation, cap);
  REQUIRE_FALSE(f.is_uniform());
  CHECK(f.cap() == cap);
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    const Point p(s.points[v][0], s.points[v][1], s.points[v][2]);
    CHECK(f.at_vertex(int(v)) == Approx(brute_force(s, h_v, gradation - 1, cap, p)));
    CHECK(f.at_vertex(int(v)) <= h_v[v]);
  }
  // Off the surface too, and never above the cap.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-0.55, 0.55);
  int capped = 0;
  for (int i = 0; i < 200; ++i) {
    const Point x(coordinate(random), coordinate(random), coordinate(random));
    const double exact = brute_force(s, h_v, gradation - 1, cap, x);
    CHECK(f.at(x) == Approx(exact));
    CHECK(f.at(x) <= cap);
    capped += f.at(x) == cap;
    // The gradation bound, against the previous point.
    const Point y(coordinate(random), coordinate(random), coordinate(random));
    CHECK(std::abs(f.at(x) - f.at(y)) <= (gradation - 1) * std::sqrt(CGAL::squared_distance(x, y)) + 1e-12);
  }
  CHECK(capped > 0);
  CHECK(capped < 200);
  const Point near_cavity(0.25, 0, 0), near_outside(0.95, 0, 0);
  CHECK(f.at(near_cavity) < f.at(near_outside));
  CHECK(f.scaled(0.9).at(near_cavity) == Approx(0.9 * f.at(near_cavity)));
}

TEST_CASE("size field: sizes vary only past a factor 3 between percentiles", "[size]") {
  SurfaceMesh no_area;  // vertices only: the area weights play no part
  no_area.points.resize(100);
  CHECK_FALSE(tetfront::size::sizes_vary(no_area, std::vector<double>(100, 1.0)));
  std::vector<double> two_sizes(100, 1.0);
  for (int i = 0; i < 50; ++i) two_sizes[i] = 2.9;
  CHECK_FALSE(tetfront::size::sizes_vary(no_area, two_sizes));
  for (int i = 0; i < 50; ++i) two_sizes[i] = 3.1;
  CHECK(tetfront::size::sizes_vary(no_area, two_sizes));
}

TEST_CASE("size field: a coarse box around a fine cavity varies by area", "[size]") {
  // A box of 12 triangles 4 wide around an icosphere cavity of radius 0.5
  // (642 vertices): by count the box's 8 corners are under 2% of the
  // vertices, by area 97% of the surface.
  SurfaceMesh s;
  for (int i = 0; i < 8; ++i) s.points.push_back({i & 1 ? 2.0 : -2.0, i & 2 ? 2.0 : -2.0, i & 4 ? 2.0 : -2.0});
  s.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  tetfront_test::add_icosphere(s, 3, 0.5, true);
  const std::vector<double> h_v = tetfront::size::vertex_edge_sizes(s);
  std::vector<double> sorted = h_v;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  REQUIRE(sorted[n - 1 - n / 20] < 3 * sorted[n / 20]);  // not by count
  CHECK(tetfront::size::sizes_vary(s, h_v));
  // A lone icosphere: alike by count and by area.
  SurfaceMesh sphere;
  tetfront_test::add_icosphere(sphere, 3, 0.5, false);
  CHECK_FALSE(tetfront::size::sizes_vary(sphere, tetfront::size::vertex_edge_sizes(sphere)));
}
