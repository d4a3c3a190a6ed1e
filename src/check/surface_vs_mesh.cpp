// The mesh against the surface it should fill: its vertices are mesh
// vertices (same doubles), its triangles are exactly the boundary faces,
// oriented outward, and the volumes agree (a figure).
#include <algorithm>
#include <cmath>

#include "check/mesh_checks.h"

namespace tetfront::check {
namespace {

constexpr int kMissing = -1;

// For each surface vertex, the canonical mesh vertex at identical
// coordinates, or kMissing.
std::vector<int> match_vertices(const MeshState& s, const SurfaceMesh& surface) {
  std::vector<std::pair<Point3, int>> sorted;
  for (std::size_t v = 0; v < s.mesh.points.size(); ++v)
    if (s.finite[v] && s.canonical[v] == static_cast<int>(v))
      sorted.emplace_back(s.mesh.points[v], static_cast<int>(v));
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> match;
  match.reserve(surface.points.size());
  for (const Point3& p : surface.points) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(p, -1));
    match.push_back(it != sorted.end() && it->first == p ? it->second : kMissing);
  }
  return match;
}

void check_vertices_present(const MeshState& s, const SurfaceMesh& surface,
                            const std::vector<int>& match, DefectLog& log) {
  const int missing = log.open("surface_vertices_missing",
                               "surface vertices with no mesh vertex at their coordinates (lost or moved)");
  for (std::size_t v = 0; v < match.size(); ++v) {
    if (match[v] != kMissing) continue;
    log.note(missing, {static_cast<long long>(v)}, [&] {
      std::string text = "surface vertex " + std::to_string(v) + " at " + coordinates(surface.points[v]);
      if (v < s.mesh.points.size())
        text += "; mesh vertex " + std::to_string(v) + " is at " + coordinates(s.mesh.points[v]);
      return text;
    });
  }
}

Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

bool same_cycle(const Triangle& a, const Triangle& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

std::string triangle_text(const SurfaceMesh& surface, std::size_t f) {
  const Triangle& t = surface.triangles[f];
  std::string text = "surface triangle " + std::to_string(f) + " (vertices " +
                     index_list({t[0], t[1], t[2]}) + ") at";
  for (const int v : t) text += " " + coordinates(surface.points[v]);
  return text;
}

class BoundaryMatcher {
 public:
  BoundaryMatcher(const MeshState& s, const std::vector<BoundaryFace>& boundary,
                  const SurfaceMesh& surface, const std::vector<int>& match, DefectLog& log)
      : s_(s), boundary_(boundary), surface_(surface), match_(match), log_(log) {
    for (std::size_t i = 0; i < boundary.size(); ++i) keys_.emplace_back(sorted(boundary[i].v), i);
    std::sort(keys_.begin(), keys_.end());
    used_.assign(boundary.size(), 0);
  }

  void match_triangles() {
    const int lost = log_.open("surface_triangles_lost", "surface triangles that are not boundary faces");
    const int inward = log_.open("boundary_faces_inward", "surface triangles that are boundary faces oriented inward");
    for (std::size_t f = 0; f < surface_.triangles.size(); ++f) {
      const int i = boundary_index(surface_.triangles[f]);
      if (i < 0) {
        log_.note(lost, {static_cast<long long>(f)}, [&] { return triangle_text(surface_, f); });
        continue;
      }
      used_[i] = 1;
      if (!same_cycle(boundary_[i].v, mapped(surface_.triangles[f]))) {
        log_.note(inward, {static_cast<long long>(f)}, [&] { return triangle_text(surface_, f); });
        log_.mark_face(boundary_[i].v);
      }
    }
  }

  void report_extra_faces() {
    const int extra = log_.open("boundary_faces_extra", "boundary faces that are not surface triangles");
    const int steiner = log_.open("boundary_steiner_vertices",
                                  "boundary vertices that are not surface vertices (Steiner points)");
    std::vector<char> is_surface_vertex(s_.mesh.points.size(), 0);
    for (const int m : match_)
      if (m != kMissing) is_surface_vertex[m] = 1;
    std::vector<int> steiner_vertices;
    for (std::size_t i = 0; i < boundary_.size(); ++i) {
      if (used_[i]) continue;
      const BoundaryFace& b = boundary_[i];
      log_.note(extra, {b.v[0], b.v[1], b.v[2]}, [&] {
        std::string text = "face (vertices " + index_list({b.v[0], b.v[1], b.v[2]}) + ") of tet " +
                           std::to_string(b.tet) + " at";
        for (const int v : b.v) text += " " + coordinates(s_.mesh.points[v]);
        return text;
      });
      log_.mark_face(b.v);
      for (const int v : b.v)
        if (!is_surface_vertex[v]) steiner_vertices.push_back(v);
    }
    std::sort(steiner_vertices.begin(), steiner_vertices.end());
    steiner_vertices.erase(std::unique(steiner_vertices.begin(), steiner_vertices.end()), steiner_vertices.end());
    for (const int v : steiner_vertices)
      log_.note(steiner, {v}, [&] { return "vertex " + std::to_string(v) + " at " + coordinates(s_.mesh.points[v]); });
  }

 private:
  Triangle mapped(const Triangle& t) const { return {match_[t[0]], match_[t[1]], match_[t[2]]}; }

  // The boundary face with the triangle's vertices, or -1.
  int boundary_index(const Triangle& t) const {
    const Triangle m = mapped(t);
    if (std::count(m.begin(), m.end(), kMissing) > 0) return -1;
    const Triangle key = sorted(m);
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), std::make_pair(key, std::size_t(0)));
    return it != keys_.end() && it->first == key ? static_cast<int>(it->second) : -1;
  }

  const MeshState& s_;
  const std::vector<BoundaryFace>& boundary_;
  const SurfaceMesh& surface_;
  const std::vector<int>& match_;
  DefectLog& log_;
  std::vector<std::pair<Triangle, std::size_t>> keys_;
  std::vector<char> used_;
};

double det(const Point3& a, const Point3& b, const Point3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Informational: floating-point sums, compared by their relative difference.
void compare_volumes(const MeshState& s, const SurfaceMesh& surface, DefectLog& log) {
  double tets = 0, enclosed = 0;
  for (const int t : s.live) {
    const auto c = s.canonical_tet(t);
    tets += s.convention * CGAL::volume(s.points[c[0]], s.points[c[1]], s.points[c[2]], s.points[c[3]]);
  }
  for (const Triangle& t : surface.triangles)
    enclosed += det(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]) / 6;
  const double relative = std::abs(tets - enclosed) / std::max(std::abs(enclosed), std::abs(tets));
  log.figure("tet_volume_sum", shortest(tets), tets);
  log.figure("surface_volume", shortest(enclosed), enclosed);
  log.figure("volume_relative_difference", shortest(relative), relative);
}

}  // namespace

void check_against_surface(const MeshState& state, const std::vector<BoundaryFace>& boundary,
                           const SurfaceMesh& surface, DefectLog& log) {
  const std::vector<int> match = match_vertices(state, surface);
  check_vertices_present(state, surface, match, log);
  BoundaryMatcher matcher(state, boundary, surface, match, log);
  matcher.match_triangles();
  matcher.report_extra_faces();
  compare_volumes(state, surface, log);
}

}  // namespace tetfront::check
