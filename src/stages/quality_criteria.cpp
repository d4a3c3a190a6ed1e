// Quality criterion Q2-Q7 (paper Def. 6). Inexact: these only steer the
// shape of the mesh; validity is decided exactly elsewhere.
#include <algorithm>
#include <cmath>

#include "numerics/face_normal.h"
#include "quality/distances.h"
#include "stages/candidate.h"

namespace tetfront::stages {
namespace {

struct SideFace {
  std::array<int, 3> v;
  std::array<Point, 3> p;
  Vector unit_normal;  // outward from E
  std::array<int, 3> corner;  // v[j] is E's vertex corner[j] (see kSideCorners)
  int mask;                   // the bits 1 << corner[j]
};

// E's vertices by number: base 0, 1, 2 and the apex 3. side_faces(c)[i]
// is made of these (it leaves out base vertex i).
constexpr std::array<std::array<int, 3>, 3> kSideCorners{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}}};

using IncidentFace = Neighbourhood::IncidentFace;

class CriteriaCheck {
 public:
  CriteriaCheck(const std::vector<Point>& points, const front::Front& front,
                const Neighbourhood& near, const Candidate& c, const LoopCriteria& k,
                double length, const std::vector<int>& sphere_nodes, Failure& failure)
      : faces_(near.scratch.reach_faces), nodes_(near.scratch.reach_nodes), points_(points),
        front_(front), near_(near), c_(c), k_(k), length_(length),
        sphere_nodes_(sphere_nodes), failure_(failure) {
    failure_ = Failure{};
    faces_.clear();
    nodes_.clear();
    const auto faces = side_faces(c);
    for (int i = 0; i < 3; ++i) {
      if (c.closes[i] >= 0) continue;  // closes: leaves the front
      SideFace s;
      s.v = faces[i];
      for (int j = 0; j < 3; ++j) s.p[j] = point(s.v[j]);
      s.corner = kSideCorners[i];
      s.mask = (1 << s.corner[0]) | (1 << s.corner[1]) | (1 << s.corner[2]);
      s.unit_normal = numerics::unit_face_normal(s.p[0], s.p[1], s.p[2]);
      open_sides_[open_count_++] = s;
    }
    // Only front items within the largest bound of E's box can fail a test.
    const double reach = criteria_reach(k, length);
    reach_box_ = grown(points[c.base[0]].bbox() + points[c.base[1]].bbox() +
                           points[c.base[2]].bbox() + c.apex_point.bbox(),
                       reach);
    needs_reach_ = reach > 0 || k.min_face_face_angle > 0 || k.min_face_edge_angle > 0;
  }

  bool all() {
    // Q3 on the search sphere's nodes alone rejects a third of the
    // candidates before their reach is gathered; those nodes are in it.
    if (!sphere_nodes_edge_point_ok()) return false;
    // Q6-Q7 read only the faces around E's vertices, not the reach: first,
    // they spare most gathers. The verdict is the same (every test must pass).
    if (!face_edge_angle_ok() || !face_face_angle_ok()) return false;
    if (needs_reach_) gather_in_reach();
    return edge_point_and_edge_edge_ok() && face_point_ok() && point_face_ok();
  }

 private:
  const Point& point(int id) const { return id < 0 ? c_.apex_point : points_[id]; }
  bool in_tet(int q) const {
    return q == c_.apex || q == c_.base[0] || q == c_.base[1] || q == c_.base[2];
  }
  // True if the boxes of segments pq and uw are at least `gap` apart on an axis.
  static bool boxes_apart(const Point& p, const Point& q, const Point& u, const Point& w,
                          double gap) {
    for (int i = 0; i < 3; ++i) {
      const double lo1 = std::min(p[i], q[i]), hi1 = std::max(p[i], q[i]);
      const double lo2 = std::min(u[i], w[i]), hi2 = std::max(u[i], w[i]);
      if (lo2 - hi1 >= gap || lo1 - hi2 >= gap) return true;
    }
    return false;
  }
  bool closes(int f) const {
    return c_.closes[0] == f || c_.closes[1] == f || c_.closes[2] == f;
  }
  static bool has(const std::array<int, 3>& v, int q) {
    return v[0] == q || v[1] == q || v[2] == q;
  }

  // The near faces and nodes in reach_box_. A node in it belongs to a face
  // whose box meets it.
  void gather_in_reach() {
    faces_meeting(front_, near_, reach_box_, faces_);
    Neighbourhood::Scratch& s = near_.scratch;
    ++s.stamp;
    for (int f : faces_)
      for (int q : front_.face(f).v) {
        if (q >= int(s.node_stamp.size())) s.node_stamp.resize(2 * q + 16, 0);
        if (s.node_stamp[q] == s.stamp) continue;
        s.node_stamp[q] = s.stamp;
        if (!in_tet(q) && CGAL::do_overlap(points_[q].bbox(), reach_box_))
          nodes_.push_back(q);
      }
  }

