// Surface validation: combinatorial checks on the soup first (cheap, and they
// make the CGAL Surface_mesh well defined), then the exact geometric ones.
#include "io/validate_surface.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <tuple>
#include <utility>

#include "io/shell_orientation.h"
#include "io/union_find.h"
#include "kernel.h"

namespace tetfront::io {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Mesh = CGAL::Surface_mesh<Point>;

std::string str(long long n) { return std::to_string(n); }

// The soup being checked and where its messages point.
struct Context {
  const Soup& soup;
  const std::string& name;

  [[noreturn]] void at_face(std::size_t f, const std::string& what) const {
    throw_input_error(name, soup.faces[f].line, what);
  }
  [[noreturn]] void at_vertex(std::size_t v, const std::string& what) const {
    throw_input_error(soup.point_file.empty() ? name : soup.point_file,
                      v < soup.point_lines.size() ? soup.point_lines[v] : 0, what);
  }
  [[noreturn]] void at_line(int line, const std::string& what) const {
    throw_input_error(name, line, what);
  }
  [[noreturn]] void at_file(const std::string& what) const { throw_input_error(name, 0, what); }
};

Point cgal_point(const Point3& p) { return Point(p[0], p[1], p[2]); }

std::string vertex_list(const Triangle& t) {
  return str(t[0]) + ", " + str(t[1]) + ", " + str(t[2]);
}

std::string coordinates(const Point3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.17g, %.17g, %.17g)", p[0], p[1], p[2]);
  return text;
}

// ------------------------------------------------------ the soup itself --

void check_sizes(const Context& c) {
  if (c.soup.faces.empty()) c.at_file("no faces");
  if (c.soup.points.size() > INT_MAX || c.soup.faces.size() > INT_MAX)
    c.at_file("too many vertices or faces (more than 2^31-1)");
  if (!c.soup.face_markers.empty() && c.soup.face_markers.size() != c.soup.faces.size())
    c.at_file(str(c.soup.face_markers.size()) + " triangle markers for " +
              str(c.soup.faces.size()) + " triangles");
}

void check_finite(const Context& c) {
  for (std::size_t v = 0; v < c.soup.points.size(); ++v)
    for (double x : c.soup.points[v]) {
      if (std::isnan(x)) c.at_vertex(v, "NaN coordinate at vertex " + str(v));
      if (std::isinf(x)) c.at_vertex(v, "infinite coordinate (inf) at vertex " + str(v));
    }
}

void check_triangles(const Context& c) {
  for (std::size_t f = 0; f < c.soup.faces.size(); ++f) {
    const std::size_t n = c.soup.faces[f].vertices.size();
    if (n != 3)
      c.at_face(f, "non-triangular face (" + str(n) + " vertices) at face " + str(f) +
                       ": only triangles are supported (tetfront mesh --triangulate splits polygons)");
  }
}

// The faces as triangles, once every index is in range.
std::vector<Triangle> indexed_triangles(const Context& c) {
  const long long n = static_cast<long long>(c.soup.points.size());
  std::vector<Triangle> triangles(c.soup.faces.size());
  for (std::size_t f = 0; f < c.soup.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const long long i = c.soup.faces[f].vertices[k];
      if (i < 0) c.at_face(f, "negative vertex index " + str(i) + " at face " + str(f));
      if (i >= n)
        c.at_face(f, "vertex index " + str(i) + " out of range [0, " + str(n) + ") at face " + str(f));
      triangles[f][k] = static_cast<int>(i);
    }
  return triangles;
}

void check_not_degenerate(const Context& c, const std::vector<Triangle>& triangles) {
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Triangle& t = triangles[f];
    const std::string at = " at face " + str(f) + " (vertices " + vertex_list(t) + ")";
    for (int k = 0; k < 3; ++k)
      if (t[k] == t[(k + 1) % 3])
        c.at_face(f, "degenerate triangle (repeated vertex " + str(t[k]) + ")" + at);
    const auto& p = c.soup.points;
    if (CGAL::collinear(cgal_point(p[t[0]]), cgal_point(p[t[1]]), cgal_point(p[t[2]])))
      c.at_face(f, "degenerate triangle (zero area: collinear vertices)" + at);
  }
}

