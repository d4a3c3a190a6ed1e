#include "stages/star_fill.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <unordered_map>

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include "stages/candidate.h"
#include "stages/neighbourhood.h"

namespace tetfront::stages {
namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The kernel centre of front faces `faces`.
std::optional<Point> front_kernel_centre(const BuildState& s, const std::vector<int>& faces) {
  std::vector<std::array<int, 3>> triangles;
  for (int f : faces) triangles.push_back(s.front.face(f).v);
  return kernel_centre(s.points, triangles);
}

bool sees_every_face(const BuildState& s, const std::vector<int>& faces, const Point& p) {
  for (int f : faces) {
    const auto& v = s.front.face(f).v;
    if (CGAL::orientation(s.points[v[0]], s.points[v[1]], s.points[v[2]], p) != CGAL::POSITIVE)
      return false;
  }
  return true;
}

// Adds the star tets one by one, each checked by V1-V2; stops at the first
// that fails (none should: the centre sees every face).
bool fill_star(BuildState& s, const std::vector<int>& faces, const Point& centre) {
  const int apex = s.add_point(centre);
  for (int f : faces) {
    if (!s.front.alive(f)) continue;
    if (!tet_to_point_is_valid(s, f, apex, centre)) return false;
    s.add_tet(f, apex, 2);
  }
  return true;
}

}  // namespace

std::optional<Point> kernel_centre(const std::vector<Point>& points,
                                   const std::vector<std::array<int, 3>>& triangles) {
  if (triangles.empty()) return std::nullopt;
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0, false, 0);
  CGAL::Bbox_3 box;
  for (int i = 0; i < int(triangles.size()); ++i) {
    const std::array<int, 3>& v = triangles[i];
    const Point& a = points[v[0]];
    const Vector n = CGAL::cross_product(points[v[1]] - a, points[v[2]] - a);
    const double length = std::sqrt(n.squared_length());
    // A face so thin that its normal rounds to zero (or overflows) has no
    // plane to write: the LP's exact numbers cannot take a NaN or inf.
    if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
    const Vector unit = n / length;
    // n·x - t >= n·a, written as -n·x + t <= -n·a.
    for (int d = 0; d < 3; ++d) lp.set_a(d, i, -unit[d]);
    lp.set_a(3, i, 1.0);
    lp.set_b(i, -(unit * (a - CGAL::ORIGIN)));
    box += a.bbox() + points[v[1]].bbox() + points[v[2]].bbox();
  }
  lp.set_u(3, true, box.xmax() - box.xmin() + box.ymax() - box.ymin() + box.zmax() - box.zmin());
  lp.set_c(3, -1.0);  // maximise t
  const auto solution = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!solution.is_optimal()) return std::nullopt;
  double x[4];
  auto it = solution.variable_values_begin();
  for (int d = 0; d < 4; ++d, ++it) x[d] = CGAL::to_double(*it);
  if (!(x[3] > 0)) return std::nullopt;
  return Point(x[0], x[1], x[2]);
}

bool tet_to_point_is_valid(const BuildState& s, int face, int apex, const Point& p) {
  Candidate c;
  int face_blocker = -1;  // no retry here: a fallback reads only the verdict
  if (!make_candidate(s.front, s.front.face(face).v, apex, p, c, face_blocker)) return false;
  front::Blocker blocker;
  Neighbourhood near;
  near.base = face;
  return is_valid(s.points, s.front, near, c, blocker);
}

std::vector<std::vector<int>> front_components(const front::Front& front) {
  const std::vector<int> alive = front.alive_faces();
  std::vector<int> parent(alive.size());
  for (int i = 0; i < int(alive.size()); ++i) parent[i] = i;
  std::unordered_map<std::uint64_t, int> first_face_of_edge;
  for (int i = 0; i < int(alive.size()); ++i) {
    const auto& v = front.face(alive[i]).v;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t key = front::Front::edge_key(v[k], v[(k + 1) % 3]);
      const auto [it, inserted] = first_face_of_edge.emplace(key, i);
      if (!inserted) parent[find_root(parent, i)] = find_root(parent, it->second);
    }
  }
  std::vector<std::vector<int>> groups(alive.size());
  for (int i = 0; i < int(alive.size()); ++i) groups[find_root(parent, i)].push_back(alive[i]);
  std::vector<std::vector<int>> components;
  for (auto& g : groups)
    if (!g.empty()) components.push_back(std::move(g));
  return components;
}

int fill_star_shaped_cavities(BuildState& s) {
  int filled = 0;
  for (const std::vector<int>& faces : front_components(s.front)) {
    const std::optional<Point> centre = front_kernel_centre(s, faces);
    if (!centre || !sees_every_face(s, faces, *centre)) continue;
    if (fill_star(s, faces, *centre)) ++filled;
  }
  return filled;
}

}  // namespace tetfront::stages
