// The measure the optimiser maximises, per tet: the smaller of the mean ratio
// η and the normalised minimum sine of the six dihedral angles. η drives the
// mean quality; the dihedral sine catches slivers, whose η can stay
// moderate while an angle goes to 0 or 180 degrees. Both are 1 for the
// regular tet. Inexact: it ranks shapes, it never decides validity.
#pragma once
#include "kernel.h"

namespace tetfront::optimize {

struct TetShape {
  double eta = -1;        // mean ratio η; -1 when the volume is not positive
  double sine = -1;       // min_i sin θ_i / sin θ_regular; -1 likewise
  double objective = -1;  // min(η, sine); -1 likewise
};

// What no move may go below (TetComplex::floor): a tet at least this good in
// η and in dihedral sine keeps the mesh's minimum η and minimum dihedral
// angle no worse than they started.
struct ShapeFloor {
  double eta = -1;
  double sine = -1;
};

// sin(angle) / sin θ_regular, for an angle in radians.
double dihedral_sine_ratio(double angle);

// The cube root of x > 0, as std::cbrt to within 1e-13 (relative), faster.
double positive_cbrt(double x);

TetShape tet_shape(const Point& a, const Point& b, const Point& c, const Point& d);

// The shape of tet (0, 1, 2, 3) from six times its volume, the squares of
// twice its face areas (face k opposite vertex k) and its squared edge
// lengths in the order 01, 02, 03, 12, 13, 23: for callers that keep parts
// of a tet fixed (star_score.h).
TetShape shape_of(double six_volume, const double area2[4], const double len2[6]);

inline double tet_objective(const Point& a, const Point& b, const Point& c, const Point& d) {
  return tet_shape(a, b, c, d).objective;
}

// True when (a, b, c, d) is positively oriented, decided exactly.
inline bool positive(const Point& a, const Point& b, const Point& c, const Point& d) {
  return CGAL::orientation(a, b, c, d) == CGAL::POSITIVE;
}

}  // namespace tetfront::optimize