// --------------------------------------------------------------- edges --

// One face's use of an edge.
struct EdgeUse {
  int lo, hi;    // the edge's vertices, lo < hi
  int face;
  bool forward;  // the face goes lo -> hi
  bool operator<(const EdgeUse& o) const {
    return std::tie(lo, hi, face) < std::tie(o.lo, o.hi, o.face);
  }
};

// All edge uses, grouped by edge, each group in face order.
std::vector<EdgeUse> edge_uses(const std::vector<Triangle>& triangles) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[f][k], b = triangles[f][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), a < b});
    }
  std::sort(uses.begin(), uses.end());
  return uses;
}

// Calls visit(begin, end) for each edge's group [begin, end) of uses.
template <class Visit>
void for_each_edge(const std::vector<EdgeUse>& uses, Visit visit) {
  for (std::size_t b = 0, e = 0; b < uses.size(); b = e) {
    while (e < uses.size() && uses[e].lo == uses[b].lo && uses[e].hi == uses[b].hi) ++e;
    visit(b, e);
  }
}

std::string edge_text(const EdgeUse& u) {
  return "(vertices " + str(u.lo) + ", " + str(u.hi) + ")";
}

std::string in_all(long long count, const char* what) {
  return count > 1 ? "; " + str(count) + " " + what + " in all" : "";
}

