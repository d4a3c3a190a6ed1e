// check_surface: every defect of a triangle soup counted, not just the
// first (validate_soup, io/validate_surface.h, stops at the first one).
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "check/defect_log.h"
#include "io/shell_orientation.h"
#include "io/union_find.h"
#include "kernel.h"
#include "predicates/triangle_pair.h"

namespace tetfront::check {
namespace {

using io::UnionFind;

struct EdgeUse {
  int lo, hi, face;
  bool forward;  // the face goes lo -> hi
  bool operator<(const EdgeUse& o) const { return std::tie(lo, hi, face) < std::tie(o.lo, o.hi, o.face); }
};

// The soup as it is checked: the triangles whose indices are in range and
// whose corners are finite ("good"), the others left out of the geometry.
class SurfaceChecker {
 public:
  SurfaceChecker(const SurfaceSoup& soup, DefectLog& log) : soup_(soup), log_(log) {
    for (const Point3& p : soup.points) points_.emplace_back(p[0], p[1], p[2]);
  }

  void run() {
    check_vertices_finite();
    check_faces_well_formed();
    check_degenerate();
    check_duplicate_faces();
    check_vertex_use();
    check_edges();
    check_vertices_manifold();
    check_self_intersections();
    report_components();
  }

 private:
  std::string face_text(std::size_t f) const {
    const auto& v = soup_.faces[f];
    std::string text = "face " + std::to_string(f) + " (vertices " + index_list(v) + ")";
    return text;
  }
  std::string vertex_text(std::size_t v) const {
    return "vertex " + std::to_string(v) + " at " + coordinates(soup_.points[v]);
  }

  void check_vertices_finite() {
    const int nonfinite = log_.open("nonfinite_vertices", "vertices with non-finite coordinates");
    finite_.assign(soup_.points.size(), 1);
    for (std::size_t v = 0; v < soup_.points.size(); ++v) {
      const Point3& p = soup_.points[v];
      if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
      finite_[v] = 0;
      log_.note(nonfinite, {static_cast<long long>(v)}, [&] { return vertex_text(v); });
    }
  }

  void check_faces_well_formed() {
    const int non_triangle = log_.open("non_triangles", "faces that are not triangles");
    const int bad_index = log_.open("vertex_index_out_of_range", "faces with a vertex index out of range");
    const int no_faces = log_.open("no_faces", "the surface has no faces");
    if (soup_.faces.empty()) log_.note(no_faces, {}, [] { return std::string("no faces"); });
    const long long n = static_cast<long long>(soup_.points.size());
    for (std::size_t f = 0; f < soup_.faces.size(); ++f) {
      const auto& v = soup_.faces[f];
      const bool in_range = std::all_of(v.begin(), v.end(), [&](long long i) { return i >= 0 && i < n; });
      if (v.size() != 3) log_.note(non_triangle, {static_cast<long long>(f)}, [&] { return face_text(f); });
      if (!in_range) log_.note(bad_index, {static_cast<long long>(f)}, [&] {
        return face_text(f) + " of " + std::to_string(n) + " vertices";
      });
      if (v.size() != 3 || !in_range) continue;
      const Triangle t = {int(v[0]), int(v[1]), int(v[2])};
      if (finite_[t[0]] && finite_[t[1]] && finite_[t[2]]) {
        faces_.push_back(static_cast<int>(f));
        triangles_.push_back(t);
      }
    }
  }

  void check_degenerate() {
    const int degenerate = log_.open("degenerate_triangles", "degenerate triangles (repeated vertex or zero area)");
    proper_.assign(triangles_.size(), 1);
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      const Triangle& t = triangles_[i];
      const bool repeated = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
      if (!repeated && !CGAL::collinear(points_[t[0]], points_[t[1]], points_[t[2]])) continue;
      proper_[i] = 0;
      log_.note(degenerate, {faces_[i]}, [&] {
        return face_text(faces_[i]) + (repeated ? ": repeated vertex" : ": collinear vertices");
      });
    }
  }

