// Validity criterion V1-V2 (paper Def. 5), decided by exact predicates only.
#include <algorithm>

#include "predicates/triangle_pair.h"
#include "stages/candidate.h"

namespace tetfront::stages {
namespace {

using predicates::IndexedTriangle;

const Point& point_of(const std::vector<Point>& points, const Candidate& c, int id) {
  return id < 0 ? c.apex_point : points[id];
}

IndexedTriangle indexed(const std::vector<Point>& points, const Candidate& c,
                        const std::array<int, 3>& v) {
  return {v, {point_of(points, c, v[0]), point_of(points, c, v[1]), point_of(points, c, v[2])}};
}

bool is_tet_vertex(const Candidate& c, int q) {
  return q == c.apex || q == c.base[0] || q == c.base[1] || q == c.base[2];
}

// E's sides that stay on the front, as triangles with their boxes.
struct OpenSides {
  std::array<IndexedTriangle, 3> sides;
  std::array<CGAL::Bbox_3, 3> boxes;
};

// Whether front face f meets an open side of E outside a shared sub-simplex.
bool face_conflicts(const std::vector<Point>& points, const front::Front& front,
                    const Candidate& c, const OpenSides& open, int f) {
  const front::FrontFace& face = front.face(f);
  const IndexedTriangle other{face.v, {points[face.v[0]], points[face.v[1]], points[face.v[2]]}};
  const CGAL::Bbox_3 box = front.box(f);
  for (int i = 0; i < 3; ++i) {
    if (c.closes[i] >= 0) continue;  // it is a front face: no conflict by invariant
    if (!CGAL::do_overlap(box, open.boxes[i])) continue;
    if (predicates::triangles_conflict(open.sides[i], other)) return true;
  }
  return false;
}

// Whether front node q, not a vertex of E, lies in the closed tet E.
bool node_inside(const std::vector<Point>& points, const Candidate& c,
                 const CGAL::Bbox_3& tet_box, int q) {
  if (is_tet_vertex(c, q)) return false;
  const Point& pq = points[q];
  if (!CGAL::do_overlap(pq.bbox(), tet_box)) return false;
  return predicates::in_closed_tet(pq, points[c.base[0]], points[c.base[1]], points[c.base[2]],
                                   c.apex_point);
}

// A hint (what failed one of the base face's recent candidates) fails E
// too: it is one of the tests below, so the verdict is the same.
bool hint_fails(const std::vector<Point>& points, const front::Front& front, const Candidate& c,
                const OpenSides& open, const CGAL::Bbox_3& tet_box, const front::Blocker& hint) {
  if (hint.kind == front::Blocker::Kind::face)
    return front.alive(hint.a) && face_conflicts(points, front, c, open, hint.a);
  if (hint.kind == front::Blocker::Kind::node) return node_inside(points, c, tet_box, hint.a);
  return false;
}

}  // namespace

bool is_valid(const std::vector<Point>& points, const front::Front& front,
              const Neighbourhood& near, const Candidate& c, front::Blocker& blocker) {
  const Point& a = points[c.base[0]];
  const Point& b = points[c.base[1]];
  const Point& cc = points[c.base[2]];
  const Point& p = c.apex_point;
  blocker = {};
  if (CGAL::orientation(a, b, cc, p) != CGAL::POSITIVE) return false;  // V1

  const CGAL::Bbox_3 tet_box = a.bbox() + b.bbox() + cc.bbox() + p.bbox();
  const auto faces = side_faces(c);
  OpenSides open;
  for (int i = 0; i < 3; ++i) {
    open.sides[i] = indexed(points, c, faces[i]);
    open.boxes[i] = open.sides[i].p[0].bbox() + open.sides[i].p[1].bbox() +
                    open.sides[i].p[2].bbox();
  }
  // What failed this base face's recent candidates goes first (see
  // ValidityHints), before the whole box.
  ValidityHints& hints = near.scratch.validity_hints;
  for (const front::Blocker& hint : hints) {
    if (hint_fails(points, front, c, open, tet_box, hint)) {
      blocker = hint;
      hints.add(blocker);
      return false;
    }
  }
  // Where each box costs an R-tree query (a long tet from a needle face, its
  // box full of faces), the faces around E's vertices go first: they meet
  // its box, and one of them usually hides such a candidate.
  if (tree_answers_each_query(front, near)) {
    for (int x : {c.base[0], c.base[1], c.base[2], c.apex}) {
      if (x < 0) continue;  // a new node has no faces
      for (int f : front.faces_around(x)) {
        if (f != near.base && face_conflicts(points, front, c, open, f)) {
          blocker = front::Blocker::face(f);
          hints.add(blocker);
          return false;
        }
      }
    }
  }
  std::vector<int>& meeting = near.scratch.faces;  // the front faces whose boxes meet E's
  faces_meeting(front, near, tet_box, meeting);
  for (int f : meeting) {
    if (face_conflicts(points, front, c, open, f)) {
      blocker = front::Blocker::face(f);
      hints.add(blocker);
      return false;
    }
  }
  // A front vertex in the closed tet belongs to a face whose box meets it.
  for (int f : meeting) {
    for (int q : front.face(f).v) {
      if (node_inside(points, c, tet_box, q)) {
        blocker = front::Blocker::node(q);  // inside while it is a front node
        hints.add(blocker);
        return false;
      }
    }
  }
  return true;
}

}  // namespace tetfront::stages