Triangle sorted_vertices(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

// "; face B has the vertices of face A" for the first two faces of an
// edge's uses [b, e) that are one triangle twice, else "": a duplicated
// triangle is what puts a third face on each of its edges.
std::string duplicate_on_edge(const std::vector<Triangle>& triangles,
                              const std::vector<EdgeUse>& uses, std::size_t b, std::size_t e) {
  for (std::size_t j = b + 1; j < e; ++j)
    for (std::size_t i = b; i < j; ++i)
      if (sorted_vertices(triangles[uses[i].face]) == sorted_vertices(triangles[uses[j].face]))
        return "; face " + str(uses[j].face) + " has the vertices of face " + str(uses[i].face);
  return "";
}

// Names the face where an edge first gets a third face.
void check_edges_manifold(const Context& c, const std::vector<Triangle>& triangles,
                          const std::vector<EdgeUse>& uses) {
  std::size_t worst = uses.size(), faces = 0;
  long long count = 0;
  for_each_edge(uses, [&](std::size_t b, std::size_t e) {
    if (e - b <= 2) return;
    ++count;
    if (worst == uses.size() || uses[b + 2].face < uses[worst + 2].face) {
      worst = b;
      faces = e - b;
    }
  });
  if (count == 0) return;
  const EdgeUse& third = uses[worst + 2];
  c.at_face(third.face, "non-manifold edge (" + str(faces) + " faces) at face " + str(third.face) +
                            " " + edge_text(third) + in_all(count, "non-manifold edges") +
                            duplicate_on_edge(triangles, uses, worst, worst + faces));
}

// For each used vertex, the lowest-numbered other used vertex at the same
// position, or -1. Equal as doubles: -0 and +0 are one position.
std::vector<int> coincident_twins(const Context& c, const std::vector<Triangle>& triangles) {
  const auto& p = c.soup.points;
  std::vector<int> used;
  for (const Triangle& t : triangles) used.insert(used.end(), t.begin(), t.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::stable_sort(used.begin(), used.end(), [&](int a, int b) { return p[a] < p[b]; });
  std::vector<int> twin(p.size(), -1);
  for (std::size_t b = 0, e = 0; b < used.size(); b = e) {
    while (e < used.size() && p[used[e]] == p[used[b]]) ++e;
    if (e - b < 2) continue;
    twin[used[b]] = used[b + 1];
    for (std::size_t i = b + 1; i < e; ++i) twin[used[i]] = used[b];
  }
  return twin;
}

void check_closed(const Context& c, const std::vector<Triangle>& triangles,
                  const std::vector<EdgeUse>& uses) {
  std::size_t first = uses.size();
  long long count = 0;
  for_each_edge(uses, [&](std::size_t b, std::size_t e) {
    if (e - b != 1) return;
    ++count;
    if (first == uses.size() || uses[b].face < uses[first].face) first = b;
  });
  if (count == 0) return;
  const EdgeUse& u = uses[first];
  std::string what = "open boundary (" + str(count) + " boundary edges) at face " + str(u.face) +
                     " " + edge_text(u);
  const std::vector<int> twin = coincident_twins(c, triangles);
  for (int v : {u.lo, u.hi})
    if (twin[v] >= 0) {
      what += " due to duplicated vertices: vertices " + str(std::min(v, twin[v])) + " and " +
              str(std::max(v, twin[v])) + " have identical coordinates (not welded)";
      break;
    }
  c.at_face(u.face, what);
}

// Run after check_closed: every edge has exactly two faces.
void check_consistent_orientation(const Context& c, const std::vector<EdgeUse>& uses) {
  std::size_t worst = uses.size();
  long long count = 0;
  for_each_edge(uses, [&](std::size_t b, std::size_t) {
    if (uses[b].forward != uses[b + 1].forward) return;
    ++count;
    if (worst == uses.size() || uses[b + 1].face < uses[worst + 1].face) worst = b;
  });
  if (count == 0) return;
  const EdgeUse& u = uses[worst + 1];
  const int from = u.forward ? u.lo : u.hi, to = u.forward ? u.hi : u.lo;
  c.at_face(u.face, "inconsistent orientation at face " + str(u.face) + " (edge " + str(from) +
                        " -> " + str(to) + " is also traversed this way by face " +
                        str(uses[worst].face) + ")" + in_all(count, "such edges") +
                        "; use --orient to make it consistent");
}

// With `orient`, run after check_vertices_manifold (each edge has two faces):
// reverses triangles so that each edge is traversed once each way. Each
// connected component grows from its least-index face, which keeps its order
// (orient_outward then decides which way each shell faces). A component
// where no such choice exists (a non-orientable one) is rejected.
std::vector<Triangle> consistently_oriented(const Context& c, std::vector<Triangle> triangles,
                                            const std::vector<EdgeUse>& uses) {
  struct Across {
    int face;
    bool same_way;  // both faces traverse the shared edge the same way
  };
  const std::size_t n = triangles.size();
  std::vector<Across> across(3 * n);
  std::vector<int> filled(n, 0);
  for_each_edge(uses, [&](std::size_t b, std::size_t) {
    const EdgeUse &u = uses[b], &w = uses[b + 1];
    const bool same_way = u.forward == w.forward;
    across[3 * u.face + filled[u.face]++] = {w.face, same_way};
    across[3 * w.face + filled[w.face]++] = {u.face, same_way};
  });
  std::vector<signed char> reversed(n, -1);
  std::vector<int> queue;
  for (std::size_t start = 0; start < n; ++start) {
    if (reversed[start] >= 0) continue;
    reversed[start] = 0;
    queue.assign(1, int(start));
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const int f = queue[i];
      for (int k = 0; k < 3; ++k) {
        const Across& a = across[3 * f + k];
        const auto wanted = static_cast<signed char>(reversed[f] ^ (a.same_way ? 1 : 0));
        if (reversed[a.face] < 0) {
          reversed[a.face] = wanted;
          queue.push_back(a.face);
        } else if (reversed[a.face] != wanted) {
          c.at_face(std::size_t(a.face), "non-orientable surface: face " + str(a.face) +
                                             " cannot be oriented consistently with face " +
                                             str(f));
        }
      }
    }
  }
  for (std::size_t f = 0; f < n; ++f)
    if (reversed[f]) std::swap(triangles[f][1], triangles[f][2]);
  return triangles;
}

// ------------------------------------------------------------ vertices --

// Corner k of face f is 3f + k.
std::size_t corner(const std::vector<Triangle>& triangles, int f, int v) {
  const Triangle& t = triangles[f];
  return 3 * static_cast<std::size_t>(f) + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
}

// The fans around each vertex: corners joined across the edges they share.
UnionFind vertex_fans(const std::vector<Triangle>& triangles, const std::vector<EdgeUse>& uses) {
  UnionFind fans(3 * triangles.size());
  for_each_edge(uses, [&](std::size_t b, std::size_t) {
    const int f = uses[b].face, g = uses[b + 1].face;
    for (int v : {uses[b].lo, uses[b].hi})
      fans.join(corner(triangles, f, v), corner(triangles, g, v));
  });
  return fans;
}

int fan_count(const std::vector<Triangle>& triangles, UnionFind& fans, int v) {
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < 3 * triangles.size(); ++i)
    if (triangles[i / 3][i % 3] == v) roots.push_back(fans.find(i));
  std::sort(roots.begin(), roots.end());
  return static_cast<int>(std::unique(roots.begin(), roots.end()) - roots.begin());
}

