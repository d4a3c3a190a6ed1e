#include "quality/distances.h"

#include <algorithm>
#include <cmath>

namespace tetfront::quality {
namespace {

double clamp01(double t) { return std::min(1.0, std::max(0.0, t)); }

// Closest point of triangle abc to p, by Voronoi regions (Ericson, §5.1.5).
Point closest_on_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  const Vector ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab * ap, d2 = ac * ap;
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector bp = p - b;
  const double d3 = ab * bp, d4 = ac * bp;
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vector cp = p - c;
  const double d5 = ab * cp, d6 = ac * cp;
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

}  // namespace

double point_segment_distance(const Point& p, const Point& a, const Point& b) {
  const Vector ab = b - a;
  const double len_sq = ab.squared_length();
  const double t = len_sq > 0 ? clamp01(((p - a) * ab) / len_sq) : 0.0;
  return std::sqrt((p - (a + t * ab)).squared_length());
}

double point_triangle_distance(const Point& p, const Point& a, const Point& b, const Point& c) {
  return std::sqrt((p - closest_on_triangle(p, a, b, c)).squared_length());
}

std::pair<Point, Point> segment_segment_closest_points(const Point& p0, const Point& p1,
                                                       const Point& q0, const Point& q1) {
  const Vector d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1 * d1, e = d2 * d2, f = d2 * r;
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return {p0, q0};
  if (a <= 0) {
    t = clamp01(f / e);
  } else {
    const double c = d1 * r;
    if (e <= 0) {
      s = clamp01(-c / a);
    } else {
      const double b = d1 * d2, denom = a * e - b * b;
      s = denom > 0 ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  return {p0 + s * d1, q0 + t * d2};
}

double segment_segment_distance(const Point& p0, const Point& p1, const Point& q0,
                                const Point& q1) {
  const auto [x, y] = segment_segment_closest_points(p0, p1, q0, q1);
  return std::sqrt((x - y).squared_length());
}

}  // namespace tetfront::quality
