#include "predicates/triangle_pair.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>

using tetfront::Point;
using tetfront::predicates::in_closed_tet;
using tetfront::predicates::IndexedTriangle;
using tetfront::predicates::triangles_conflict;

namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

IndexedTriangle tri(std::array<int, 3> id, const Point& a, const Point& b, const Point& c) {
  return IndexedTriangle{id, {a, b, c}};
}

// The predicate must not depend on the order of its arguments nor on the
// rotation of either triangle's vertex list.
IndexedTriangle rotated(const IndexedTriangle& t, int r) {
  IndexedTriangle out;
  for (int i = 0; i < 3; ++i) {
    out.id[i] = t.id[(i + r) % 3];
    out.p[i] = t.p[(i + r) % 3];
  }
  return out;
}

IndexedTriangle reversed(const IndexedTriangle& t) {
  return IndexedTriangle{{t.id[0], t.id[2], t.id[1]}, {t.p[0], t.p[2], t.p[1]}};
}

// The result of triangles_conflict for every rotation, reversal and argument
// order; fails the test if they disagree.
bool conflict(const IndexedTriangle& t, const IndexedTriangle& f) {
  const bool first = triangles_conflict(t, f);
  for (int rt = 0; rt < 3; ++rt)
    for (int rf = 0; rf < 3; ++rf)
      for (int flip = 0; flip < 4; ++flip) {
        IndexedTriangle a = rotated(t, rt), b = rotated(f, rf);
        if (flip & 1) a = reversed(a);
        if (flip & 2) b = reversed(b);
        INFO("rotation " << rt << "," << rf << " flip " << flip);
        REQUIRE(triangles_conflict(a, b) == first);
        REQUIRE(triangles_conflict(b, a) == first);
      }
  return first;
}

// ---------------------------------------------------------------------------
// A naive floating-point orientation: the 3x3 determinant of the differences,
// evaluated in doubles without any error bound.
double naive_orientation(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double bx = b.x() - a.x(), by = b.y() - a.y(), bz = b.z() - a.z();
  const double cx = c.x() - a.x(), cy = c.y() - a.y(), cz = c.z() - a.z();
  const double dx = d.x() - a.x(), dy = d.y() - a.y(), dz = d.z() - a.z();
  return bx * (cy * dz - cz * dy) - by * (cx * dz - cz * dx) + bz * (cx * dy - cy * dx);
}

Epeck::Point_3 exact(const Point& p) { return Epeck::Point_3(p.x(), p.y(), p.z()); }

// x + y is exact in doubles (two-sum error zero).
bool exact_sum(double x, double y) {
  const double s = x + y, bp = s - x;
  return (x - (s - bp)) + (y - bp) == 0.0;
}

// A double in [lo, lo + width) with random low-order bits.
double random_double(std::mt19937_64& rng, double lo, double width) {
  return lo + width * double(rng() >> 11) * 0x1p-53;
}

// Four points exactly on the plane z = x + y (so their exact orientation is
// 0) on which the naive determinant is nonzero: a, b, c a triangle, d inside
// it. Deterministic (fixed seed, raw 64-bit draws).
struct NearlyFlat {
  Point a, b, c, d;
  double naive;
};

NearlyFlat coplanar_points_naive_gets_wrong() {
  std::mt19937_64 rng(20240611);
  const double base[4][2] = {{1.0, 1.0}, {1.9, 1.0}, {1.0, 1.9}, {1.3, 1.3}};
  for (int attempt = 0; attempt < 100000; ++attempt) {
    Point p[4];
    bool ok = true;
    for (int k = 0; k < 4 && ok; ++k) {
      const double x = random_double(rng, base[k][0], 0.05);
      const double y = random_double(rng, base[k][1], 0.05);
      ok = exact_sum(x, y);
      p[k] = Point(x, y, x + y);
    }
    if (!ok) continue;
    const double naive = naive_orientation(p[0], p[1], p[2], p[3]);
    if (naive != 0.0) return {p[0], p[1], p[2], p[3], naive};
  }
  FAIL("no nearly flat configuration found");
  return {};
}