// Run after check_closed: every edge has exactly two faces.
void check_vertices_manifold(const Context& c, const std::vector<Triangle>& triangles,
                             const std::vector<EdgeUse>& uses) {
  UnionFind fans = vertex_fans(triangles, uses);
  std::vector<std::size_t> first_corner(c.soup.points.size(), SIZE_MAX);
  int worst = -1;
  std::size_t face_a = 0, face_b = 0;
  for (std::size_t i = 0; i < 3 * triangles.size(); ++i) {
    const int v = triangles[i / 3][i % 3];
    if (first_corner[v] == SIZE_MAX) { first_corner[v] = i; continue; }
    if (fans.find(i) == fans.find(first_corner[v]) || (worst >= 0 && v >= worst)) continue;
    worst = v;
    face_a = first_corner[v] / 3;
    face_b = i / 3;
  }
  if (worst < 0) return;
  c.at_vertex(worst, "non-manifold vertex " + str(worst) + " (its faces form " +
                         str(fan_count(triangles, fans, worst)) + " fans; faces " + str(face_a) +
                         " and " + str(face_b) + " are in different fans)");
}

// Run after the orientation check: only back-to-back pairs are left.
void check_no_duplicate_faces(const Context& c, const std::vector<Triangle>& triangles) {
  std::vector<std::pair<Triangle, int>> sorted;
  sorted.reserve(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    sorted.emplace_back(sorted_vertices(triangles[f]), static_cast<int>(f));
  }
  std::sort(sorted.begin(), sorted.end());
  int a = -1, b = -1;
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first && (b < 0 || sorted[i].second < b)) {
      a = sorted[i - 1].second;
      b = sorted[i].second;
    }
  if (b < 0) return;
  c.at_face(b, "duplicate faces " + str(a) + " and " + str(b) + " (vertices " +
                   vertex_list(triangles[b]) + "): a zero-volume sheet");
}

void check_all_vertices_used(const Context& c, const std::vector<Triangle>& triangles) {
  std::vector<bool> used(c.soup.points.size(), false);
  for (const Triangle& t : triangles)
    for (int v : t) used[v] = true;
  const auto unused = std::find(used.begin(), used.end(), false);
  if (unused == used.end()) return;
  const std::size_t v = unused - used.begin();
  c.at_vertex(v, "unused vertex " + str(v) + " (no face uses it; unused vertices are not allowed)");
}

void check_no_coincident_vertices(const Context& c, const std::vector<Triangle>& triangles) {
  const std::vector<int> twin = coincident_twins(c, triangles);
  for (std::size_t v = 0; v < twin.size(); ++v)
    if (twin[v] >= 0 && twin[v] < static_cast<int>(v))
      c.at_vertex(v, "duplicated vertices " + str(twin[v]) + " and " + str(v) +
                         " (identical coordinates " + coordinates(c.soup.points[v]) + ")");
}

// ----------------------------------------------------------- geometry --

Mesh build_mesh(const Context& c, const std::vector<Triangle>& triangles) {
  Mesh mesh;
  mesh.reserve(c.soup.points.size(), 3 * triangles.size() / 2, triangles.size());
  for (const Point3& p : c.soup.points) mesh.add_vertex(cgal_point(p));
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Triangle& t = triangles[f];
    const auto added = mesh.add_face(Mesh::Vertex_index(t[0]), Mesh::Vertex_index(t[1]),
                                     Mesh::Vertex_index(t[2]));
    if (added == Mesh::null_face())
      c.at_face(f, "internal error: CGAL::Surface_mesh rejected face " + str(f) +
                       " of a closed manifold surface");
  }
  return mesh;
}

