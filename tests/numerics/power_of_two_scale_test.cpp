// Which point sets are scaled, and by what (numerics/power_of_two_scale.h).
#include "numerics/power_of_two_scale.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using tetfront::Point3;
using tetfront::numerics::normalising_exponent;

namespace {

// The corners of the cube [0, side]^3.
std::vector<Point3> cube(double side) {
  std::vector<Point3> points;
  for (int v = 0; v < 8; ++v)
    points.push_back({side * (v & 1), side * ((v >> 1) & 1), side * (v >> 2)});
  return points;
}

}  // namespace

TEST_CASE("power of two scale: inside the unscaled range, none", "[numerics]") {
  CHECK(normalising_exponent(cube(1.0)) == 0);
  CHECK(normalising_exponent(cube(std::ldexp(1.0, 31))) == 0);
  CHECK(normalising_exponent(cube(std::ldexp(1.0, -31))) == 0);
  CHECK(normalising_exponent(cube(1e9)) == 0);
  CHECK(normalising_exponent(cube(1e-9)) == 0);
}

TEST_CASE("power of two scale: outside it, an even k to a side in [1, 4)", "[numerics]") {
  CHECK(normalising_exponent(cube(std::ldexp(1.0, 32))) == -32);
  CHECK(normalising_exponent(cube(std::ldexp(1.0, 40))) == -40);
  CHECK(normalising_exponent(cube(std::ldexp(1.0, -41))) == 42);  // side 2
  CHECK(normalising_exponent(cube(std::ldexp(1.0, 41))) == -40);  // side 2
  for (double side : {1e300, 1e-300, 3e-20, 7e15, 5e-320}) {
    INFO("side " << side);
    const int k = normalising_exponent(cube(side));
    CHECK(k % 2 == 0);
    CHECK(std::ldexp(side, k) >= 1.0);
    CHECK(std::ldexp(side, k) < 4.0);
  }
}

TEST_CASE("power of two scale: none when it would round or there is no extent",
          "[numerics]") {
  std::vector<Point3> points = cube(std::ldexp(1.0, 200));
  points[0] = {std::ldexp(1.0, -900), 0.0, 0.0};  // times 2^-200: subnormal
  CHECK(normalising_exponent(points) == 0);
  CHECK(normalising_exponent(std::vector<Point3>(4, Point3{1e200, 1e200, 1e200})) == 0);
  CHECK(normalising_exponent({}) == 0);
}

TEST_CASE("power of two scale: scale_points is exact both ways", "[numerics]") {
  std::vector<Point3> points = {{0.1, -3.7e-5, 12345.678}, {1e-300, 5e-324, -1e300}};
  const std::vector<Point3> original = points;
  tetfront::numerics::scale_points(points, 20);
  CHECK(points[0][0] == 0.1 * 1048576.0);
  tetfront::numerics::scale_points(points, -20);
  CHECK(points == original);
}