  // The front faces with a vertex of E, base left out: the only ones that
  // share a vertex or an edge with a new face, which Q6 and Q7 need.
  const std::vector<IncidentFace>& incident_faces() const {
    std::vector<IncidentFace>& out = near_.scratch.incident;
    if (incident_ready_) return out;
    out.clear();
    Neighbourhood::Scratch& s = near_.scratch;
    ++s.face_stamp_now;  // each face once, in the order met (no sort)
    auto add_faces_around = [&](int x) {
      for (int f : front_.faces_around(x)) {
        if (f >= int(s.face_stamp.size())) s.face_stamp.resize(2 * f + 16, 0);
        if (s.face_stamp[f] == s.face_stamp_now || f == near_.base) continue;
        s.face_stamp[f] = s.face_stamp_now;
        IncidentFace face{f, {}, 0};
        for (int j = 0; j < 3; ++j) {
          face.corner[j] = corner_of(front_.face(f).v[j]);
          if (face.corner[j] >= 0) face.mask |= 1 << face.corner[j];
        }
        out.push_back(face);
      }
    };
    for (int x : c_.base) add_faces_around(x);
    if (c_.apex >= 0) add_faces_around(c_.apex);
    incident_ready_ = true;
    return out;
  }

  // Which of E's vertices q is (see kSideCorners), or -1.
  int corner_of(int q) const {
    for (int i = 0; i < 3; ++i)
      if (q == c_.base[i]) return i;
    return q == c_.apex && q >= 0 ? 3 : -1;
  }

  // Records what failed the test (a face, a node or an edge of the front)
  // and the value it measured.
  bool blocked_by(front::Blocker blocker, front::FailedTest test, double measure) const {
    failure_ = {blocker, test, measure};
    return false;
  }
  bool blocked_by_face(int face, front::FailedTest test, double measure) const {
    return blocked_by(front::Blocker::face(face), test, measure);
  }
  bool blocked_by_node(int node, front::FailedTest test, double measure) const {
    return blocked_by(front::Blocker::node(node), test, measure);
  }
  bool blocked_by_edge(int u, int w, front::FailedTest test, double measure) const {
    return blocked_by(front::Blocker::edge(u, w), test, measure);
  }


  // Q2: min d_fp, new faces to the front nodes over them (E's own vertices
  // excluded). A node whose nearest point is on an edge of the face is left
  // to Q3 (new edges) or was accepted with that edge (front edges).
  bool face_point_ok() const {
    const double bound = k_.min_face_point * length_;
    if (bound <= 0) return true;
    double distance = 0;
    for (int q : nodes_) {
      for (const SideFace& s : open_sides())
        if (over_face_closer_than(s, points_[q], bound, distance))
          return blocked_by_node(q, front::FailedTest::face_point, distance);
    }
    return true;
  }

  static bool over_face_closer_than(const SideFace& s, const Point& q, double bound,
                                    double& distance) {
    distance = std::abs((q - s.p[0]) * s.unit_normal);
    if (distance >= bound) return false;
    for (int i = 0; i < 3; ++i) {
      const Vector edge = s.p[(i + 1) % 3] - s.p[i];
      if (CGAL::cross_product(edge, q - s.p[i]) * s.unit_normal < 0) return false;
    }
    return true;
  }

  // True if `inner` grown by `gap` misses `outer` on some axis: nothing in
  // the one is closer than gap to anything in the other.
  static bool apart(const CGAL::Bbox_3& inner, const CGAL::Bbox_3& outer, double gap) {
    for (int i = 0; i < 3; ++i)
      if (outer.min(i) - inner.max(i) >= gap || inner.min(i) - outer.max(i) >= gap) return true;
    return false;
  }

  // The new edges are a-p, b-p, c-p but those on the front already.
  bool is_new_edge(int x) const { return c_.apex < 0 || front_.edge_count(x, c_.apex) == 0; }

  // Q3's test of one node against new edge xy (whose box is edge_box).
  bool closer_than(int q, int x, int y, const CGAL::Bbox_3& edge_box, double bound,
                   double& distance) const {
    if (apart(edge_box, points_[q].bbox(), bound)) return false;
    distance = quality::point_segment_distance(points_[q], point(x), point(y));
    return distance < bound;
  }

