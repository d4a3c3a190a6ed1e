// The optimiser's objective min(η, normalised min dihedral sine).
#include <catch2/catch.hpp>
#include <cmath>

#include "optimize/objective.h"
#include "quality/tet_metrics.h"

using tetfront::Point;
using tetfront::optimize::tet_shape;

TEST_CASE("objective of the regular tet is 1", "[optimize]") {
  const Point a(1, -1, -1), b(1, 1, 1), c(-1, 1, -1), d(-1, -1, 1);
  REQUIRE(CGAL::orientation(a, b, c, d) == CGAL::POSITIVE);
  const auto s = tet_shape(a, b, c, d);
  CHECK(s.eta == Approx(1.0).epsilon(1e-12));
  CHECK(s.objective == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("objective agrees with the quality module's η and dihedral angles", "[optimize]") {
  const Point a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);  // right corner
  const auto s = tet_shape(a, b, c, d);
  CHECK(s.eta == Approx(tetfront::quality::mean_ratio(a, b, c, d)).epsilon(1e-12));
  double min_sine = 1;
  for (double angle : tetfront::quality::dihedral_angles_deg(a, b, c, d))
    min_sine = std::min(min_sine, std::sin(angle * M_PI / 180.0));
  CHECK(s.objective ==
        Approx(std::min(s.eta, min_sine / (std::sqrt(8.0) / 3.0))).epsilon(1e-9));
}

TEST_CASE("a sliver scores low though its η is moderate", "[optimize]") {
  // Four nearly coplanar points at the corners of a square: dihedral angles
  // near 0 and 180 degrees.
  const Point a(0, 0, 0), b(1, 0, 0.02), c(1, 1, 0), d(0, 1, 0.02);
  const Point p[4] = {a, b, c, d};
  const bool flip = CGAL::orientation(a, b, c, d) != CGAL::POSITIVE;
  const auto s = flip ? tet_shape(p[1], p[0], p[2], p[3]) : tet_shape(a, b, c, d);
  CHECK(s.objective > 0);
  CHECK(s.objective < 0.1);
  CHECK(s.objective <= s.eta);
}

TEST_CASE("inverted and flat tets score -1", "[optimize]") {
  const Point a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  CHECK(tet_shape(b, a, c, d).objective == -1);
  CHECK(tet_shape(a, b, c, Point(0.3, 0.3, 0)).objective == -1);  // coplanar
  CHECK(tet_shape(a, b, c, Point(0.3, 0.3, 0)).eta == -1);
}

TEST_CASE("positive_cbrt matches std::cbrt to 1e-13", "[optimize]") {
  for (double x = 1e-290; x < 1e290; x *= 1.7) {
    CAPTURE(x);
    CHECK(tetfront::optimize::positive_cbrt(x) == Approx(std::cbrt(x)).epsilon(1e-13));
  }
  CHECK(tetfront::optimize::positive_cbrt(27.0) == Approx(3.0).epsilon(1e-13));
  CHECK(tetfront::optimize::positive_cbrt(1e-310) == Approx(std::cbrt(1e-310)).epsilon(1e-15));
}
