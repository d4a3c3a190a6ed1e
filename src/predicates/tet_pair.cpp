#include "predicates/tet_pair.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Intersections_3/Tetrahedron_3_Tetrahedron_3.h>

#include <algorithm>
#include <tuple>

#include "predicates/triangle_pair.h"

namespace tetfront::predicates {
namespace {

// The faces of a tet by local vertex index.
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// Which vertices of a are vertices of b (by index), as a bit mask.
unsigned shared_mask(const IndexedTet& a, const IndexedTet& b) {
  unsigned mask = 0;
  for (int i = 0; i < 4; ++i)
    if (std::find(b.id.begin(), b.id.end(), a.id[i]) != b.id.end()) mask |= 1u << i;
  return mask;
}

int bit_count(unsigned mask) { return __builtin_popcount(mask); }

IndexedTriangle face_of(const IndexedTet& t, int f) {
  const int* v = kFaces[f];
  return {{t.id[v[0]], t.id[v[1]], t.id[v[2]]}, {t.p[v[0]], t.p[v[1]], t.p[v[2]]}};
}

// True when a point of a other than those it shares with b lies in closed b.
bool vertex_in_other(const IndexedTet& a, unsigned a_shared, const IndexedTet& b) {
  for (int i = 0; i < 4; ++i)
    if (!(a_shared >> i & 1u) && in_closed_tet(a.p[i], b.p[0], b.p[1], b.p[2], b.p[3]))
      return true;
  return false;
}

// True when a and b meet other than in their shared sub-simplex. Their
// boundaries then meet improperly (some face pair conflicts) unless one holds
// a non-shared vertex of the other.
bool improper_contact(const IndexedTet& a, unsigned a_shared, const IndexedTet& b,
                      unsigned b_shared) {
  for (int f = 0; f < 4; ++f)
    for (int g = 0; g < 4; ++g)
      if (triangles_conflict(face_of(a, f), face_of(b, g))) return true;
  return vertex_in_other(a, a_shared, b) || vertex_in_other(b, b_shared, a);
}

// A candidate separating plane through three of the tets' points, with
// their vertex indices: a vertex with one of these indices is on the plane
// without a predicate (exact, and it spares the exact fallback that an
// orientation of exactly zero always takes).
struct Plane {
  const Point *p, *q, *r;
  std::array<int, 3> id;

  bool through(int vertex) const { return vertex == id[0] || vertex == id[1] || vertex == id[2]; }
};

enum class Separation { none, proper, needs_contact_test };

// Whether `plane` weakly separates a and b (a on one closed side, b on the
// other). If it does, a ∩ b lies in the plane and equals conv(SA) ∩ conv(SB),
// SA and SB being the vertices on it; the contact is proper when SA or SB
// holds shared vertices only (then one hull is a common face inside the other).
Separation separation_by(const Plane& plane, const IndexedTet& a, unsigned a_shared,
                         const IndexedTet& b, unsigned b_shared) {
  int a_side = 0, b_side = 0;  // the one non-zero sign seen, or 0
  unsigned a_on = 0, b_on = 0;
  auto classify = [&](const IndexedTet& t, int& side, unsigned& on) {
    for (int i = 0; i < 4; ++i) {
      const int s = plane.through(t.id[i]) ? 0 : CGAL::orientation(*plane.p, *plane.q, *plane.r, t.p[i]);
      if (s == 0) on |= 1u << i;
      else if (side == 0) side = s;
      else if (side != s) return false;
    }
    return true;
  };
  if (!classify(a, a_side, a_on) || !classify(b, b_side, b_on)) return Separation::none;
  if (a_side != 0 && a_side == b_side) return Separation::none;
  const bool a_subset = (a_on & ~a_shared) == 0, b_subset = (b_on & ~b_shared) == 0;
  return a_subset || b_subset ? Separation::proper : Separation::needs_contact_test;
}

// Whether the plane of face f of positively oriented t (t lies on its
// negative side) weakly separates t from o: every vertex of o not shared
// with t on its closed positive side. The face must hold every shared vertex
// (bit f of t_shared clear), so o's shared vertices lie on it. The contact is
// then proper when o's other vertices are strictly positive (o meets the
// plane in shared vertices only); t's own side needs no predicate.
Separation separation_by_face(const IndexedTet& t, int f, const IndexedTet& o, unsigned o_shared) {
  const int* v = kFaces[f];
  bool touching = false;
  for (int i = 0; i < 4; ++i) {
    if (o_shared >> i & 1u) continue;
    const CGAL::Orientation side = CGAL::orientation(t.p[v[0]], t.p[v[1]], t.p[v[2]], o.p[i]);
    if (side == CGAL::NEGATIVE) return Separation::none;
    touching = touching || side == CGAL::COPLANAR;
  }
  return touching ? Separation::needs_contact_test : Separation::proper;
}

// The face planes through every shared vertex (1 or 2 of them, or none), of
// a and then of b: the best found, proper before needs_contact_test.
Separation separation_by_faces(const IndexedTet& a, unsigned a_shared, const IndexedTet& b,
                               unsigned b_shared) {
  Separation best = Separation::none;
  for (const auto& [t, t_shared, o, o_shared] :
       {std::tie(a, a_shared, b, b_shared), std::tie(b, b_shared, a, a_shared)})
    for (int f = 0; f < 4; ++f) {
      if (t_shared >> f & 1u) continue;  // face f omits vertex f
      const Separation s = separation_by_face(t, f, o, o_shared);
      if (s == Separation::proper) return s;
      if (s == Separation::needs_contact_test) best = s;
    }
  return best;
}

// For one shared vertex v, the planes through v, a vertex of a and a vertex
// of b: with the face planes through v, the facets of the dual cone of the
// two cones at v, so together they decide separability.
int dual_cone_planes(const IndexedTet& a, unsigned a_shared, const IndexedTet& b,
                     unsigned b_shared, Plane* planes) {
  int n = 0;
  const int va = __builtin_ctz(a_shared);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i == va || (b_shared >> j & 1u)) continue;
      if (CGAL::collinear(a.p[va], a.p[i], b.p[j])) continue;
      planes[n++] = {&a.p[va], &a.p[i], &b.p[j], {a.id[va], a.id[i], b.id[j]}};
    }
  return n;
}

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