// ---------------------------------------------------------------------------
// The exact reference: CGAL::intersection on Epeck, minus the simplex spanned
// by the shared vertices (given by index).
bool reference_conflict(const IndexedTriangle& t, const IndexedTriangle& f) {
  int shared_t[3], n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t.id[i] == f.id[j]) shared_t[n++] = i;
  const Epeck::Triangle_3 et(exact(t.p[0]), exact(t.p[1]), exact(t.p[2]));
  const Epeck::Triangle_3 ef(exact(f.p[0]), exact(f.p[1]), exact(f.p[2]));
  if (n == 0) return CGAL::do_intersect(et, ef);
  const auto result = CGAL::intersection(et, ef);
  if (!result) return false;  // impossible: they share a vertex
  if (n == 1) {
    const Epeck::Point_3* p = boost::get<Epeck::Point_3>(&*result);
    return !(p && *p == exact(t.p[shared_t[0]]));
  }
  const Epeck::Point_3 u = exact(t.p[shared_t[0]]), v = exact(t.p[shared_t[1]]);
  const Epeck::Segment_3* s = boost::get<Epeck::Segment_3>(&*result);
  return !(s && ((s->source() == u && s->target() == v) || (s->source() == v && s->target() == u)));
}

}  // namespace

// ---------------------------------------------------------------------------
TEST_CASE("triangles_conflict: no shared vertex", "[predicates]") {
  const Point o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  const IndexedTriangle t = tri({0, 1, 2}, o, x, y);

  SECTION("disjoint, parallel planes") {
    CHECK_FALSE(conflict(t, tri({3, 4, 5}, Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1))));
  }
  SECTION("disjoint, coplanar") {
    CHECK_FALSE(conflict(t, tri({3, 4, 5}, Point(2, 2, 0), Point(3, 2, 0), Point(2, 3, 0))));
  }
  SECTION("disjoint, the other's plane cuts this one but the triangle misses it") {
    CHECK_FALSE(conflict(t, tri({3, 4, 5}, Point(2, 2, -1), Point(3, 2, 1), Point(2, 3, 1))));
  }
  SECTION("crossing") {
    CHECK(conflict(t, tri({3, 4, 5}, Point(0.2, 0.2, -1), Point(0.2, 0.2, 1), Point(0.6, 0.2, 0.5))));
  }
  SECTION("a vertex of one in the interior of the other") {
    CHECK(conflict(t, tri({3, 4, 5}, Point(0.25, 0.25, 0), Point(1, 1, 1), Point(0, 1, 1))));
  }
  SECTION("a vertex of one on an edge of the other") {
    CHECK(conflict(t, tri({3, 4, 5}, Point(0.5, 0, 0), Point(1, 1, 1), Point(0, 1, 1))));
  }
  SECTION("a vertex of one at a vertex of the other, different indices") {
    // Shared vertices are recognised by index: equal coordinates are a touch.
    CHECK(conflict(t, tri({3, 4, 5}, Point(0, 0, 0), Point(1, 1, 1), Point(0, 1, 1))));
  }
  SECTION("an edge of one through the other's interior") {
    CHECK(conflict(t, tri({3, 4, 5}, Point(0.2, 0.2, -1), Point(0.2, 0.2, 1), Point(3, 3, 3))));
  }
  SECTION("coplanar overlapping") {
    CHECK(conflict(t, tri({3, 4, 5}, Point(0.2, 0.2, 0), Point(2, 0.2, 0), Point(0.2, 2, 0))));
  }
}

TEST_CASE("triangles_conflict: one shared vertex", "[predicates]") {
  const Point s(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  const IndexedTriangle t = tri({0, 1, 2}, s, x, y);

  SECTION("non-coplanar, touching only at the vertex") {
    CHECK_FALSE(conflict(t, tri({0, 3, 4}, s, Point(0, 0, 1), Point(-1, -1, 1))));
    // The other's plane meets t's plane in a line through s outside t's wedge.
    CHECK_FALSE(conflict(t, tri({0, 3, 4}, s, Point(1, 1, 1), Point(-2, 1, -1))));
  }
  SECTION("non-coplanar, the other triangle pierces this one") {
    // Its far edge crosses t's interior.
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(0.2, 0.2, -1), Point(0.2, 0.2, 1))));
  }
  SECTION("non-coplanar, this triangle's far edge crosses the other") {
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(2, 2, -1), Point(2, 2, 1))));
  }
  SECTION("coplanar, disjoint wedges") {
    CHECK_FALSE(conflict(t, tri({0, 3, 4}, s, Point(-1, 0, 0), Point(0, -1, 0))));
    CHECK_FALSE(conflict(t, tri({0, 3, 4}, s, Point(-1, 0.5, 0), Point(-1, 2, 0))));
  }
  SECTION("coplanar, overlapping wedges") {
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(1, 1, 0), Point(-1, 2, 0))));
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(0.2, 0.1, 0), Point(0.1, 0.2, 0))));  // nested
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(2, 1, 0), Point(1, 2, 0))));          // containing
  }
  SECTION("coplanar, touching along a ray from the vertex") {
    // The other triangle's edge lies along t's edge s-x, on the far side.
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(2, 0, 0), Point(1, -1, 0))));
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(0.5, 0, 0), Point(0.5, -1, 0))));
  }
  SECTION("coplanar, wedges meeting only at the vertex (opposite cones)") {
    CHECK_FALSE(conflict(t, tri({0, 3, 4}, s, Point(-1, 0, 0), Point(0, -1, 0))));
    CHECK_FALSE(conflict(t, tri({0, 3, 4}, s, Point(-2, -1, 0), Point(-1, -2, 0))));
  }
  SECTION("non-coplanar, touching along a ray (an edge on the other's edge)") {
    CHECK(conflict(t, tri({0, 3, 4}, s, Point(2, 0, 0), Point(0, 0, 1))));
  }
}

