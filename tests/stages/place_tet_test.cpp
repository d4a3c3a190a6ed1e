// could_be_candidate: the test that ranks a face's nodes and decides whether
// a new node wakes a rejected face (retry filter), so both see the same set.
#include <catch2/catch.hpp>

#include "quality/tet_metrics.h"
#include "stages/place_tet.h"

using tetfront::Point;
using tetfront::front::SearchSphere;
using tetfront::quality::SigmaMinThreshold;
using tetfront::stages::could_be_candidate;

TEST_CASE("could_be_candidate: sphere, side and Q1", "[stages][place_tet]") {
  // Base face (a, b, c) with the unmeshed side z > 0.
  const Point a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  REQUIRE(CGAL::orientation(a, b, c, Point(0.3, 0.3, 1)) == CGAL::POSITIVE);
  const SearchSphere sphere{Point(0.33, 0.33, 0.8), 1.0, 0.3};
  const SigmaMinThreshold q1(sphere.min_quality);
  CHECK(could_be_candidate(a, b, c, sphere, q1, Point(0.33, 0.33, 0.8)));
  SECTION("outside the sphere") {
    CHECK_FALSE(could_be_candidate(a, b, c, sphere, q1, Point(0.33, 0.33, 2.0)));
  }
  SECTION("on the meshed side, or in the face's plane (exactly)") {
    CHECK_FALSE(could_be_candidate(a, b, c, sphere, q1, Point(0.33, 0.33, -0.5)));
    CHECK_FALSE(could_be_candidate(a, b, c, sphere, q1, Point(0.5, 0.5, 0)));
  }
  SECTION("inside and above, but a flat tet that fails Q1") {
    const Point flat(0.7, 0.7, 0.01);
    REQUIRE((flat - sphere.centre).squared_length() <= sphere.radius_sq());
    CHECK_FALSE(could_be_candidate(a, b, c, sphere, q1, flat));
    CHECK(could_be_candidate(a, b, c, sphere, SigmaMinThreshold(1e-6), flat));
  }
}
