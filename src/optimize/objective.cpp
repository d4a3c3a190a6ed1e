#include "optimize/objective.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace tetfront::optimize {
namespace {

// sin² of the regular tet's dihedral angle acos(1/3).
constexpr double kRegularDihedralSine2 = 8.0 / 9.0;

}  // namespace

double dihedral_sine_ratio(double angle) {
  return std::sin(angle) / std::sqrt(kRegularDihedralSine2);
}

double positive_cbrt(double x) {
  // std::cbrt was a fifth of the optimiser's time. A bit-level first guess
  // (within about 4%) and two Halley steps, each cubing the relative error,
  // come within 1e-13 of it: ample for ranking shapes.
  if (!(x >= 1e-300 && x <= 1e300)) return std::cbrt(x);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2a9f7893782da1ceULL;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y;
}

TetShape shape_of(double six_volume, const double area2[4], const double len2[6]) {
  if (!(six_volume > 0)) return TetShape{};
  // Edge e = (i, j) lies between the faces opposite its two other vertices:
  // sin θ_e = six_volume |e| / (2A_k 2A_l); compared squared, one root at the end.
  const int other[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
  double min_ratio = len2[0] / (area2[other[0][0]] * area2[other[0][1]]);
  double sum_len2 = len2[0];
  for (int e = 1; e < 6; ++e) {
    sum_len2 += len2[e];
    min_ratio = std::min(min_ratio, len2[e] / (area2[other[e][0]] * area2[other[e][1]]));
  }
  const double min_sine2 = std::min(1.0, six_volume * six_volume * min_ratio);
  // η = 12 (3V)^(2/3) / Σ|e|² with 3V = six_volume / 2.
  const double eta = std::min(1.0, 12.0 * positive_cbrt(0.25 * six_volume * six_volume) / sum_len2);
  const double sine = std::sqrt(min_sine2 / kRegularDihedralSine2);
  return TetShape{eta, sine, std::min(eta, sine)};
}

TetShape tet_shape(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Vector ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
  const double six_volume = ab * CGAL::cross_product(ac, ad);
  if (!(six_volume > 0)) return TetShape{};
  const double area2[4] = {
      CGAL::cross_product(bc, bd).squared_length(), CGAL::cross_product(ac, ad).squared_length(),
      CGAL::cross_product(ab, ad).squared_length(), CGAL::cross_product(ab, ac).squared_length()};
  const double len2[6] = {ab * ab, ac * ac, ad * ad, bc * bc, bd * bd, cd * cd};
  return shape_of(six_volume, area2, len2);
}

}  // namespace tetfront::optimize