  // Q3 on the search sphere's nodes (blocker: the failing node of least
  // index, where a scan in index order stops; the list comes in its index's
  // order, as sorting it per base face took 8% of a thin CAD part's time).
  bool sphere_nodes_edge_point_ok() const {
    const double bound = k_.min_edge_point * length_;
    if (bound <= 0) return true;
    for (int x : c_.base) {
      if (!is_new_edge(x)) continue;
      const CGAL::Bbox_3 edge_box = point(x).bbox() + c_.apex_point.bbox();
      int blocker = -1;
      double blocker_distance = 0, distance = 0;
      for (int q : sphere_nodes_)
        if ((blocker < 0 || q < blocker) && !in_tet(q) &&
            closer_than(q, x, c_.apex, edge_box, bound, distance))
          blocker = q, blocker_distance = distance;
      if (blocker >= 0)
        return blocked_by_node(blocker, front::FailedTest::edge_point, blocker_distance);
    }
    return true;
  }

  // Q3: min d_lp, new edges to front nodes; Q4: min d_ll, new edges to
  // front edges without a common vertex. E's own vertices and edges are
  // left out: E's shape is Q1's business.
  bool edge_point_and_edge_edge_ok() const {
    for (int x : c_.base)
      if (is_new_edge(x) && !new_edge_ok(x, c_.apex)) return false;
    return true;
  }

  bool new_edge_ok(int x, int y) const {
    const double point_bound = k_.min_edge_point * length_;
    const double edge_bound = k_.min_edge_edge * length_;
    const Point& px = point(x);
    const Point& py = point(y);
    const CGAL::Bbox_3 edge_box = px.bbox() + py.bbox();
    double distance = 0;
    if (point_bound > 0)
      for (int q : nodes_)
        if (closer_than(q, x, y, edge_box, point_bound, distance))
          return blocked_by_node(q, front::FailedTest::edge_point, distance);
    if (edge_bound <= 0) return true;
    for (int f : faces_) {
      const front::FrontFace& face = front_.face(f);
      if (apart(edge_box, front_.box(f), edge_bound)) continue;  // so are its edges
      for (int i = 0; i < 3; ++i) {
        const int u = face.v[i], w = face.v[(i + 1) % 3];
        if (u == x || u == y || w == x || w == y || (in_tet(u) && in_tet(w))) continue;
        if (boxes_apart(px, py, points_[u], points_[w], edge_bound)) continue;
        distance = quality::segment_segment_distance(px, py, points_[u], points_[w]);
        if (distance < edge_bound)
          return blocked_by_edge(u, w, front::FailedTest::edge_edge, distance);
      }
    }
    return true;
  }

  // Q5: min d_pf, a new node to the front faces away from the base face.
  bool point_face_ok() const {
    const double bound = k_.min_point_face * length_;
    if (c_.apex >= 0 || bound <= 0) return true;
    for (int f : faces_) {
      const auto& v = front_.face(f).v;
      if (has(v, c_.base[0]) || has(v, c_.base[1]) || has(v, c_.base[2])) continue;
      const double distance = quality::point_triangle_distance(
          c_.apex_point, points_[v[0]], points_[v[1]], points_[v[2]]);
      if (distance < bound) return blocked_by_face(f, front::FailedTest::point_face, distance);
    }
    return true;
  }

  // Q6: min θ_fl. A front edge from a vertex of a new face that rises over
  // that face (its projection falls inside the face's corner) must make at
  // least θ_fl with it; edges outside the corner cannot pinch the face.
  bool face_edge_angle_ok() const {
    if (k_.min_face_edge_angle <= 0) return true;
    const double sin_bound = std::sin(k_.min_face_edge_angle);
    const std::vector<IncidentFace>& incident = incident_faces();
    for (const SideFace& s : open_sides())
      for (const IncidentFace& f : incident) {
        if ((f.mask & s.mask) == 0) continue;  // no edge from a vertex of s
        const auto& v = front_.face(f.id).v;
        for (int i = 0; i < 3; ++i) {
          const int cu = f.corner[i], cw = f.corner[(i + 1) % 3];
          const bool hu = cu >= 0 && (s.mask >> cu & 1), hw = cw >= 0 && (s.mask >> cw & 1);
          if (hu == hw) continue;
          const int u = v[i], w = v[(i + 1) % 3];
          double sine = 0;
          if (!rises_steeply(s, hu ? u : w, hu ? w : u, sin_bound, sine))
            return blocked_by_edge(u, w, front::FailedTest::face_edge_angle, sine);
        }
      }
    return true;
  }

  // `sine`: of the edge's angle with the face, where it rises over the corner.
  bool rises_steeply(const SideFace& s, int corner, int tip, double sin_bound,
                     double& sine) const {
    const int i = s.v[0] == corner ? 0 : (s.v[1] == corner ? 1 : 2);
    const Vector d = points_[tip] - s.p[i];
    const double height = d * s.unit_normal;
    if (height <= 0) return true;
    const Vector in_plane = d - height * s.unit_normal;
    const Vector e1 = s.p[(i + 1) % 3] - s.p[i];
    const Vector e2 = s.p[(i + 2) % 3] - s.p[i];
    const bool over_corner = CGAL::cross_product(e1, in_plane) * s.unit_normal >= 0 &&
                             CGAL::cross_product(in_plane, e2) * s.unit_normal >= 0;
    if (!over_corner) return true;
    sine = height / std::sqrt(d.squared_length());
    return sine >= sin_bound;
  }

