#include "quality/tet_metrics.h"

#include <algorithm>
#include <cmath>

namespace tetfront::quality {
namespace {

// Solid angle of the regular tetrahedron: acos(23/27).
const double kRegularSolidAngle = std::acos(23.0 / 27.0);

double solid_angle_at(const Vector& a, const Vector& b, const Vector& c) {
  const double la = std::sqrt(a.squared_length());
  const double lb = std::sqrt(b.squared_length());
  const double lc = std::sqrt(c.squared_length());
  const double triple = std::abs(CGAL::scalar_product(a, CGAL::cross_product(b, c)));
  const double denom = la * lb * lc + CGAL::scalar_product(a, b) * lc +
                       CGAL::scalar_product(a, c) * lb + CGAL::scalar_product(b, c) * la;
  double omega = 2.0 * std::atan2(triple, denom);
  if (omega < 0) omega += 2.0 * M_PI;
  return omega;
}

// tan(Ω_i / 2) = 6V / D_i at each vertex i (Van Oosterom & Strackee) has the
// same numerator at all four, so the smallest angle is at the largest D_i:
// one atan2 and six edge lengths instead of four and twelve (Q1 ranks every
// node of every search sphere with this).
double largest_denominator(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Vector ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
  const double lab = std::sqrt(ab * ab), lac = std::sqrt(ac * ac), lad = std::sqrt(ad * ad);
  const double lbc = std::sqrt(bc * bc), lbd = std::sqrt(bd * bd), lcd = std::sqrt(cd * cd);
  const double at_a = lab * lac * lad + (ab * ac) * lad + (ab * ad) * lac + (ac * ad) * lab;
  const double at_b = lab * lbc * lbd - (ab * bc) * lbd - (ab * bd) * lbc + (bc * bd) * lab;
  const double at_c = lac * lbc * lcd + (ac * bc) * lcd - (ac * cd) * lbc - (bc * cd) * lac;
  const double at_d = lad * lbd * lcd + (ad * bd) * lcd + (ad * cd) * lbd + (bd * cd) * lad;
  return std::max({at_a, at_b, at_c, at_d});
}

}  // namespace

double signed_volume(const Point& a, const Point& b, const Point& c, const Point& d) {
  return CGAL::scalar_product(b - a, CGAL::cross_product(c - a, d - a)) / 6.0;
}

std::array<double, 4> solid_angles(const Point& a, const Point& b, const Point& c,
                                   const Point& d) {
  return {solid_angle_at(b - a, c - a, d - a), solid_angle_at(a - b, c - b, d - b),
          solid_angle_at(a - c, b - c, d - c), solid_angle_at(a - d, b - d, c - d)};
}

double sigma_min(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double volume = signed_volume(a, b, c, d);
  if (volume <= 0) return 0.0;
  return 2.0 * std::atan2(6.0 * volume, largest_denominator(a, b, c, d)) / kRegularSolidAngle;
}

SigmaMinThreshold::SigmaMinThreshold(double q)
    : q_(q), tan_half_(std::tan(std::clamp(q, 0.0, 1.0) * kRegularSolidAngle / 2)) {}

bool SigmaMinThreshold::reached_by(const Point& a, const Point& b, const Point& c,
                                   const Point& d) const {
  const double volume = signed_volume(a, b, c, d);
  if (volume <= 0) return q_ <= 0;  // as sigma_min: 0
  const double largest = largest_denominator(a, b, c, d);
  return largest <= 0 || 6.0 * volume >= largest * tan_half_;
}

double radius_ratio(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double volume = std::abs(signed_volume(a, b, c, d));
  if (volume == 0) return 0.0;
  auto area = [](const Point& p, const Point& q, const Point& r) {
    return 0.5 * std::sqrt(CGAL::cross_product(q - p, r - p).squared_length());
  };
  const double total_area = area(b, c, d) + area(a, c, d) + area(a, b, d) + area(a, b, c);
  const double inradius = 3.0 * volume / total_area;
  // Circumradius R = sqrt((aA+bB+cC)(aA+bB-cC)(aA-bB+cC)(-aA+bB+cC)) / (24 V),
  // with products of opposite edge lengths.
  const double p1 = std::sqrt((a - b).squared_length() * (c - d).squared_length());
  const double p2 = std::sqrt((a - c).squared_length() * (b - d).squared_length());
  const double p3 = std::sqrt((a - d).squared_length() * (b - c).squared_length());
  const double s = (p1 + p2 + p3) * (p1 + p2 - p3) * (p1 - p2 + p3) * (-p1 + p2 + p3);
  const double circumradius = std::sqrt(std::max(s, 0.0)) / (24.0 * volume);
  if (!(circumradius > 0)) return 0.0;
  return std::min(1.0, 3.0 * inradius / circumradius);
}

double mean_ratio(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double volume = std::abs(signed_volume(a, b, c, d));
  const double sum_sq = (a - b).squared_length() + (a - c).squared_length() +
                        (a - d).squared_length() + (b - c).squared_length() +
                        (b - d).squared_length() + (c - d).squared_length();
  if (volume == 0 || sum_sq == 0) return 0.0;
  return std::min(1.0, 12.0 * std::cbrt(9.0 * volume * volume) / sum_sq);
}

double best_mean_ratio_on_triangle(const Point& a, const Point& b, const Point& c) {
  const double area = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) / 2.0;
  const double sum_sq =
      (a - b).squared_length() + (b - c).squared_length() + (c - a).squared_length();
  if (!(area > 0) || !(sum_sq > 0)) return 0.0;
  const double height = std::sqrt(2.0 * sum_sq / 9.0);
  return std::min(1.0, 6.0 * std::cbrt(area * height * area * height) / sum_sq);
}

std::array<double, 6> dihedral_angles_deg(const Point& a, const Point& b, const Point& c,
                                          const Point& d) {
  const Point p[4] = {a, b, c, d};
  // Edge (i,j); the two faces meeting there contain the other vertices k, l.
  const int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                           {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  std::array<double, 6> angles{};
  for (int e = 0; e < 6; ++e) {
    const Point& pi = p[edges[e][0]];
    const Point& pj = p[edges[e][1]];
    const Vector axis = pj - pi;
    const double axis_sq = axis.squared_length();
    // Components of the two wing vertices orthogonal to the edge.
    Vector u = p[edges[e][2]] - pi;
    Vector v = p[edges[e][3]] - pi;
    if (axis_sq > 0) {
      u = u - (CGAL::scalar_product(u, axis) / axis_sq) * axis;
      v = v - (CGAL::scalar_product(v, axis) / axis_sq) * axis;
    }
    const double norm = std::sqrt(u.squared_length() * v.squared_length());
    const double cosine = norm > 0 ? CGAL::scalar_product(u, v) / norm : 1.0;
    angles[e] = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI;
  }
  return angles;
}

}  // namespace tetfront::quality
