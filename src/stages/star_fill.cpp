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

// One face's plane: the unit inward normal n and the offset n·a.
struct Plane {
  Vector normal;
  double offset;
};

// Faces in the first LP: one with the most aligned normal per axis and
// diagonal direction, then every stride-th face (a cheap spread).
std::vector<int> first_active_planes(const std::vector<Plane>& planes) {
  constexpr int kSpread = 32;
  std::vector<int> active;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const Vector d(dx, dy, dz);
        int best = 0;
        for (int i = 1; i < int(planes.size()); ++i)
          if (planes[i].normal * d > planes[best].normal * d) best = i;
        active.push_back(best);
      }
  const int stride = std::max(1, int(planes.size()) / kSpread);
  for (int i = 0; i < int(planes.size()); i += stride) active.push_back(i);
  std::sort(active.begin(), active.end());
  active.erase(std::unique(active.begin(), active.end()), active.end());
  return active;
}

// max t subject to n·x - t >= n·a over the `active` planes, with x in `box`
// and t <= `t_max`, exactly; the optimum (x, t) or nullopt when none exists.
std::optional<std::array<double, 4>> chebyshev_lp(const std::vector<Plane>& planes,
                                                  const std::vector<int>& active,
                                                  const CGAL::Bbox_3& box, double t_max) {
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0, false, 0);
  for (int row = 0; row < int(active.size()); ++row) {
    const Plane& p = planes[active[row]];
    // Written as -n·x + t <= -n·a.
    for (int d = 0; d < 3; ++d) lp.set_a(d, row, -p.normal[d]);
    lp.set_a(3, row, 1.0);
    lp.set_b(row, -p.offset);
  }
  for (int d = 0; d < 3; ++d) {
    lp.set_l(d, true, box.min(d));
    lp.set_u(d, true, box.max(d));
  }
  lp.set_u(3, true, t_max);
  lp.set_c(3, -1.0);  // maximise t
  const auto solution = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!solution.is_optimal()) return std::nullopt;
  std::array<double, 4> x;
  auto it = solution.variable_values_begin();
  for (int d = 0; d < 4; ++d, ++it) x[d] = CGAL::to_double(*it);
  return x;
}

// The planes not in `active` that (x, t) violates in floating point, worst
// first, at most max(64, |active|) of them: the next LP's new rows.
std::vector<int> violated_planes(const std::vector<Plane>& planes,
                                 const std::vector<int>& active,
                                 const std::array<double, 4>& x) {
  const Vector p(x[0], x[1], x[2]);
  std::vector<std::pair<double, int>> violated;
  std::size_t next_active = 0;
  for (int i = 0; i < int(planes.size()); ++i) {
    if (next_active < active.size() && active[next_active] == i) {
      ++next_active;
      continue;
    }
    const double slack = planes[i].normal * p - planes[i].offset - x[3];
    if (slack < 0) violated.emplace_back(slack, i);
  }
  const std::size_t keep = std::max<std::size_t>(64, active.size());
  if (violated.size() > keep) {
    std::nth_element(violated.begin(), violated.begin() + keep, violated.end());
    violated.resize(keep);
  }
  std::vector<int> rows;
  for (const auto& v : violated) rows.push_back(v.second);
  return rows;
}

}  // namespace

std::optional<Point> kernel_centre(const std::vector<Point>& points,
                                   const std::vector<std::array<int, 3>>& triangles) {
  if (triangles.empty()) return std::nullopt;
  std::vector<Plane> planes;
  planes.reserve(triangles.size());
  CGAL::Bbox_3 box;
  for (const std::array<int, 3>& v : triangles) {
    const Point& a = points[v[0]];
    const Vector n = CGAL::cross_product(points[v[1]] - a, points[v[2]] - a);
    const double length = std::sqrt(n.squared_length());
    // A face so thin that its normal rounds to zero (or overflows) has no
    // plane to write: the LP's exact numbers cannot take a NaN or inf.
    if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
    const Vector unit = n / length;
    planes.push_back({unit, unit * (a - CGAL::ORIGIN)});
    box += a.bbox() + points[v[1]].bbox() + points[v[2]].bbox();
  }
  const double t_max = box.xmax() - box.xmin() + box.ymax() - box.ymin() + box.zmax() - box.zmin();
  // Cutting planes: a cavity of thousands of faces made one exact LP take
  // minutes. An LP over some planes bounds the full optimum from above, so
  // t <= 0 ends it; otherwise the planes its optimum violates join the next.
  std::vector<int> active = first_active_planes(planes);
  for (;;) {  // each round adds a plane: at most |planes| rounds
    const std::optional<std::array<double, 4>> x = chebyshev_lp(planes, active, box, t_max);
    if (!x || !((*x)[3] > 0)) return std::nullopt;
    const std::vector<int> rows = violated_planes(planes, active, *x);
    if (rows.empty()) return Point((*x)[0], (*x)[1], (*x)[2]);
    active.insert(active.end(), rows.begin(), rows.end());
    std::sort(active.begin(), active.end());
  }
}

bool tet_to_point_is_valid(const BuildState& s, int face, int apex, const Point& p) {
  Neighbourhood near;
  return tet_to_point_is_valid(s, face, apex, p, near);
}

bool tet_to_point_is_valid(const BuildState& s, int face, int apex, const Point& p,
                           Neighbourhood& probe) {
  Candidate c;
  int face_blocker = -1;  // no retry here: a fallback reads only the verdict
  if (!make_candidate(s.front, s.front.face(face).v, apex, p, c, face_blocker)) return false;
  front::Blocker blocker;
  probe.base = face;
  probe.fetched = false;  // nothing fetched: every query asks the tree
  probe.due = false;
  return is_valid(s.points, s.front, probe, c, blocker);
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
