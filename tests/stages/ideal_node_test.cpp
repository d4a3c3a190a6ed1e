// The ideal node P_ideal of a base face (stages/ideal_node.h).
#include "stages/ideal_node.h"

#include <catch2/catch.hpp>
#include <cmath>

using tetfront::Point;
using tetfront::stages::ideal_node;
using tetfront::stages::IdealNode;

TEST_CASE("ideal node: an equilateral face of edge h_E gets the regular tet's apex",
          "[stages][ideal_node]") {
  const double h = 0.25;
  const Point a(0, 0, 0), b(h, 0, 0), c(h / 2, h * std::sqrt(3.0) / 2, 0);
  const IdealNode node = ideal_node(a, b, c, h);
  CHECK(node.target_length == Approx(h));
  CHECK(node.height == Approx(h * std::sqrt(2.0 / 3.0)));
  CHECK(node.point.z() > 0);  // orientation(a, b, c, ·) is positive above
  for (const Point& p : {a, b, c})
    CHECK(std::sqrt(CGAL::squared_distance(node.point, p)) == Approx(h));
  CHECK(node.search_radius == Approx(h));
}

TEST_CASE("ideal node: a needle face whose double normal cancels stays finite",
          "[stages][ideal_node]") {
  // From plate_4x4x0.2_two_layers's front (bench/hard_surfaces.py): c a few
  // ulps off segment ab. Its NaN node once made a NaN search sphere (see the
  // retry filter's test).
  const Point a(0, 3, 0), b(0.40000000000000002, 2.5, 0.20000000000000001),
      c(0.20000000162252862, 2.7499999979718392, 0.10000000081126431);
  const IdealNode node = ideal_node(a, b, c, 0.336926);
  REQUIRE(tetfront::is_finite(node.point));
  CHECK(std::isfinite(node.search_radius));
  CHECK(node.height > 0);
  CHECK(CGAL::orientation(a, b, c, node.point) == CGAL::POSITIVE);
  const IdealNode flipped = ideal_node(a, c, b, 0.336926);
  REQUIRE(tetfront::is_finite(flipped.point));
  CHECK(CGAL::orientation(a, c, b, flipped.point) == CGAL::POSITIVE);
}
