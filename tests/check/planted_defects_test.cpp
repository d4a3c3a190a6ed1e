// Acceptance 2: one planted defect per mesh; check names exactly that class
// and nothing on the valid originals.
#include <catch2/catch.hpp>

#include <algorithm>

#include "check/structured_mesh.h"
#include "kernel.h"
#include "tetfront/check.h"

using namespace tetfront;
using tetfront_test::add_box;
using tetfront_test::boundary_surface;
using tetfront_test::failing;
using Keys = std::set<std::string>;

namespace {

TetMesh cube3() {
  TetMesh mesh;
  add_box(mesh, 3, 3, 3, {0, 0, 0});
  return mesh;
}

int orientation(const TetMesh& m, const Tet& t) {
  auto p = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  return CGAL::orientation(p(t[0]), p(t[1]), p(t[2]), p(t[3]));
}

// The index of a tet with all four vertices strictly inside the box
// (1..n-1)^3 is not available on a 3-box; an interior tet here is one with no
// boundary face: found from the surface.
int interior_tet(const TetMesh& m) {
  const SurfaceMesh s = boundary_surface(m);
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t) {
    bool touches = false;
    for (const Triangle& tri : s.triangles)
      if (std::all_of(tri.begin(), tri.end(), [&](int v) {
            return std::find(m.tets[t].begin(), m.tets[t].end(), v) != m.tets[t].end();
          }))
        touches = true;
    if (!touches) return t;
  }
  return -1;
}

}  // namespace

TEST_CASE("the valid originals pass, alone and against their surface") {
  TetMesh one = cube3();
  CHECK(failing(check_tet_mesh(one, nullptr)).empty());
  const SurfaceMesh surface = boundary_surface(one);
  CHECK(failing(check_tet_mesh(one, &surface)).empty());
  TetMesh two;
  add_box(two, 2, 2, 2, {0, 0, 0});
  add_box(two, 2, 2, 2, {2.5, 0, 0});
  CHECK(failing(check_tet_mesh(two, nullptr)).empty());
  // Every tet inverted is a valid mesh of the other convention.
  for (Tet& t : one.tets) std::swap(t[0], t[1]);
  const CheckReport flipped = check_tet_mesh(one, nullptr);
  CHECK(failing(flipped).empty());
  CHECK(flipped.figures[2].text.rfind("negative", 0) == 0);
}

TEST_CASE("a flipped tet is named as inverted, and only that") {
  TetMesh m = cube3();
  std::swap(m.tets[40][0], m.tets[40][1]);
  const CheckReport r = check_tet_mesh(m, nullptr);
  CHECK(failing(r) == Keys{"inverted_tets"});
  REQUIRE(r.find("inverted_tets")->count == 1);
  CHECK(r.find("inverted_tets")->first[0].indices == std::vector<long long>{40});
  CHECK(r.marked_tets == std::vector<int>{40});
}

TEST_CASE("a vertex moved into another solid overlaps with the connectivity unchanged") {
  TetMesh m;
  add_box(m, 2, 2, 2, {0, 0, 0});
  add_box(m, 2, 2, 2, {2.5, 0.37, 0.41});
  // The corner (2, 2, 2) of the first box, pushed (generically) into the interior
  // of the second: its tets stay positive (their faces opposite it are the axis
  // planes x, y, z = 1).
  const auto corner = std::find(m.points.begin(), m.points.end(), Point3{2, 2, 2}) - m.points.begin();
  m.points[corner] = {3.3, 1.9, 1.7};
  for (const Tet& t : m.tets) REQUIRE(orientation(m, t) > 0);
  const CheckReport r = check_tet_mesh(m, nullptr);
  CHECK(failing(r) == Keys{"overlapping_tets"});
  CHECK(r.find("overlapping_tets")->count > 0);
}

TEST_CASE("a removed tet leaves boundary faces that are not surface triangles") {
  TetMesh m = cube3();
  const SurfaceMesh surface = boundary_surface(m);
  const int t = interior_tet(m);
  REQUIRE(t >= 0);
  m.tets.erase(m.tets.begin() + t);
  const CheckReport r = check_tet_mesh(m, &surface);
  CHECK(failing(r) == Keys{"boundary_faces_extra"});
  CHECK(r.find("boundary_faces_extra")->count == 4);
  CHECK(failing(check_tet_mesh(m, nullptr)).empty());  // a valid mesh of a solid with a cavity
}

