#include "predicates/triangle_pair.h"

namespace tetfront::predicates {
namespace {

using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;

Triangle to_triangle(const IndexedTriangle& t) { return Triangle(t.p[0], t.p[1], t.p[2]); }

int position_of(const IndexedTriangle& t, int vertex) {
  for (int i = 0; i < 3; ++i)
    if (t.id[i] == vertex) return i;
  return -1;
}

// True if u and w lie strictly on the same side of t's plane: then a
// triangle with them and a vertex of t meets t in that vertex only (the
// cheap, common answer; a degenerate t has no side and says false).
bool strictly_on_one_side(const IndexedTriangle& t, const Point& u, const Point& w) {
  const CGAL::Orientation ou = CGAL::orientation(t.p[0], t.p[1], t.p[2], u);
  return ou != CGAL::COPLANAR && ou == CGAL::orientation(t.p[0], t.p[1], t.p[2], w);
}

// One shared vertex s: away from s, the triangles meet only if the edge
// opposite s of one meets the other (T∩F is convex and contains s; its far
// end lies on an opposite edge). Holds for coplanar triangles too.
bool conflict_sharing_vertex(const IndexedTriangle& t, int ts, const IndexedTriangle& f,
                             int fs) {
  if (strictly_on_one_side(t, f.p[(fs + 1) % 3], f.p[(fs + 2) % 3]) ||
      strictly_on_one_side(f, t.p[(ts + 1) % 3], t.p[(ts + 2) % 3]))
    return false;
  const Segment t_opposite(t.p[(ts + 1) % 3], t.p[(ts + 2) % 3]);
  const Segment f_opposite(f.p[(fs + 1) % 3], f.p[(fs + 2) % 3]);
  return CGAL::do_intersect(t_opposite, to_triangle(f)) ||
         CGAL::do_intersect(f_opposite, to_triangle(t));
}

// One shared edge uv: non-coplanar triangles meet exactly in uv; coplanar
// ones overlap iff their third vertices lie on the same side of uv.
bool conflict_sharing_edge(const Point& u, const Point& v, const Point& t_apex,
                           const Point& f_apex) {
  if (CGAL::orientation(u, v, t_apex, f_apex) != CGAL::COPLANAR) return false;
  return CGAL::coplanar_orientation(u, v, t_apex, f_apex) == CGAL::POSITIVE;
}

}  // namespace

bool triangles_conflict(const IndexedTriangle& t, const IndexedTriangle& f) {
  int shared = 0, t_shared[3], f_shared[3];
  for (int i = 0; i < 3; ++i) {
    const int j = position_of(f, t.id[i]);
    if (j >= 0) {
      t_shared[shared] = i;
      f_shared[shared] = j;
      ++shared;
    }
  }
  switch (shared) {
    case 0:
      return CGAL::do_intersect(to_triangle(t), to_triangle(f));
    case 1:
      return conflict_sharing_vertex(t, t_shared[0], f, f_shared[0]);
    case 2: {
      const int t_apex = 3 - t_shared[0] - t_shared[1];
      const int f_apex = 3 - f_shared[0] - f_shared[1];
      return conflict_sharing_edge(t.p[t_shared[0]], t.p[t_shared[1]], t.p[t_apex],
                                   f.p[f_apex]);
    }
    default:
      return false;
  }
}

bool in_closed_tet(const Point& q, const Point& a, const Point& b, const Point& c,
                   const Point& d) {
  // q replaces each vertex in turn: all four orientations are >= 0 exactly
  // when q's barycentric coordinates are all >= 0.
  return CGAL::orientation(q, b, c, d) != CGAL::NEGATIVE &&
         CGAL::orientation(a, q, c, d) != CGAL::NEGATIVE &&
         CGAL::orientation(a, b, q, d) != CGAL::NEGATIVE &&
         CGAL::orientation(a, b, c, q) != CGAL::NEGATIVE;
}

}  // namespace tetfront::predicates