void check_no_self_intersections(const Context& c, const Mesh& mesh) {
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  if (pairs.empty()) return;
  std::pair<int, int> first(INT_MAX, INT_MAX);
  for (const auto& [f, g] : pairs) {
    const int a = static_cast<int>(f.idx()), b = static_cast<int>(g.idx());
    first = std::min(first, std::make_pair(std::min(a, b), std::max(a, b)));
  }
  c.at_face(first.first, "self-intersection between faces " + str(first.first) + " and " +
                             str(first.second) + in_all(static_cast<long long>(pairs.size()),
                                                        "intersecting pairs"));
}

// CGAL's does_bound_a_volume also accepts a surface whose outer shells all
// face inward (it bounds the unbounded complement); the outer shells share
// one orientation then, and the topmost vertex lies on an outer shell.
bool bounds_volume_outward(const Mesh& mesh) {
  return PMP::does_bound_a_volume(mesh) && PMP::is_outward_oriented(mesh);
}

// Names the shells that face the wrong way, at the first one's first face.
[[noreturn]] void reject_inward(const Context& c, const Mesh& mesh) {
  const ShellOrientation o = shells_facing_wrong_way(mesh);
  if (!o.orientable || o.wrong.empty()) c.at_file("cannot orient the surface to bound a volume");
  std::size_t faces = 0;
  for (const WrongShell& w : o.wrong) faces += w.faces;
  const auto count = [](std::size_t n) { return str(static_cast<long long>(n)); };
  const bool one = o.wrong.size() == 1;
  const std::size_t first = o.wrong.front().first_face;
  c.at_face(first, "inward orientation at face " + count(first) + ": " +
                       (one ? "its shell (" : count(o.wrong.size()) + " shells (") + count(faces) +
                       " of " + count(mesh.number_of_faces()) + " faces, " + count(o.shells) +
                       (o.shells == 1 ? " shell" : " shells") +
                       (one ? " in all) faces the wrong way, its normals"
                            : " in all) face the wrong way, their normals") +
                       " into the volume; use --orient to reorient it");
}

// True when `mesh` had to be (and was) reoriented to bound its volume.
bool orient_outward(const Context& c, Mesh& mesh, bool orient) {
  if (bounds_volume_outward(mesh)) return false;
  if (!orient) reject_inward(c, mesh);
  PMP::orient_to_bound_a_volume(mesh);
  if (!bounds_volume_outward(mesh)) c.at_file("cannot orient the surface to bound a volume");
  return true;
}

using SideOfMesh = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;

// A hole point (TetGen's volume holes) must lie outside the volume: inside,
// it would ask for a region to be left out that no closed surface bounds
// off. Decided by CGAL's exact side-of-mesh test.
void check_holes_outside(const Context& c, const SideOfMesh& side) {
  for (const SoupHole& h : c.soup.holes) {
    const CGAL::Bounded_side where = side(cgal_point(h.point));
    if (where == CGAL::ON_UNBOUNDED_SIDE) continue;
    c.at_line(h.line, "hole " + str(h.number) + " at " + coordinates(h.point) +
                          (where == CGAL::ON_BOUNDARY ? " lies on the surface"
                                                      : " lies inside the volume") +
                          ": tetfront meshes all that the surface bounds (a cavity is a closed "
                          "inner surface)");
  }
}

// Per region, whether each shell encloses its point (exact): two points lie
// in one solid when the same shells enclose both, the shells being disjoint
// closed surfaces (a vertex-manifold surface's shells share no vertex).
std::vector<std::vector<bool>> enclosing_shells(const Context& c,
                                                const std::vector<Triangle>& triangles) {
  const std::vector<int> shell_of = shell_of_triangles(c.soup.points.size(), triangles);
  std::vector<std::vector<Triangle>> shells(
      shell_of.empty() ? 0 : std::size_t(*std::max_element(shell_of.begin(), shell_of.end())) + 1);
  for (std::size_t f = 0; f < triangles.size(); ++f) shells[shell_of[f]].push_back(triangles[f]);
  std::vector<std::vector<bool>> inside(c.soup.regions.size());
  for (const std::vector<Triangle>& shell : shells) {
    const Mesh mesh = build_mesh(c, shell);
    const SideOfMesh side(mesh);
    for (std::size_t i = 0; i < c.soup.regions.size(); ++i)
      inside[i].push_back(side(cgal_point(c.soup.regions[i].point)) == CGAL::ON_BOUNDED_SIDE);
  }
  return inside;
}