  void check_duplicate_faces() {
    const int duplicate = log_.open("duplicate_faces", "faces with the vertices of an earlier face");
    std::vector<std::pair<Triangle, int>> keys;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      Triangle t = triangles_[i];
      std::sort(t.begin(), t.end());
      keys.emplace_back(t, static_cast<int>(i));
    }
    std::sort(keys.begin(), keys.end());
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (keys[i].first == keys[i - 1].first) pairs.emplace_back(faces_[keys[i].second], faces_[keys[i - 1].second]);
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [f, g] : pairs)
      log_.note(duplicate, {g, f}, [&, f = f, g = g] { return face_text(f) + " repeats " + face_text(g); });
  }

  void check_vertex_use() {
    const int unused = log_.open("unused_vertices", "vertices used by no face");
    const int coincident = log_.open("coincident_vertices", "used vertices at the coordinates of another used vertex");
    std::vector<char> used(soup_.points.size(), 0);
    for (const auto& face : soup_.faces)
      for (const long long v : face)
        if (v >= 0 && v < static_cast<long long>(used.size())) used[v] = 1;
    std::vector<int> order;
    for (std::size_t v = 0; v < used.size(); ++v) {
      if (!used[v]) log_.note(unused, {static_cast<long long>(v)}, [&] { return vertex_text(v); });
      else if (finite_[v]) order.push_back(static_cast<int>(v));
    }
    const auto& p = soup_.points;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return p[a] < p[b] || (p[a] == p[b] && a < b); });
    std::vector<std::pair<int, int>> twins;
    for (std::size_t b = 0, e = 0; b < order.size(); b = e) {
      for (e = b + 1; e < order.size() && p[order[e]] == p[order[b]]; ++e) twins.emplace_back(order[e], order[b]);
    }
    std::sort(twins.begin(), twins.end());
    for (const auto& [v, first] : twins)
      log_.note(coincident, {first, v}, [&, v = v, first = first] {
        return "vertices " + std::to_string(first) + " and " + std::to_string(v) + " at " + coordinates(p[v]);
      });
  }

  // Edges of the proper triangles: open, non-manifold, misoriented.
  void check_edges() {
    const int open = log_.open("boundary_edges", "boundary edges (the surface is not closed)");
    const int nonmanifold = log_.open("nonmanifold_edges", "edges with more than two faces");
    const int misoriented = log_.open("inconsistent_orientation", "edges traversed the same way by their two faces");
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      if (!proper_[i]) continue;
      for (int k = 0; k < 3; ++k) {
        const int a = triangles_[i][k], b = triangles_[i][(k + 1) % 3];
        uses_.push_back({std::min(a, b), std::max(a, b), static_cast<int>(i), a < b});
      }
    }
    std::sort(uses_.begin(), uses_.end());
    for (std::size_t b = 0, e = 0; b < uses_.size(); b = e) {
      for (e = b + 1; e < uses_.size() && uses_[e].lo == uses_[b].lo && uses_[e].hi == uses_[b].hi; ++e) {
      }
      const EdgeUse& u = uses_[b];
      auto text = [&] {
        return "edge (vertices " + std::to_string(u.lo) + ", " + std::to_string(u.hi) + ") of " + face_text(faces_[u.face]);
      };
      if (e - b == 1) log_.note(open, {u.lo, u.hi}, text);
      else if (e - b > 2) log_.note(nonmanifold, {u.lo, u.hi}, text);
      else if (uses_[b].forward == uses_[b + 1].forward) log_.note(misoriented, {u.lo, u.hi}, text);
      closed_ = closed_ && e - b == 2;
    }
  }

  // Corners joined across two-face edges; a vertex whose corners form more
  // than one fan is pinched. Vertices on a non-manifold edge are left to it.
  void check_vertices_manifold() {
    const int pinched = log_.open("nonmanifold_vertices", "vertices whose faces form more than one fan");
    UnionFind fans(3 * triangles_.size());
    std::vector<char> on_bad_edge(soup_.points.size(), 0);
    auto corner = [&](int i, int v) {
      const Triangle& t = triangles_[i];
      return 3 * static_cast<std::size_t>(i) + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
    };
    for (std::size_t b = 0, e = 0; b < uses_.size(); b = e) {
      for (e = b + 1; e < uses_.size() && uses_[e].lo == uses_[b].lo && uses_[e].hi == uses_[b].hi; ++e) {
      }
      if (e - b > 2) on_bad_edge[uses_[b].lo] = on_bad_edge[uses_[b].hi] = 1;
      if (e - b != 2) continue;
      for (const int v : {uses_[b].lo, uses_[b].hi}) fans.join(corner(uses_[b].face, v), corner(uses_[b + 1].face, v));
    }
    std::vector<std::size_t> first_root(soup_.points.size(), SIZE_MAX);
    std::vector<char> reported(soup_.points.size(), 0);
    std::vector<int> bad;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      if (!proper_[i]) continue;
      for (int k = 0; k < 3; ++k) {
        const int v = triangles_[i][k];
        const std::size_t root = fans.find(3 * i + k);
        if (first_root[v] == SIZE_MAX) first_root[v] = root;
        else if (first_root[v] != root && !on_bad_edge[v] && !reported[v]) {
          reported[v] = 1;
          bad.push_back(v);
        }
      }
    }
    std::sort(bad.begin(), bad.end());
    for (const int v : bad) log_.note(pinched, {v}, [&] { return vertex_text(v); });
    manifold_ = bad.empty();
  }

  // Exact: triangles_conflict on every pair of proper triangles whose boxes
  // meet; touching counts, shared vertices and edges do not.
  void check_self_intersections() {
    const int crossing = log_.open("self_intersections", "pairs of faces that intersect (touching counts)");
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
    std::vector<Box> boxes;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      if (!proper_[i]) continue;
      const Triangle& t = triangles_[i];
      boxes.emplace_back(points_[t[0]].bbox() + points_[t[1]].bbox() + points_[t[2]].bbox(), static_cast<int>(i));
    }
    std::vector<std::pair<int, int>> pairs;
    auto indexed = [&](int i) {
      const Triangle& t = triangles_[i];
      return predicates::IndexedTriangle{t, {points_[t[0]], points_[t[1]], points_[t[2]]}};
    };
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
      if (predicates::triangles_conflict(indexed(a.info()), indexed(b.info())))
        pairs.emplace_back(faces_[std::min(a.info(), b.info())], faces_[std::max(a.info(), b.info())]);
    });
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [f, g] : pairs)
      log_.note(crossing, {f, g}, [&, f = f, g = g] { return face_text(f) + " and " + face_text(g); });
    free_of_intersections_ = pairs.empty();
  }

  // Components (faces joined across shared edges) and their signed
  // volumes; the outward test (exact, CGAL PMP) when the surface is a
  // closed manifold without self-intersections.
  void report_components() {
    UnionFind components(triangles_.size());
    for (std::size_t b = 1; b < uses_.size(); ++b)
      if (uses_[b].lo == uses_[b - 1].lo && uses_[b].hi == uses_[b - 1].hi)
        components.join(uses_[b].face, uses_[b - 1].face);
    std::vector<std::pair<std::size_t, double>> volume_of_root;
    std::vector<std::size_t> roots;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      if (!proper_[i]) continue;
      const std::size_t r = components.find(i);
      auto it = std::find_if(volume_of_root.begin(), volume_of_root.end(), [&](const auto& e) { return e.first == r; });
      if (it == volume_of_root.end()) {
        volume_of_root.emplace_back(r, 0.0);
        it = volume_of_root.end() - 1;
      }
      const Triangle& t = triangles_[i];
      it->second += CGAL::volume(Point(CGAL::ORIGIN), points_[t[0]], points_[t[1]], points_[t[2]]);
    }
    std::string volumes;
    double total = 0;
    for (const auto& [root, volume] : volume_of_root) {
      volumes += (volumes.empty() ? "" : ", ") + shortest(volume);
      total += volume;
    }
    log_.figure("components", std::to_string(volume_of_root.size()), static_cast<double>(volume_of_root.size()));
    log_.figure("component_volumes", volumes.empty() ? "none" : volumes, NAN);
    log_.figure("enclosed_volume", shortest(total), total);
    check_outward();
  }

  void check_outward() {
    const int inward = log_.open("not_outward", "the surface does not bound a volume with outward normals");
    const bool decidable = closed_ && manifold_ && free_of_intersections_ && !triangles_.empty() &&
                           std::all_of(proper_.begin(), proper_.end(), [](char c) { return c != 0; }) &&
                           log_.count("duplicate_faces") == 0;
    const int holes = soup_.holes.empty()
                          ? -1
                          : log_.open("holes_inside", "hole points inside the volume or on the surface");
    const int regions = soup_.region_points.empty()
                            ? -1
                            : log_.open("regions_outside", "region points outside the volume or on the surface");
    if (!decidable) {
      log_.figure("outward", "not decided (the surface is not a closed manifold free of intersections)", NAN);
      if (holes >= 0) log_.figure("holes", "not decided (as outward)", NAN);
      if (regions >= 0) log_.figure("region_points", "not decided (as outward)", NAN);
      return;
    }
    using Mesh = CGAL::Surface_mesh<Point>;
    namespace PMP = CGAL::Polygon_mesh_processing;
    Mesh mesh;
    for (const Point& p : points_) mesh.add_vertex(p);
    for (const Triangle& t : triangles_)
      mesh.add_face(Mesh::Vertex_index(t[0]), Mesh::Vertex_index(t[1]), Mesh::Vertex_index(t[2]));
    const bool outward = PMP::does_bound_a_volume(mesh) && PMP::is_outward_oriented(mesh);
    log_.figure("outward", outward ? "yes" : "no", outward ? 1.0 : 0.0);
    if (!outward) note_wrong_shells(mesh, inward);
    if (holes >= 0) check_holes_outside(mesh, holes);
    if (regions >= 0) check_regions_inside(mesh, regions);
  }

  // One defect per shell that faces the wrong way (inward, or nested with
  // the wrong orientation), named by its first face.
  template <class Mesh>
  void note_wrong_shells(const Mesh& mesh, int inward) {
    const io::ShellOrientation o = io::shells_facing_wrong_way(mesh);
    if (!o.orientable || o.wrong.empty()) {
      log_.note(inward, {}, [] { return std::string("no reorientation of its shells bounds a volume"); });
      return;
    }
    for (const io::WrongShell& w : o.wrong)
      log_.note(inward, {static_cast<long long>(w.first_face)}, [&] {
        return "the shell of face " + std::to_string(w.first_face) + " (" +
               std::to_string(w.faces) + " faces; " + std::to_string(o.shells) +
               (o.shells == 1 ? " shell" : " shells") +
               " in all) faces the wrong way: its normals point into the volume";
      });
  }

  // A hole must lie outside what the surface bounds (CGAL's exact side test;
  // the side does not depend on the orientation).
  template <class Mesh>
  void check_holes_outside(const Mesh& mesh, int holes) {
    const CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(mesh);
    for (const SurfaceHole& h : soup_.holes) {
      const CGAL::Bounded_side where = side(Point(h.point[0], h.point[1], h.point[2]));
      if (where == CGAL::ON_UNBOUNDED_SIDE) continue;
      log_.note(holes, {h.number}, [&] {
        return "hole " + std::to_string(h.number) + " at " + coordinates(h.point) +
               (h.line > 0 ? " (line " + std::to_string(h.line) + ")" : std::string()) +
               (where == CGAL::ON_BOUNDARY ? " lies on the surface" : " lies inside the volume");
      });
    }
  }

  // A region point must lie strictly inside the volume.
  template <class Mesh>
  void check_regions_inside(const Mesh& mesh, int regions) {
    const CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(mesh);
    for (const SurfaceHole& r : soup_.region_points) {
      const bool finite = std::isfinite(r.point[0]) && std::isfinite(r.point[1]) && std::isfinite(r.point[2]);
      const CGAL::Bounded_side where =
          finite ? side(Point(r.point[0], r.point[1], r.point[2])) : CGAL::ON_UNBOUNDED_SIDE;
      if (where == CGAL::ON_BOUNDED_SIDE) continue;
      log_.note(regions, {r.number}, [&] {
        return "region " + std::to_string(r.number) + " at " + coordinates(r.point) +
               (r.line > 0 ? " (line " + std::to_string(r.line) + ")" : std::string()) +
               (where == CGAL::ON_BOUNDARY ? " lies on the surface" : " lies outside the volume");
      });
    }
  }

  const SurfaceSoup& soup_;
  DefectLog& log_;
  std::vector<Point> points_;
  std::vector<char> finite_;
  std::vector<int> faces_;           // soup face index of each checked triangle
  std::vector<Triangle> triangles_;  // well-formed, finite triangles
  std::vector<char> proper_;         // per triangle: not degenerate
  std::vector<EdgeUse> uses_;
  bool closed_ = true, manifold_ = true, free_of_intersections_ = true;
};

}  // namespace
}  // namespace tetfront::check

namespace tetfront {

CheckReport check_surface(const SurfaceSoup& soup) {
  check::DefectLog log;
  log.figure("vertices", std::to_string(soup.points.size()), static_cast<double>(soup.points.size()));
  log.figure("faces", std::to_string(soup.faces.size()), static_cast<double>(soup.faces.size()));
  check::SurfaceChecker(soup, log).run();
  return log.finish();
}

}  // namespace tetfront