TEST_CASE("triangles_conflict: one shared edge", "[predicates]") {
  const Point u(0, 0, 0), v(1, 0, 0), w(0.3, 1, 0);
  const IndexedTriangle t = tri({0, 1, 2}, u, v, w);

  SECTION("non-coplanar") {
    CHECK_FALSE(conflict(t, tri({0, 1, 3}, u, v, Point(0.5, 0.5, 1))));
    CHECK_FALSE(conflict(t, tri({1, 0, 3}, v, u, Point(0.5, -0.5, -1))));
    // Nearly folded onto t, but not coplanar.
    CHECK_FALSE(conflict(t, tri({0, 1, 3}, u, v, Point(0.5, 0.5, 1e-300))));
  }
  SECTION("coplanar, opposite sides") {
    CHECK_FALSE(conflict(t, tri({1, 0, 3}, v, u, Point(0.5, -1, 0))));
    CHECK_FALSE(conflict(t, tri({1, 0, 3}, v, u, Point(5, -1e-300, 0))));
  }
  SECTION("coplanar, same side") {
    CHECK(conflict(t, tri({0, 1, 3}, u, v, Point(0.5, 0.5, 0))));
    CHECK(conflict(t, tri({0, 1, 3}, u, v, Point(7, 1e-300, 0))));
    CHECK(conflict(t, tri({0, 1, 3}, u, v, Point(-3, 2, 0))));
  }
  SECTION("identical vertex sets are not tested (false by contract)") {
    CHECK_FALSE(triangles_conflict(t, t));
    CHECK_FALSE(triangles_conflict(t, reversed(t)));
    CHECK_FALSE(triangles_conflict(t, rotated(t, 1)));
  }
}

