#include "stages/steiner_fill.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_set>
#include <utility>

#include "numerics/face_normal.h"
#include "quality/distances.h"
#include "stages/neighbourhood.h"
#include "stages/star_fill.h"

namespace tetfront::stages {
namespace {

// Candidate positions are constructions in doubles: only the tets built on
// them are decided, exactly, by V1-V2.

// A candidate is scored on at most this many nearest faces.
constexpr std::size_t kFacesScored = 48;
// Everything a candidate looks at lies within this many x the local target
// size of the face it came from: a Steiner point serves its neighbours, and
// the cost stays linear in the component's size.
constexpr double kReach = 2.0;

// One component and what its candidates may look at.
struct Component {
  const std::vector<int>& faces;
  std::unordered_set<int> members;
  // The component's faces whose boxes meet `box`, sorted by id.
  std::vector<int> near(const BuildState& s, const CGAL::Bbox_3& box) const {
    std::vector<int> out;
    s.front.faces_near(box, out);
    out.erase(std::remove_if(out.begin(), out.end(), [&](int f) { return !members.count(f); }),
              out.end());
    std::sort(out.begin(), out.end());
    return out;
  }
};

struct SteinerCandidate {
  Point p;
  double reach = 0;
  std::vector<int> sees;  // the faces with a valid tet to p when scored
};

Vector unit_normal(const BuildState& s, const std::array<int, 3>& v) {
  return numerics::unit_face_normal(s.points[v[0]], s.points[v[1]], s.points[v[2]]);
}

Point centroid(const BuildState& s, const std::array<int, 3>& v) {
  return CGAL::centroid(s.points[v[0]], s.points[v[1]], s.points[v[2]]);
}

// The ray parameter t > 0 at which o + t d meets triangle v (Möller-Trumbore).
std::optional<double> ray_hit(const BuildState& s, const Point& o, const Vector& d,
                              const std::array<int, 3>& v) {
  const Point& a = s.points[v[0]];
  const Vector e1 = s.points[v[1]] - a, e2 = s.points[v[2]] - a;
  const Vector p = CGAL::cross_product(d, e2);
  const double det = e1 * p;
  if (std::abs(det) < 1e-300) return std::nullopt;
  const Vector to = o - a;
  const double u = (to * p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vector q = CGAL::cross_product(to, e1);
  const double w = (d * q) / det;
  if (w < 0 || u + w > 1) return std::nullopt;
  const double t = (e2 * q) / det;
  if (!(t > 0)) return std::nullopt;
  return t;
}

// Halfway between the face's centroid and the first other face its normal
// ray meets within the reach: the middle of the cavity's thickness there.
std::optional<Point> across_face(const BuildState& s, const Component& c, int f, double reach) {
  const auto& v = s.front.face(f).v;
  const Point o = centroid(s, v);
  const Vector n = unit_normal(s, v);
  std::optional<double> best;
  for (int g : c.near(s, grown(s.front.box(f), reach))) {
    if (g == f) continue;
    const std::optional<double> t = ray_hit(s, o, n, s.front.face(g).v);
    if (t && (!best || *t < *best)) best = t;
  }
  if (!best) return std::nullopt;
  return o + n * (0.5 * *best);
}

// The midpoint of the closest points of segments pq and rs, and their distance.
std::pair<Point, double> closest_midpoint(const Point& p, const Point& q, const Point& r,
                                          const Point& s) {
  const auto [x, y] = quality::segment_segment_closest_points(p, q, r, s);
  return {CGAL::midpoint(x, y), std::sqrt(CGAL::squared_distance(x, y))};
}

using Edge = std::pair<int, int>;

// The faces' edges, each once, in increasing order (as a std::set would
// give them; sorting a vector is several times faster, and this runs for
// every edge of a component at every Steiner fill).
std::vector<Edge> edges_of(const BuildState& s, const std::vector<int>& faces) {
  std::vector<Edge> edges;
  edges.reserve(3 * faces.size());
  for (int f : faces) {
    const auto& v = s.front.face(f).v;
    for (int k = 0; k < 3; ++k)
      edges.emplace_back(std::min(v[k], v[(k + 1) % 3]), std::max(v[k], v[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The midpoint of the edge's closest approach to a nearby front edge with no
// shared vertex: where two reflex edges pass each other, as in Chazelle's
// polyhedron, the cavity is thinnest.
std::optional<Point> between_edges(const BuildState& s, const Component& c, const Edge& e,
                                   double reach) {
  const Point &a = s.points[e.first], &b = s.points[e.second];
  std::optional<std::pair<Point, double>> best;
  for (const auto& [x, y] : edges_of(s, c.near(s, grown(a.bbox() + b.bbox(), reach)))) {
    if (x == e.first || x == e.second || y == e.first || y == e.second) continue;
    const auto m = closest_midpoint(a, b, s.points[x], s.points[y]);
    if (!best || m.second < best->second) best = m;
  }
  if (!best) return std::nullopt;
  return best->first;
}

// The component's faces within the reach of p, nearest first (by centroid,
// ties by id), at most `limit` of them.
std::vector<int> nearest_faces(const BuildState& s, const Component& c, const Point& p,
                               double reach, std::size_t limit) {
  std::vector<std::pair<double, int>> order;
  for (int f : c.near(s, grown(p.bbox(), reach)))
    order.emplace_back(CGAL::squared_distance(p, centroid(s, s.front.face(f).v)), f);
  const std::size_t n = std::min(limit, order.size());
  std::partial_sort(order.begin(), order.begin() + n, order.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(order[i].second);
  return out;
}

void add_scored(const BuildState& s, const Component& c, const Point& p, double reach,
                std::vector<SteinerCandidate>& out) {
  if (!is_finite(p)) return;
  SteinerCandidate k{p, reach, {}};
  Neighbourhood probe;  // the front stays as it is while p is scored
  for (int f : nearest_faces(s, c, p, reach, kFacesScored))
    if (tet_to_point_is_valid(s, f, -1, p, probe)) k.sees.push_back(f);
  if (!k.sees.empty()) out.push_back(std::move(k));
}

// Every candidate of the component that some face sees, best first.
std::vector<SteinerCandidate> candidates(const BuildState& s, const Component& c) {
  std::vector<SteinerCandidate> out;
  for (int f : c.faces) {
    const double reach = kReach * s.face_size(f);
    if (const std::optional<Point> p = across_face(s, c, f, reach))
      add_scored(s, c, *p, reach, out);
  }
  for (const Edge& e : edges_of(s, c.faces)) {
    const Point mid = CGAL::midpoint(s.points[e.first], s.points[e.second]);
    const double reach = kReach * s.field.at(mid);
    if (const std::optional<Point> p = between_edges(s, c, e, reach))
      add_scored(s, c, *p, reach, out);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SteinerCandidate& a, const SteinerCandidate& b) {
                     return a.sees.size() > b.sees.size();
                   });
  return out;
}

// Joins the candidate's point to the faces within its reach, nearest first,
// each tet checked against the front as it is then. The point is added only
// once a tet to it is valid. Returns the number of tets made.
int fill_from(BuildState& s, const Component& c, const SteinerCandidate& k) {
  int apex = -1, made = 0;
  for (int f : nearest_faces(s, c, k.p, k.reach, c.faces.size())) {
    if (!s.front.alive(f) || !tet_to_point_is_valid(s, f, apex, k.p)) continue;
    if (apex < 0) apex = s.add_point(k.p);
    s.add_tet(f, apex, 2);
    ++made;
  }
  return made;
}

// Uses the candidates best first, each only while every face that saw it is
// still on the front and no point used here is nearer than the local size
// (reach / kReach), so that the points are not crowded together.
int fill_component(BuildState& s, const Component& c) {
  std::vector<Point> used;
  for (const SteinerCandidate& k : candidates(s, c)) {
    if (!std::all_of(k.sees.begin(), k.sees.end(), [&](int f) { return s.front.alive(f); }))
      continue;
    const double spacing = k.reach / kReach;
    if (std::any_of(used.begin(), used.end(), [&](const Point& q) {
          return CGAL::squared_distance(q, k.p) < spacing * spacing;
        }))
      continue;
    if (fill_from(s, c, k) > 0) used.push_back(k.p);
  }
  return int(used.size());
}

}  // namespace

int fill_from_steiner_points(BuildState& s, int max_faces) {
  int used = 0;
  for (const std::vector<int>& faces : front_components(s.front)) {
    if (int(faces.size()) > max_faces) continue;
    const Component c{faces, std::unordered_set<int>(faces.begin(), faces.end())};
    used += fill_component(s, c);
  }
  return used;
}

}  // namespace tetfront::stages
