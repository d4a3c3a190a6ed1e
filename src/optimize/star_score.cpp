#include "optimize/star_score.h"

#include <algorithm>
#include <array>

#include "optimize/objective.h"

namespace tetfront::optimize {

StarScore::StarScore(const TetComplex& m, int v) : floor_(m.floor()) {
  faces_.reserve(m.tets_around(v).size());
  for (int t : m.tets_around(v)) {
    const Tet& tet = m.tet(t);
    std::array<int, 3> f{};
    int k = 0, corner = 0;
    for (int i = 0; i < 4; ++i)
      if (tet[i] != v) f[k++] = tet[i];
      else corner = i;
    // Moving v from position `corner` to the end takes 3 - corner swaps.
    if ((3 - corner) % 2 == 1) std::swap(f[1], f[2]);
    Face face{m.point(f[0]), m.point(f[1]), m.point(f[2]), {}, {}, {}, {}, 0, 0, 0, 0};
    face.pq = face.q - face.p, face.pr = face.r - face.p, face.qr = face.r - face.q;
    face.normal = CGAL::cross_product(face.pq, face.pr);
    face.normal2 = face.normal.squared_length();
    face.pq2 = face.pq.squared_length(), face.pr2 = face.pr.squared_length();
    face.qr2 = face.qr.squared_length();
    faces_.push_back(face);
  }
}

TetsScore StarScore::at(const Point& x, double floor) const {
  TetsScore s;
  for (const Face& f : faces_) {
    // Tet (p, q, r, x) in shape_of's numbering: p = 0, q = 1, r = 2, x = 3.
    const Vector px = x - f.p, qx = x - f.q, rx = x - f.r;
    const double area2[4] = {CGAL::cross_product(f.qr, qx).squared_length(),
                             CGAL::cross_product(f.pr, px).squared_length(),
                             CGAL::cross_product(f.pq, px).squared_length(), f.normal2};
    const double len2[6] = {f.pq2, f.pr2, px * px, f.qr2, qx * qx, rx * rx};
    const TetShape shape = shape_of(f.normal * px, area2, len2);
    if (!reaches(shape, floor, floor_) || !positive(f.p, f.q, f.r, x)) return TetsScore{};
    s.worst = std::min(s.worst, shape.objective);
    s.eta_sum += shape.eta;
  }
  s.valid = true;
  return s;
}

}  // namespace tetfront::optimize
