// Shape and size measures of one tetrahedron (inexact constructions: these
// measure quality, they never decide validity). Each shape measure is 1 for
// the regular tetrahedron and 0 for a degenerate one.
#pragma once
#include <array>

#include "kernel.h"

namespace tetfront::quality {

// Signed volume V (positive for a positively oriented tet).
double signed_volume(const Point& a, const Point& b, const Point& c, const Point& d);

// Solid angle at each vertex, in steradians (Van Oosterom & Strackee).
std::array<double, 4> solid_angles(const Point& a, const Point& b, const Point& c,
                                   const Point& d);

// sigma_min: the minimum solid angle over that of the regular tet. This is the
// mesher's Q_E. 0 for a degenerate or inverted tet.
double sigma_min(const Point& a, const Point& b, const Point& c, const Point& d);

// Whether sigma_min(a, b, c, d) >= q, without its arctangent: Q1 tests every
// node of a search sphere against one q, and most fail.
class SigmaMinThreshold {
 public:
  explicit SigmaMinThreshold(double q);
  bool reached_by(const Point& a, const Point& b, const Point& c, const Point& d) const;

 private:
  double q_;
  double tan_half_;  // tan(q Ω_regular / 2)
};

// rho = 3 r / R, inradius over circumradius.
double radius_ratio(const Point& a, const Point& b, const Point& c, const Point& d);

// eta = 12 (3V)^(2/3) / sum of squared edge lengths (mean ratio).
double mean_ratio(const Point& a, const Point& b, const Point& c, const Point& d);

// The largest η of any tet on triangle (a, b, c), whatever its apex: with
// apex at height z over a point q of the plane, V = A z / 3 and the sum of
// squared edges is (4/3) E + 3 |q - G|² + 3 z² (E: the triangle's sum of
// squared edges, G its centroid), so the best apex is at q = G, z² = 2E/9,
// and η = 6 (A z)^(2/3) / E. 1 for an equilateral triangle, 0 for a
// degenerate one. No mesh that keeps the triangle on its boundary can have a
// better tet on it.
double best_mean_ratio_on_triangle(const Point& a, const Point& b, const Point& c);

// The six interior dihedral angles, in degrees.
std::array<double, 6> dihedral_angles_deg(const Point& a, const Point& b, const Point& c,
                                          const Point& d);

}  // namespace tetfront::quality
