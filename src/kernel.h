// The one CGAL kernel of tetfront: filtered exact predicates, inexact
// constructions. Validity decisions use its predicates only.
#pragma once
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace tetfront {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

// A constructed point (an ideal node, a Steiner point) is finite unless a
// degenerate face's normal rounded to zero; the exact predicates must never
// see a NaN or an inf.
inline bool is_finite(const Point& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}
}  // namespace tetfront