Exact::Point_3 exact(const Point& p) { return Exact::Point_3(p.x(), p.y(), p.z()); }

// True when the projections of a and b on `axis` overlap in more than a point.
bool overlap_on_axis(const Exact::Vector_3& axis, const std::array<Exact::Point_3, 4>& a,
                     const std::array<Exact::Point_3, 4>& b) {
  auto range = [&](const std::array<Exact::Point_3, 4>& t) {
    Exact::FT lo = axis * (t[0] - CGAL::ORIGIN), hi = lo;
    for (int i = 1; i < 4; ++i) {
      const Exact::FT x = axis * (t[i] - CGAL::ORIGIN);
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
    return std::make_pair(lo, hi);
  };
  const auto [a_lo, a_hi] = range(a);
  const auto [b_lo, b_hi] = range(b);
  return a_lo < b_hi && b_lo < a_hi;
}

}  // namespace

bool tet_interiors_intersect(const IndexedTet& a, const IndexedTet& b) {
  // Separating axes of two convex polytopes: the face normals of each and
  // the cross products of an edge of one with an edge of the other.
  std::array<Exact::Point_3, 4> ea, eb;
  for (int i = 0; i < 4; ++i) {
    ea[i] = exact(a.p[i]);
    eb[i] = exact(b.p[i]);
  }
  std::vector<Exact::Vector_3> edges_a, edges_b;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      edges_a.push_back(ea[j] - ea[i]);
      edges_b.push_back(eb[j] - eb[i]);
    }
  std::vector<Exact::Vector_3> axes;
  for (const auto* t : {&ea, &eb})
    for (const auto& f : kFaces)
      axes.push_back(CGAL::cross_product((*t)[f[1]] - (*t)[f[0]], (*t)[f[2]] - (*t)[f[0]]));
  for (const auto& u : edges_a)
    for (const auto& v : edges_b) {
      const Exact::Vector_3 axis = CGAL::cross_product(u, v);
      if (axis != CGAL::NULL_VECTOR) axes.push_back(axis);
    }
  return std::all_of(axes.begin(), axes.end(),
                     [&](const Exact::Vector_3& axis) { return overlap_on_axis(axis, ea, eb); });
}

TetContact classify_tet_pair(const IndexedTet& a, const IndexedTet& b) {
  const unsigned a_shared = shared_mask(a, b), b_shared = shared_mask(b, a);
  const int shared = bit_count(a_shared);
  if (shared == 3) {
    const int apex_a = __builtin_ctz(~a_shared & 15u), apex_b = __builtin_ctz(~b_shared & 15u);
    const int* f = kFaces[apex_a];
    const auto side_a = CGAL::orientation(a.p[f[0]], a.p[f[1]], a.p[f[2]], a.p[apex_a]);
    const auto side_b = CGAL::orientation(a.p[f[0]], a.p[f[1]], a.p[f[2]], b.p[apex_b]);
    return side_a == side_b || side_b == CGAL::COPLANAR ? TetContact::overlap : TetContact::proper;
  }
  // Any separating plane gives the same contact set, so a later one may
  // still show it proper without the costlier contact test.
  Separation found = separation_by_faces(a, a_shared, b, b_shared);
  if (found == Separation::proper) return TetContact::proper;
  if (shared == 1) {
    Plane planes[9];
    const int count = dual_cone_planes(a, a_shared, b, b_shared, planes);
    for (int i = 0; i < count; ++i) {
      const Separation s = separation_by(planes[i], a, a_shared, b, b_shared);
      if (s == Separation::proper) return TetContact::proper;
      if (s == Separation::needs_contact_test) found = s;
    }
  }
  const bool separated = found == Separation::needs_contact_test;
  if (separated)
    return improper_contact(a, a_shared, b, b_shared) ? TetContact::nonconforming
                                                      : TetContact::proper;
  // With shared vertices the candidates are complete: no separating plane
  // means the interiors intersect. Without, edge-edge axes remain.
  if (shared > 0) return TetContact::overlap;
  const Kernel::Tetrahedron_3 ta(a.p[0], a.p[1], a.p[2], a.p[3]);
  const Kernel::Tetrahedron_3 tb(b.p[0], b.p[1], b.p[2], b.p[3]);
  if (!CGAL::do_intersect(ta, tb)) return TetContact::proper;
  return tet_interiors_intersect(a, b) ? TetContact::overlap : TetContact::nonconforming;
}

}  // namespace tetfront::predicates
