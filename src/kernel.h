// The one CGAL kernel of tetfront: filtered exact predicates, inexact
// constructions. Validity decisions use its predicates only.
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace tetfront {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
}  // namespace tetfront
