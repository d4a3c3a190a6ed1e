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
  std::array<IndexedTriangle, 3> sides;
  std::array<CGAL::Bbox_3, 3> side_boxes;
  for (int i = 0; i < 3; ++i) {
    sides[i] = indexed(points, c, faces[i]);
    side_boxes[i] = sides[i].p[0].bbox() + sides[i].p[1].bbox() + sides[i].p[2].bbox();
  }
  std::vector<int>& meeting = near.scratch.faces;  // the front faces whose boxes meet E's
  faces_meeting(front, near, tet_box, meeting);
  for (int f : meeting) {
    const front::FrontFace& face = front.face(f);
    const IndexedTriangle other{face.v, {points[face.v[0]], points[face.v[1]], points[face.v[2]]}};
    for (int i = 0; i < 3; ++i) {
      if (c.closes[i] >= 0) continue;  // it is a front face: no conflict by invariant
      if (!CGAL::do_overlap(face.box, side_boxes[i])) continue;
      if (predicates::triangles_conflict(sides[i], other)) {
        blocker = front::Blocker::face(f);
        return false;
      }
    }
  }
  // A front vertex in the closed tet belongs to a face whose box meets it.
  for (int f : meeting) {
    const front::FrontFace& face = front.face(f);
    for (int q : face.v) {
      if (is_tet_vertex(c, q)) continue;
      const Point& pq = points[q];
      if (!CGAL::do_overlap(pq.bbox(), tet_box)) continue;
      if (predicates::in_closed_tet(pq, a, b, cc, p)) {
        blocker = front::Blocker::node(q);  // inside while it is a front node
        return false;
      }
    }
  }
  return true;
}

}  // namespace tetfront::stages
