// solid_regions: tets grouped by shared faces, labelled in the order of the
// solids' first boundary triangles; and mesh_surface's labels on surfaces
// of several solids, kept by the optimisation.
#include "elements/solid_regions.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <vector>

#include "test_paths.h"
#include "tetfront/check.h"
#include "tetfront/tetfront.h"

using tetfront::MeshResult;
using tetfront::Point3;
using tetfront::SurfaceMesh;
using tetfront::Tet;
using tetfront::TetMesh;
using tetfront::Triangle;
using tetfront::elements::solid_regions;

namespace {

// Faces of a positively oriented tet, each seen from outside.
constexpr int kOutward[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// A tet at x offset `dx`, its four outward faces as boundary.
void add_tet(TetMesh& m, double dx) {
  const int n = int(m.points.size());
  for (const Point3& p : {Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{0, 1, 0}, Point3{0, 0, 1}})
    m.points.push_back({p[0] + dx, p[1], p[2]});
  const Tet t{n, n + 1, n + 2, n + 3};
  m.tets.push_back(t);
  for (const auto& f : kOutward) m.boundary.push_back({t[f[0]], t[f[1]], t[f[2]]});
}

// The surface of `s` moved by (dx, dy, dz) and scaled by `k` about the origin.
SurfaceMesh moved(const SurfaceMesh& s, double k, double dx, double dy, double dz) {
  SurfaceMesh out = s;
  for (Point3& p : out.points) p = {k * p[0] + dx, k * p[1] + dy, k * p[2] + dz};
  return out;
}

SurfaceMesh joined(const SurfaceMesh& a, const SurfaceMesh& b) {
  SurfaceMesh out = a;
  const int n = int(a.points.size());
  out.points.insert(out.points.end(), b.points.begin(), b.points.end());
  for (const Triangle& t : b.triangles) out.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  return out;
}

double centroid_x(const TetMesh& m, const Tet& t) {
  double x = 0;
  for (int v : t) x += m.points[v][0];
  return x / 4;
}

}  // namespace

TEST_CASE("solid_regions labels solids by their first boundary triangle", "[elements][regions]") {
  SECTION("one tet, or two sharing a face: one solid, no labels") {
    TetMesh one;
    add_tet(one, 0.0);
    CHECK(solid_regions(one).empty());
    TetMesh two = one;
    two.points.push_back({1, 1, 1});
    two.tets.push_back({1, 2, 3, 4});  // shares face (1, 2, 3)
    CHECK(solid_regions(two).empty());
  }
  SECTION("two apart: labelled in the order of their boundary triangles") {
    TetMesh m;
    add_tet(m, 0.0);
    add_tet(m, 5.0);
    CHECK(solid_regions(m) == std::vector<int>{1, 2});
    std::rotate(m.boundary.begin(), m.boundary.begin() + 4, m.boundary.end());
    CHECK(solid_regions(m) == std::vector<int>{2, 1});
  }
  SECTION("tets that meet only at a vertex or an edge are apart") {
    TetMesh m;
    add_tet(m, 0.0);
    m.points.push_back({-1, 0, 0});
    m.points.push_back({0, -1, 0});
    m.points.push_back({0, 0, -1});
    m.tets.push_back({0, 4, 6, 5});  // meets the first tet at vertex 0 only
    m.points.push_back({0.5, -1, 0});
    m.points.push_back({0.5, -0.5, -1});
    m.tets.push_back({0, 1, 7, 8});  // meets the first at edge (0, 1), the second at vertex 0
    // Their boundaries are not given: labelled after, by lowest tet.
    CHECK(solid_regions(m) == std::vector<int>{1, 2, 3});
  }
  SECTION("an empty mesh has none") { CHECK(solid_regions(TetMesh{}).empty()); }
}

TEST_CASE("mesh_surface labels each solid; cavities are not solids", "[elements][regions]") {
  const SurfaceMesh cube = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  SECTION("two cubes apart: the first in the file is region 1") {
    const SurfaceMesh surface = joined(moved(cube, 1.0, 3.0, 0.0, 0.0), cube);
    const MeshResult r = tetfront::mesh_surface(surface);
    REQUIRE(r.certified);
    REQUIRE(r.mesh.tet_regions.size() == r.mesh.tets.size());
    for (std::size_t t = 0; t < r.mesh.tets.size(); ++t)
      CHECK(r.mesh.tet_regions[t] == (centroid_x(r.mesh, r.mesh.tets[t]) > 2.0 ? 1 : 2));
    SECTION("and the optimisation of that mesh keeps labels 7 and 9 on their cubes") {
      TetMesh labelled = r.mesh;
      for (int& label : labelled.tet_regions) label = label == 1 ? 9 : 7;
      tetfront::Options options;
      options.optimize_passes = 3;
      const MeshResult o = tetfront::optimize_tet_mesh(labelled, options);
      REQUIRE(o.certified);
      REQUIRE(o.optimization.vertices_moved > 0);
      REQUIRE(o.mesh.tet_regions.size() == o.mesh.tets.size());
      for (std::size_t t = 0; t < o.mesh.tets.size(); ++t)
        CHECK(o.mesh.tet_regions[t] == (centroid_x(o.mesh, o.mesh.tets[t]) > 2.0 ? 9 : 7));
    }
  }
  SECTION("a cube with a cavity is one solid") {
    const MeshResult r = tetfront::mesh_surface(
        tetfront::read_surface(tetfront_test::data_path("cube_cavity.off")));
    REQUIRE(r.certified);
    CHECK(r.mesh.tet_regions.empty());
  }
  SECTION("a cube inside the cavity is a solid of its own") {
    // cube_cavity's cavity is [0.3, 0.7]^3; the inner cube [0.4, 0.6]^3.
    const SurfaceMesh outer = tetfront::read_surface(tetfront_test::data_path("cube_cavity.off"));
    const MeshResult r = tetfront::mesh_surface(joined(outer, moved(cube, 0.2, 0.4, 0.4, 0.4)));
    REQUIRE(r.certified);
    REQUIRE(r.mesh.tet_regions.size() == r.mesh.tets.size());
    std::set<int> labels(r.mesh.tet_regions.begin(), r.mesh.tet_regions.end());
    CHECK(labels == std::set<int>{1, 2});
    for (std::size_t t = 0; t < r.mesh.tets.size(); ++t) {
      bool inside = true;  // the centroid in the inner cube (its corners are within rounding)
      for (int k = 0; k < 3; ++k) {
        double c = 0;
        for (int v : r.mesh.tets[t]) c += r.mesh.points[v][k] / 4;
        inside = inside && c > 0.4 && c < 0.6;
      }
      CHECK(r.mesh.tet_regions[t] == (inside ? 2 : 1));
    }
  }
}

TEST_CASE("seeded_regions labels the seeds' solids, the others after the largest label",
          "[elements][regions]") {
  // Three tets at x = 0, 3 and 6: solids 1, 2 and 3 by their first triangles.
  TetMesh m;
  for (double dx : {0.0, 3.0, 6.0}) add_tet(m, dx);
  const std::vector<int> solids = solid_regions(m);
  REQUIRE(solids == std::vector<int>{1, 2, 3});
  using tetfront::elements::seeded_regions;
  // As `tetgen -A` numbers them: the middle one seeded -2, the others 1, 2.
  CHECK(seeded_regions(m, solids, {{{3.1, 0.1, 0.1}, -2}}) == std::vector<int>{1, -2, 2});
  // Seeded 7 and 8 (the seed on a face counts: the closed tet holds it).
  CHECK(seeded_regions(m, solids, {{{6.0, 0.2, 0.2}, 8}, {{0.2, 0.2, 0.2}, 7}}) ==
        std::vector<int>{7, 9, 8});
  // One solid (no labels): all take the seed's.
  TetMesh one;
  add_tet(one, 0.0);
  CHECK(seeded_regions(one, {}, {{{0.1, 0.1, 0.1}, 5}}) == std::vector<int>{5});
  // A seed in no tet: none.
  CHECK(seeded_regions(m, solids, {{{1.5, 0.1, 0.1}, 4}}).empty());
}

TEST_CASE("mesh_surface gives the region list's labels to the solids", "[elements][regions]") {
  const SurfaceMesh cube = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  SurfaceMesh surface = joined(moved(cube, 1.0, 3.0, 0.0, 0.0), cube);
  surface.region_seeds = {{{0.5, 0.5, 0.5}, 12}};  // the second cube's centre
  const MeshResult r = tetfront::mesh_surface(surface);
  REQUIRE(r.certified);
  REQUIRE(r.mesh.tet_regions.size() == r.mesh.tets.size());
  for (std::size_t t = 0; t < r.mesh.tets.size(); ++t)
    CHECK(r.mesh.tet_regions[t] == (centroid_x(r.mesh, r.mesh.tets[t]) > 2.0 ? 13 : 12));
  // One solid, one seed: every tet gets its label.
  SurfaceMesh single = cube;
  single.region_seeds = {{{0.5, 0.5, 0.5}, 4}};
  const MeshResult s = tetfront::mesh_surface(single);
  REQUIRE(s.certified);
  CHECK(s.mesh.tet_regions == std::vector<int>(s.mesh.tets.size(), 4));
}
