#include "numerics/face_normal.h"

#include <algorithm>
#include <cmath>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

namespace tetfront::numerics {
namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

Exact::Point_3 exact(const Point& p) { return Exact::Point_3(p.x(), p.y(), p.z()); }

}  // namespace

Vector face_normal(const Point& a, const Point& b, const Point& c) {
  const Vector n = CGAL::cross_product(b - a, c - a);
  if (std::isnormal(n.squared_length())) return n;
  const Exact::Point_3 ea = exact(a);
  const Exact::Vector_3 en = CGAL::cross_product(exact(b) - ea, exact(c) - ea);
  const Vector rounded(CGAL::to_double(en.x()), CGAL::to_double(en.y()),
                       CGAL::to_double(en.z()));
  const double largest =
      std::max({std::abs(rounded.x()), std::abs(rounded.y()), std::abs(rounded.z())});
  return largest > 0 ? rounded / largest : rounded;
}

Vector unit_face_normal(const Point& a, const Point& b, const Point& c) {
  const Vector n = face_normal(a, b, c);
  return n / std::sqrt(n.squared_length());
}

}  // namespace tetfront::numerics
