#include "numerics/power_of_two_scale.h"

#include <algorithm>
#include <cmath>

namespace tetfront::numerics {
namespace {

// Whether x times 2^k is a double with no rounding.
bool scales_exactly(double x, int k) {
  const double y = std::ldexp(x, k);
  return std::isfinite(y) && std::ldexp(y, -k) == x;
}

}  // namespace

int normalising_exponent(const std::vector<Point3>& points) {
  if (points.empty()) return 0;
  double extent = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const auto [low, high] = std::minmax_element(
        points.begin(), points.end(),
        [axis](const Point3& a, const Point3& b) { return a[axis] < b[axis]; });
    extent = std::max(extent, (*high)[axis] - (*low)[axis]);
  }
  if (!(extent > 0) || !std::isfinite(extent)) return 0;
  const int binary_exponent = std::ilogb(extent);  // extent in [2^e, 2^(e+1))
  if (binary_exponent >= -kUnscaledExponent && binary_exponent <= kUnscaledExponent) return 0;
  int k = -binary_exponent;
  if (k % 2 != 0) k += 1;  // even: square roots scale exactly too
  for (const Point3& p : points)
    for (double x : p)
      if (!scales_exactly(x, k)) return 0;
  return k;
}

void scale_point(Point3& p, int k) {
  for (double& x : p) x = std::ldexp(x, k);
}

void scale_points(std::vector<Point3>& points, int k) {
  for (Point3& p : points) scale_point(p, k);
}

}  // namespace tetfront::numerics