TEST_CASE("a duplicated tet is named as a duplicate, and only that") {
  TetMesh m = cube3();
  m.tets.push_back(m.tets[7]);
  std::rotate(m.tets.back().begin(), m.tets.back().begin() + 2, m.tets.back().end());  // same orientation
  const CheckReport r = check_tet_mesh(m, nullptr);
  CHECK(failing(r) == Keys{"duplicate_tets"});
  CHECK(r.find("duplicate_tets")->first[0].indices == std::vector<long long>{7, static_cast<long long>(m.tets.size() - 1)});
}

TEST_CASE("a boundary triangle split by a Steiner point") {
  TetMesh m = cube3();
  const SurfaceMesh surface = boundary_surface(m);
  // A tet with a face on z = 0: split that face at its centroid... the
  // centroid is not exact, so split an edge midpoint instead: the split
  // point (x.5 coordinates) is exact and on the face's plane.
  const Triangle face = surface.triangles[0];
  int t = -1, apex = -1;
  for (int i = 0; i < static_cast<int>(m.tets.size()) && t < 0; ++i) {
    const Tet& v = m.tets[i];
    if (std::all_of(face.begin(), face.end(), [&](int f) { return std::find(v.begin(), v.end(), f) != v.end(); }))
      t = i;
  }
  REQUIRE(t >= 0);
  const Tet old = m.tets[t];
  for (int k = 0; k < 4; ++k)
    if (std::find(face.begin(), face.end(), old[k]) == face.end()) apex = k;
  // Split the edge face[0]-face[1] only if it is a boundary edge shared with
  // another boundary tet... simpler and exact: a point inside the face.
  const Point3 a = m.points[face[0]], b = m.points[face[1]], c = m.points[face[2]];
  const Point3 s = {(a[0] + b[0] + 2 * c[0]) / 4, (a[1] + b[1] + 2 * c[1]) / 4, (a[2] + b[2] + 2 * c[2]) / 4};
  const int steiner = static_cast<int>(m.points.size());
  m.points.push_back(s);
  m.tets.erase(m.tets.begin() + t);
  for (int k = 0; k < 3; ++k) {
    Tet n = old;
    for (int j = 0; j < 4; ++j)
      if (old[j] == face[k]) n[j] = steiner;
    m.tets.push_back(n);
  }
  (void)apex;
  for (const Tet& v : m.tets) REQUIRE(orientation(m, v) > 0);
  const CheckReport r = check_tet_mesh(m, &surface);
  CHECK(failing(r) == Keys{"surface_triangles_lost", "boundary_faces_extra", "boundary_steiner_vertices"});
  CHECK(r.find("surface_triangles_lost")->count == 1);
  CHECK(r.find("boundary_faces_extra")->count == 3);
  CHECK(r.find("boundary_steiner_vertices")->count == 1);
  CHECK(failing(check_tet_mesh(m, nullptr)).empty());
}

TEST_CASE("a hanging vertex on an interior edge is a non-conforming contact") {
  TetMesh m = cube3();
  // Split the tets on one side of an interior face at the midpoint of one
  // of its edges: the tets on the other side keep the whole face.
  const int t = interior_tet(m);
  REQUIRE(t >= 0);
  const Tet old = m.tets[t];
  const Point3 a = m.points[old[0]], b = m.points[old[1]];
  const int h = static_cast<int>(m.points.size());
  m.points.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
  Tet first = old, second = old;
  first[1] = h;   // (a, h, c, d)
  second[0] = h;  // (h, b, c, d)
  m.tets[t] = first;
  m.tets.push_back(second);
  for (const Tet& v : m.tets) REQUIRE(orientation(m, v) > 0);
  const CheckReport r = check_tet_mesh(m, nullptr);
  CHECK(failing(r) == Keys{"nonconforming_contacts"});
}

TEST_CASE("two identical vertices are named, and only that") {
  TetMesh m = cube3();
  const int twin = static_cast<int>(m.points.size());
  m.points.push_back(m.points[m.tets[30][2]]);
  m.tets[30][2] = twin;
  const CheckReport r = check_tet_mesh(m, nullptr);
  CHECK(failing(r) == Keys{"duplicate_vertices"});
  CHECK(r.find("duplicate_vertices")->first[0].indices.back() == twin);
}

TEST_CASE("a zero-volume tet is named as degenerate, and only that") {
  TetMesh m = cube3();
  // Four corners of one square of the bottom face: coplanar.
  const auto at = [&](Point3 p) {
    return static_cast<int>(std::find(m.points.begin(), m.points.end(), p) - m.points.begin());
  };
  m.tets.push_back({at({0, 0, 0}), at({1, 0, 0}), at({1, 1, 0}), at({0, 1, 0})});
  const CheckReport r = check_tet_mesh(m, nullptr);
  CHECK(failing(r) == Keys{"degenerate_tets"});
  CHECK(r.find("degenerate_tets")->count == 1);
}
