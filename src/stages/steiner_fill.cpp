#include "stages/steiner_fill.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>

#include "stages/candidate.h"
#include "stages/neighbourhood.h"
#include "stages/star_fill.h"

namespace tetfront::stages {
namespace {

// Candidate positions are constructions in doubles: only the tets built on
// them are decided, exactly, by V1-V2.

// A candidate is scored on this many nearest faces, so that scoring costs
// O(faces) validity tests per candidate at most, not O(faces²) in all.
constexpr std::size_t kFacesScored = 48;

Vector unit_normal(const BuildState& s, const std::array<int, 3>& v) {
  const Point& a = s.points[v[0]];
  const Vector n = CGAL::cross_product(s.points[v[1]] - a, s.points[v[2]] - a);
  return n / std::sqrt(n.squared_length());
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
// ray meets: the middle of the cavity's thickness there.
std::optional<Point> across_face(const BuildState& s, const std::vector<int>& faces, int f) {
  const auto& v = s.front.face(f).v;
  const Point o = centroid(s, v);
  const Vector n = unit_normal(s, v);
  std::optional<double> best;
  for (int g : faces) {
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
  const Vector d1 = q - p, d2 = s - r, w = p - r;
  const double a = d1 * d1, e = d2 * d2, b = d1 * d2, c = d1 * w, f = d2 * w;
  const double denom = a * e - b * b;
  double t1 = denom > 1e-300 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t2 = (b * t1 + f) / e;
  if (t2 < 0 || t2 > 1) {
    t2 = std::clamp(t2, 0.0, 1.0);
    t1 = std::clamp((b * t2 - c) / a, 0.0, 1.0);
  }
  const Point x = p + d1 * t1, y = r + d2 * t2;
  return {CGAL::midpoint(x, y), std::sqrt(CGAL::squared_distance(x, y))};
}

// For each edge of the component, the midpoint to its closest edge with no
// shared vertex: where two reflex edges pass each other, as in Chazelle's
// polyhedron, the cavity is thinnest.
void between_edges(const BuildState& s, const std::vector<int>& faces, std::vector<Point>& out) {
  std::set<std::pair<int, int>> unique;
  for (int f : faces) {
    const auto& v = s.front.face(f).v;
    for (int k = 0; k < 3; ++k)
      unique.emplace(std::min(v[k], v[(k + 1) % 3]), std::max(v[k], v[(k + 1) % 3]));
  }
  const std::vector<std::pair<int, int>> edges(unique.begin(), unique.end());
  for (const auto& [a, b] : edges) {
    std::optional<std::pair<Point, double>> best;
    for (const auto& [c, d] : edges) {
      if (a == c || a == d || b == c || b == d) continue;
      const auto m = closest_midpoint(s.points[a], s.points[b], s.points[c], s.points[d]);
      if (!best || m.second < best->second) best = m;
    }
    if (best) out.push_back(best->first);
  }
}

std::vector<Point> candidate_points(const BuildState& s, const std::vector<int>& faces) {
  std::vector<Point> out;
  for (int f : faces)
    if (const std::optional<Point> p = across_face(s, faces, f)) out.push_back(*p);
  between_edges(s, faces, out);
  return out;
}

// V1-V2 of the tet joining face f to the point (index `apex`, or -1 if new).
bool tet_is_valid(const BuildState& s, int f, int apex, const Point& p) {
  Candidate c;
  int blocker = -1;
  if (!make_candidate(s.front, s.front.face(f).v, apex, p, c, blocker)) return false;
  Neighbourhood near;
  near.base = f;
  return is_valid(s.points, s.front, near, c, blocker);
}

// The component's faces nearest to p (by centroid, ties by id), at most
// `limit` of them: a point where the cavity is narrow serves its neighbours.
std::vector<int> nearest_faces(const BuildState& s, const std::vector<int>& faces,
                               const Point& p, std::size_t limit) {
  std::vector<std::pair<double, int>> order;
  for (int f : faces)
    order.emplace_back(CGAL::squared_distance(p, centroid(s, s.front.face(f).v)), f);
  const std::size_t n = std::min(limit, order.size());
  std::partial_sort(order.begin(), order.begin() + n, order.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(order[i].second);
  return out;
}

int faces_seeing(const BuildState& s, const std::vector<int>& faces, const Point& p) {
  int n = 0;
  for (int f : nearest_faces(s, faces, p, kFacesScored)) n += tet_is_valid(s, f, -1, p);
  return n;
}

// Joins the new point to the component's faces, nearest first, each tet
// checked against the front as it is then.
int fill_from(BuildState& s, const std::vector<int>& faces, const Point& p) {
  const int apex = s.add_point(p);
  int made = 0;
  for (int f : nearest_faces(s, faces, p, faces.size())) {
    if (!s.front.alive(f) || !tet_is_valid(s, f, apex, p)) continue;
    s.add_tet(f, apex, 2);
    ++made;
  }
  return made;
}

}  // namespace

int fill_from_steiner_points(BuildState& s, int max_faces) {
  int used = 0;
  for (const std::vector<int>& faces : front_components(s.front)) {
    if (int(faces.size()) > max_faces) continue;
    std::optional<Point> best;
    int best_seen = 0;
    for (const Point& p : candidate_points(s, faces)) {
      const int seen = faces_seeing(s, faces, p);
      if (seen > best_seen) best = p, best_seen = seen;
    }
    if (best && fill_from(s, faces, *best) > 0) ++used;
  }
  return used;
}

}  // namespace tetfront::stages