  // Q7: min θ_ff, the empty wedge between a new face and a front face
  // sharing one of its edges, measured on the new face's outer side.
  bool face_face_angle_ok() const {
    if (k_.min_face_face_angle <= 0) return true;
    const std::vector<IncidentFace>& incident = incident_faces();
    for (const SideFace& s : open_sides())
      for (const IncidentFace& f : incident) {
        const int shared = f.mask & s.mask;
        if ((shared & (shared - 1)) == 0 || closes(f.id)) continue;  // no edge of s
        const auto& v = front_.face(f.id).v;
        for (int i = 0; i < 3; ++i) {
          const int edge = (1 << s.corner[i]) | (1 << s.corner[(i + 1) % 3]);
          if ((f.mask & edge) != edge) continue;
          // f's third vertex: the one not on the shared edge.
          int j = 0;
          while (f.corner[j] >= 0 && (edge >> f.corner[j] & 1)) ++j;
          const double angle = wedge_angle(s, i, points_[v[j]]);
          if (angle < k_.min_face_face_angle)
            return blocked_by_face(f.id, front::FailedTest::face_face_angle, angle);
        }
      }
    return true;
  }

  // Angle from the half-plane of s (edge i) to the one through `apex`,
  // turning towards s's outward normal, in [0, 2π).
  double wedge_angle(const SideFace& s, int i, const Point& apex) const {
    const Point& u = s.p[i];
    const Vector axis = s.p[(i + 1) % 3] - u;
    const double axis_sq = axis.squared_length();
    auto across = [&](const Vector& d) { return d - ((d * axis) / axis_sq) * axis; };
    const Vector own = across(s.p[(i + 2) % 3] - u);
    const Vector other = across(apex - u);
    const double x = other * own / std::sqrt(own.squared_length());
    const double y = other * s.unit_normal;
    const double angle = std::atan2(y, x);
    return angle < 0 ? angle + 2 * M_PI : angle;
  }

  CGAL::Bbox_3 reach_box_;  // E's box grown by the largest distance bound
  std::vector<int>& faces_;  // the near front faces within reach_box_
  std::vector<int>& nodes_;  // the front nodes within reach_box_, E's own left out
  const std::vector<Point>& points_;
  const front::Front& front_;
  const Neighbourhood& near_;
  const Candidate& c_;
  const LoopCriteria& k_;
  const double length_;
  const std::vector<int>& sphere_nodes_;  // the front nodes in the search sphere's box
  Failure& failure_;
  // The faces of E that stay on the front (not closing), without allocation.
  std::array<SideFace, 3> open_sides_;
  int open_count_ = 0;
  bool needs_reach_;  // some bound or angle needs the front within reach
  mutable bool incident_ready_ = false;
  struct Sides {
    const SideFace *b, *e;
    const SideFace* begin() const { return b; }
    const SideFace* end() const { return e; }
  };
  Sides open_sides() const { return {open_sides_.data(), open_sides_.data() + open_count_}; }
};

}  // namespace

double criteria_reach(const LoopCriteria& k, double length) {
  return std::max({k.min_face_point, k.min_edge_point, k.min_edge_edge, k.min_point_face}) *
         length;
}

bool is_suitable(const std::vector<Point>& points, const front::Front& front,
                 const Neighbourhood& near, const Candidate& c, const LoopCriteria& criteria,
                 double length, const std::vector<int>& sphere_nodes, Failure& failure) {
  return CriteriaCheck(points, front, near, c, criteria, length, sphere_nodes, failure).all();
}

bool still_fails(const LoopCriteria& k, double length, front::FailedTest test,
                 double measure) {
  double bound = 0;
  switch (test) {
    case front::FailedTest::validity: return true;
    case front::FailedTest::face_point: bound = k.min_face_point * length; break;
    case front::FailedTest::edge_point: bound = k.min_edge_point * length; break;
    case front::FailedTest::edge_edge: bound = k.min_edge_edge * length; break;
    case front::FailedTest::point_face: bound = k.min_point_face * length; break;
    case front::FailedTest::face_edge_angle: bound = std::sin(k.min_face_edge_angle); break;
    case front::FailedTest::face_face_angle: bound = k.min_face_face_angle; break;
  }
  return bound > 0 && measure < bound;
}

}  // namespace tetfront::stages
