// The face normal (numerics/face_normal.h): the double cross product where
// it is a normal double, the exact one where it cancels or underflows.
#include "numerics/face_normal.h"

#include <catch2/catch.hpp>
#include <cmath>

using tetfront::Point;
using tetfront::Vector;
using tetfront::numerics::face_normal;
using tetfront::numerics::unit_face_normal;

namespace {

// Whether a point one unit along n from the centroid is on the positive side.
bool points_to_positive_side(const Point& a, const Point& b, const Point& c, const Vector& n) {
  const Point above = CGAL::centroid(a, b, c) + n / std::sqrt(n.squared_length());
  return CGAL::orientation(a, b, c, above) == CGAL::POSITIVE;
}

// From the front of plate_4x4x0.2_two_layers (bench/hard_surfaces.py): a point
// a few ulps off segment (0,3,0)-(0.4,2.5,0.2): the double cross product
// cancels to exactly zero.
const Point kNeedleA(0, 3, 0), kNeedleB(0.40000000000000002, 2.5, 0.20000000000000001),
    kNeedleC(0.20000000162252862, 2.7499999979718392, 0.10000000081126431);

}  // namespace

TEST_CASE("face normal: an ordinary face keeps its double cross product", "[numerics]") {
  const Point a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK(face_normal(a, b, c) == Vector(0, 0, 1));
  CHECK(face_normal(a, c, b) == Vector(0, 0, -1));
  const Vector u = unit_face_normal(Point(0, 0, 0), Point(2, 0, 0), Point(0, 0, 3));
  CHECK(u == Vector(0, -1, 0));
}

TEST_CASE("face normal: a needle whose double cross product cancels gets the exact one",
          "[numerics]") {
  REQUIRE(CGAL::cross_product(kNeedleB - kNeedleA, kNeedleC - kNeedleA).squared_length() == 0);
  REQUIRE_FALSE(CGAL::collinear(kNeedleA, kNeedleB, kNeedleC));  // exactly a triangle
  const Vector n = face_normal(kNeedleA, kNeedleB, kNeedleC);
  CHECK(std::max({std::abs(n.x()), std::abs(n.y()), std::abs(n.z())}) == 1.0);
  CHECK(points_to_positive_side(kNeedleA, kNeedleB, kNeedleC, n));
  const Vector reversed = face_normal(kNeedleA, kNeedleC, kNeedleB);
  CHECK(points_to_positive_side(kNeedleA, kNeedleC, kNeedleB, reversed));
  const Vector u = unit_face_normal(kNeedleA, kNeedleB, kNeedleC);
  CHECK(std::abs(u.squared_length() - 1.0) < 1e-12);
  // The normal is perpendicular to the needle's long edge.
  const Vector edge = kNeedleB - kNeedleA;
  CHECK(std::abs(u * edge) < 1e-6 * std::sqrt(edge.squared_length()));
}

TEST_CASE("face normal: a face too small for the double cross product", "[numerics]") {
  const double s = 1e-160;  // squared lengths of 1e-640 underflow to zero
  const Point a(0, 0, 0), b(s, 0, 0), c(0, s, s);
  REQUIRE(CGAL::cross_product(b - a, c - a).squared_length() == 0);
  const Vector n = face_normal(a, b, c);
  CHECK(n == Vector(0, -1, 1));
  CHECK(CGAL::orientation(a, b, c, Point(0, -s, s)) == CGAL::POSITIVE);
}

TEST_CASE("face normal: an exactly collinear triangle has none", "[numerics]") {
  const Point a(0, 0, 0), b(1, 1, 1), c(2, 2, 2);
  CHECK(face_normal(a, b, c) == Vector(0, 0, 0));
  CHECK(std::isnan(unit_face_normal(a, b, c).x()));
}