// A region point (TetGen's region list) must lie strictly inside the
// volume, and two regions in one solid must carry one label.
void check_regions(const Context& c, const SideOfMesh& side,
                   const std::vector<Triangle>& triangles) {
  for (const SoupRegion& r : c.soup.regions) {
    const std::string what = "region " + str(r.number) + " at " + coordinates(r.point);
    if (!std::isfinite(r.point[0]) || !std::isfinite(r.point[1]) || !std::isfinite(r.point[2]))
      c.at_line(r.line, what + " is not a finite point");
    const CGAL::Bounded_side where = side(cgal_point(r.point));
    if (where != CGAL::ON_BOUNDED_SIDE)
      c.at_line(r.line, what + (where == CGAL::ON_BOUNDARY ? " lies on the surface"
                                                           : " lies outside the volume") +
                            ": a region point names the solid it lies in");
  }
  if (c.soup.regions.size() < 2) return;
  const std::vector<std::vector<bool>> inside = enclosing_shells(c, triangles);
  for (std::size_t i = 1; i < inside.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const SoupRegion &a = c.soup.regions[j], &b = c.soup.regions[i];
      if (inside[i] == inside[j] && a.label != b.label)
        c.at_line(b.line, "region " + str(b.number) + " (attribute " + str(b.label) +
                              ") lies in the solid of region " + str(a.number) + " (line " +
                              str(a.line) + ", attribute " + str(a.label) +
                              "): a solid has one label");
    }
}

// The triangles in file order and vertex order, reversed as `mesh` is.
std::vector<Triangle> triangles_as_in(const Mesh& mesh, std::vector<Triangle> triangles) {
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    Triangle& t = triangles[f];
    auto h = mesh.halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f)));
    while (static_cast<int>(mesh.source(h).idx()) != t[0]) h = mesh.next(h);
    if (static_cast<int>(mesh.target(h).idx()) != t[1]) std::swap(t[1], t[2]);
  }
  return triangles;
}

}  // namespace

SurfaceMesh validate_soup(const Soup& soup, const std::string& name, bool orient) {
  const Context c{soup, name};
  check_sizes(c);
  check_finite(c);
  check_triangles(c);
  std::vector<Triangle> triangles = indexed_triangles(c);
  check_not_degenerate(c, triangles);
  std::vector<EdgeUse> uses = edge_uses(triangles);
  check_edges_manifold(c, triangles, uses);
  check_closed(c, triangles, uses);
  check_vertices_manifold(c, triangles, uses);
  if (orient) {
    triangles = consistently_oriented(c, std::move(triangles), uses);
    uses = edge_uses(triangles);
  }
  check_consistent_orientation(c, uses);
  check_no_duplicate_faces(c, triangles);
  check_all_vertices_used(c, triangles);
  check_no_coincident_vertices(c, triangles);
  Mesh mesh = build_mesh(c, triangles);
  check_no_self_intersections(c, mesh);
  if (orient_outward(c, mesh, orient)) triangles = triangles_as_in(mesh, std::move(triangles));
  // One exact side-of-mesh test for the holes and the regions (its tree is
  // built at its first use), and none without them: it measures the mesh's box.
  if (!soup.holes.empty() || !soup.regions.empty()) {
    const SideOfMesh side(mesh);
    check_holes_outside(c, side);
    check_regions(c, side, triangles);
  }
  std::vector<RegionSeed> seeds;
  for (const SoupRegion& r : soup.regions) seeds.push_back({r.point, r.label});
  return SurfaceMesh{soup.points, std::move(triangles), soup.face_markers, std::move(seeds)};
}

}  // namespace tetfront::io
