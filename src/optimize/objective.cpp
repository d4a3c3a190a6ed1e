#include "optimize/objective.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace tetfront::optimize {
namespace {

// sin² of the regular tet's dihedral angle acos(1/3).
constexpr double kRegularDihedralSine2 = 8.0 / 9.0;

struct Vec {
  double x, y, z;
};

Vec operator-(const Point& p, const Point& q) { return {p.x() - q.x(), p.y() - q.y(), p.z() - q.z()}; }
Vec cross(const Vec& u, const Vec& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
double dot(const Vec& u, const Vec& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }

}  // namespace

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

TetShape tet_shape(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Vec ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
  const double six_volume = dot(ab, cross(ac, ad));
  if (!(six_volume > 0)) return TetShape{};
  // Squares of twice the face areas; face k is opposite vertex k.
  const double area2[4] = {dot(cross(bc, bd), cross(bc, bd)), dot(cross(ac, ad), cross(ac, ad)),
                           dot(cross(ab, ad), cross(ab, ad)), dot(cross(ab, ac), cross(ab, ac))};
  const double len2[6] = {dot(ab, ab), dot(ac, ac), dot(ad, ad),
                          dot(bc, bc), dot(bd, bd), dot(cd, cd)};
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
  return TetShape{eta, std::min(eta, std::sqrt(min_sine2 / kRegularDihedralSine2))};
}

}  // namespace tetfront::optimize
