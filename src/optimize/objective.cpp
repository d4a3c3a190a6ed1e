#include "optimize/objective.h"

#include <algorithm>
#include <cmath>

namespace tetfront::optimize {
namespace {

// sin of the regular tet's dihedral angle acos(1/3).
const double kRegularDihedralSine = std::sqrt(8.0) / 3.0;

}  // namespace

TetShape tet_shape(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Vector ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
  const double six_volume = CGAL::scalar_product(ab, CGAL::cross_product(ac, ad));
  if (!(six_volume > 0)) return TetShape{};
  // Twice the face areas; face k is opposite vertex k.
  const double area2[4] = {std::sqrt(CGAL::cross_product(bc, bd).squared_length()),
                           std::sqrt(CGAL::cross_product(ac, ad).squared_length()),
                           std::sqrt(CGAL::cross_product(ab, ad).squared_length()),
                           std::sqrt(CGAL::cross_product(ab, ac).squared_length())};
  const double len2[6] = {ab.squared_length(), ac.squared_length(), ad.squared_length(),
                          bc.squared_length(), bd.squared_length(), cd.squared_length()};
  // Edge e = (i, j) lies between the faces opposite its two other vertices:
  // sin θ_e = 3 V |e| / (2 A_k A_l) = six_volume |e| / (area2_k area2_l).
  const int other[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
  double min_sine = 1.0;
  double sum_len2 = 0;
  for (int e = 0; e < 6; ++e) {
    sum_len2 += len2[e];
    const double sine = six_volume * std::sqrt(len2[e]) / (area2[other[e][0]] * area2[other[e][1]]);
    min_sine = std::min(min_sine, sine);
  }
  const double volume = six_volume / 6.0;
  const double eta = std::min(1.0, 12.0 * std::cbrt(9.0 * volume * volume) / sum_len2);
  return TetShape{eta, std::min(eta, min_sine / kRegularDihedralSine)};
}

}  // namespace tetfront::optimize
