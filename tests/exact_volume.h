// Exact measures of tet meshes for the tests: six times signed volumes as
// rationals (every double is one, so the sums are exact), and the exact
// orientation of every tet.
#pragma once
#include <CGAL/Exact_rational.h>

#include "kernel.h"
#include "tetfront/mesh.h"

namespace tetfront_test {

using Exact = CGAL::Exact_rational;

// 6 x the signed volume of (a, b, c, d), exactly.
inline Exact six_volume(const tetfront::Point3& a, const tetfront::Point3& b,
                        const tetfront::Point3& c, const tetfront::Point3& d) {
  Exact u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = Exact(b[i]) - Exact(a[i]);
    v[i] = Exact(c[i]) - Exact(a[i]);
    w[i] = Exact(d[i]) - Exact(a[i]);
  }
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// 6 x the sum of the tets' signed volumes, exactly.
inline Exact six_volume(const tetfront::TetMesh& m) {
  Exact sum = 0;
  for (const tetfront::Tet& t : m.tets)
    sum += six_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  return sum;
}

// True when every tet is positively oriented (exact).
inline bool all_positive(const tetfront::TetMesh& m) {
  auto p = [&](int i) { return tetfront::Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  for (const tetfront::Tet& t : m.tets)
    if (CGAL::orientation(p(t[0]), p(t[1]), p(t[2]), p(t[3])) != CGAL::POSITIVE) return false;
  return true;
}

}  // namespace tetfront_test