// ---------------------------------------------------------------------------
// Four points exactly on the tilted plane z = x + y. The naive double
// determinant of their orientation is nonzero; the exact predicate is not
// fooled.
TEST_CASE("triangles_conflict: exact where naive floating point is wrong", "[predicates]") {
  const NearlyFlat n = coplanar_points_naive_gets_wrong();
  INFO("naive orientation " << n.naive);
  // The exact orientation is 0, the naive one is not.
  REQUIRE(CGAL::orientation(exact(n.a), exact(n.b), exact(n.c), exact(n.d)) == CGAL::COPLANAR);
  REQUIRE(n.naive != 0.0);
  REQUIRE(CGAL::orientation(n.a, n.b, n.c, n.d) == CGAL::COPLANAR);

  SECTION("coplanar triangles sharing an edge, same side") {
    // T = abc, F = abd with d inside T: they overlap in a region. A naive
    // implementation sees the pair as non-coplanar and reports no conflict.
    const IndexedTriangle t = tri({0, 1, 2}, n.a, n.b, n.c);
    const IndexedTriangle f = tri({0, 1, 3}, n.a, n.b, n.d);
    const bool naive_coplanar = naive_orientation(n.a, n.b, n.c, n.d) == 0.0;
    CHECK_FALSE(naive_coplanar);          // so the naive answer would be "no conflict"
    CHECK(reference_conflict(t, f));      // exact reference
    CHECK(conflict(t, f));
  }
  SECTION("a vertex exactly on the other's plane, inside it") {
    // F = d e f with e, f on the side of T's plane where the naive determinant
    // puts d: naively, F lies strictly on one side of T and misses it; exactly,
    // d touches T's interior.
    const IndexedTriangle t = tri({0, 1, 2}, n.a, n.b, n.c);
    const double side = n.naive > 0 ? 1.0 : -1.0;
    // naive_orientation(a, b, c, q) grows with q.z here (normal (-1, -1, 1)).
    const double nz = naive_orientation(n.a, n.b, n.c, Point(n.d.x(), n.d.y(), n.d.z() + 1.0));
    const double up = (nz > 0) == (side > 0) ? 1.0 : -1.0;
    const Point e(n.d.x() + 0.1, n.d.y(), n.d.z() + up);
    const Point f(n.d.x(), n.d.y() + 0.1, n.d.z() + up);
    CHECK(naive_orientation(n.a, n.b, n.c, n.d) * side > 0);
    CHECK(naive_orientation(n.a, n.b, n.c, e) * side > 0);
    CHECK(naive_orientation(n.a, n.b, n.c, f) * side > 0);
    const IndexedTriangle g = tri({3, 4, 5}, n.d, e, f);
    CHECK(reference_conflict(t, g));
    CHECK(conflict(t, g));
    // The same with d shared by index between F and another triangle of T's
    // plane that has d as a vertex: no conflict at d alone.
    const IndexedTriangle h = tri({3, 0, 1}, n.d, n.a, n.b);
    CHECK_FALSE(conflict(h, g));
  }
  SECTION("1 ulp off the plane: coplanar same-side becomes non-coplanar") {
    const Point lifted(n.d.x(), n.d.y(), std::nextafter(n.d.z(), 10.0));
    REQUIRE(CGAL::orientation(exact(n.a), exact(n.b), exact(n.c), exact(lifted)) !=
            CGAL::COPLANAR);
    const IndexedTriangle t = tri({0, 1, 2}, n.a, n.b, n.c);
    CHECK_FALSE(conflict(t, tri({0, 1, 3}, n.a, n.b, lifted)));
  }
}

// ---------------------------------------------------------------------------
// Random small-integer triangles sharing 0, 1 or 2 vertices (by index),
// against Epeck's exact intersection. Many are coplanar (z in {0, 1} or 0).
TEST_CASE("triangles_conflict: randomized against the exact Epeck reference", "[predicates]") {
  std::mt19937_64 rng(12345);
  auto coordinate = [&](int range) { return double(rng() % range); };
  const int kCases = 200000;
  int cases_by_shared[3] = {0, 0, 0}, conflicts_by_shared[3] = {0, 0, 0}, mismatches = 0;
  int coplanar = 0;
  std::string first_mismatch;
  for (int c = 0; c < kCases; ++c) {
    const int mode = int(rng() % 3);  // 0: z in 0..3, 1: z in {0, 1}, 2: z = 0
    const int z_range = mode == 0 ? 4 : mode == 1 ? 2 : 1;
    auto point = [&]() { return Point(coordinate(4), coordinate(4), coordinate(z_range)); };
    IndexedTriangle t, f;
    do {
      t = tri({0, 1, 2}, point(), point(), point());
    } while (CGAL::collinear(t.p[0], t.p[1], t.p[2]));
    const int shared = int(rng() % 3);
    do {
      // The shared vertices of t (at random positions), then new ones.
      int slots[3] = {0, 1, 2};
      std::shuffle(slots, slots + 3, rng);
      int from_t[3] = {0, 1, 2};
      std::shuffle(from_t, from_t + 3, rng);
      for (int k = 0; k < 3; ++k) {
        if (k < shared) {
          f.id[slots[k]] = t.id[from_t[k]];
          f.p[slots[k]] = t.p[from_t[k]];
        } else {
          f.id[slots[k]] = 3 + k;
          f.p[slots[k]] = point();
        }
      }
    } while (CGAL::collinear(f.p[0], f.p[1], f.p[2]));
    coplanar += CGAL::coplanar(t.p[0], t.p[1], t.p[2], f.p[0]) &&
                CGAL::coplanar(t.p[0], t.p[1], t.p[2], f.p[1]) &&
                CGAL::coplanar(t.p[0], t.p[1], t.p[2], f.p[2]);
    const bool expected = reference_conflict(t, f);
    const bool got = triangles_conflict(t, f);
    ++cases_by_shared[shared];
    conflicts_by_shared[shared] += expected;
    if (got != expected || triangles_conflict(f, t) != expected) {
      if (mismatches++ == 0) {
        std::ostringstream s;
        s << "case " << c << " shared " << shared << " expected " << expected << ": T";
        for (int i = 0; i < 3; ++i) s << " " << t.id[i] << "(" << t.p[i] << ")";
        s << " F";
        for (int i = 0; i < 3; ++i) s << " " << f.id[i] << "(" << f.p[i] << ")";
        first_mismatch = s.str();
      }
    }
  }
  INFO(first_mismatch);
  CHECK(mismatches == 0);
  // The generator covers every kind, with both answers.
  for (int k = 0; k < 3; ++k) {
    INFO("shared " << k << ": " << cases_by_shared[k] << " cases, " << conflicts_by_shared[k]
                   << " conflicts");
    CHECK(cases_by_shared[k] > kCases / 4);
    CHECK(conflicts_by_shared[k] > cases_by_shared[k] / 20);
    CHECK(conflicts_by_shared[k] < cases_by_shared[k] * 19 / 20);
  }
  CHECK(coplanar > kCases / 10);
}

// ---------------------------------------------------------------------------
TEST_CASE("in_closed_tet", "[predicates]") {
  const Point a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  REQUIRE(CGAL::orientation(a, b, c, d) == CGAL::POSITIVE);
  auto in = [&](double x, double y, double z) { return in_closed_tet(Point(x, y, z), a, b, c, d); };

  CHECK(in(0.1, 0.2, 0.3));       // interior
  CHECK(in(0.25, 0.25, 0.25));
  CHECK(in(0.25, 0.25, 0));       // on the face z = 0
  CHECK(in(0.25, 0.25, 0.5));     // on the slanted face x + y + z = 1
  CHECK(in(0.5, 0, 0));           // on an edge
  CHECK(in(0.5, 0.5, 0));         // on the slanted edge b-c
  for (const Point& v : {a, b, c, d}) CHECK(in_closed_tet(v, a, b, c, d));  // vertices
  CHECK_FALSE(in(1, 1, 1));       // outside
  CHECK_FALSE(in(-0.1, 0.2, 0.2));
  CHECK_FALSE(in(0.5, 0.5, 0.5));
  CHECK_FALSE(in(2, 0, 0));       // on the line of an edge, beyond the vertex

  // 1 ulp outside a face, and 1 ulp inside.
  CHECK_FALSE(in(0.25, 0.25, std::nextafter(0.5, 1.0)));
  CHECK(in(0.25, 0.25, std::nextafter(0.5, 0.0)));
  CHECK_FALSE(in(0.25, 0.25, -std::numeric_limits<double>::denorm_min()));
  CHECK(in(0.25, 0.25, std::numeric_limits<double>::denorm_min()));
  CHECK_FALSE(in(std::nextafter(0.5, 1.0), 0.5, 0));  // just past the edge b-c

  // A tet with non-dyadic coordinates: a point on a face as far as doubles
  // go (the centroid) is inside, its neighbours 1 ulp off the face plane in
  // the outward direction are judged exactly.
  const Point p(0.1, 0.2, 0.3), q(1.1, 0.3, 0.2), r(0.3, 1.3, 0.1), s(0.2, 0.4, 1.7);
  REQUIRE(CGAL::orientation(p, q, r, s) == CGAL::POSITIVE);
  CHECK(in_closed_tet(CGAL::centroid(p, q, r, s), p, q, r, s));
  for (const Point& v : {p, q, r, s}) CHECK(in_closed_tet(v, p, q, r, s));
  // Points on the face p q r are not generally representable; walk along z
  // from the face's centroid until the exact side changes.
  const Point g = CGAL::centroid(p, q, r);
  // Face p q r is the bottom face (s above it): outward is -z.
  double z = g.z();
  while (CGAL::orientation(p, q, r, Point(g.x(), g.y(), z)) == CGAL::NEGATIVE)
    z = std::nextafter(z, 10.0);
  while (CGAL::orientation(p, q, r, Point(g.x(), g.y(), z)) != CGAL::NEGATIVE)
    z = std::nextafter(z, -10.0);
  const double z_out = z, z_in = std::nextafter(z, 10.0);  // adjacent doubles
  CHECK(in_closed_tet(Point(g.x(), g.y(), z_in), p, q, r, s));
  CHECK_FALSE(in_closed_tet(Point(g.x(), g.y(), z_out), p, q, r, s));
}
