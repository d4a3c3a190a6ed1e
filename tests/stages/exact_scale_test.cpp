// Meshing far from unit size (stages/exact_scale.h): mesh_surface on cubes of
// sides 2^±600 and 1e-300.
#include <catch2/catch.hpp>
#include <cmath>

#include "stages/mesh_result_checks.h"
#include "test_paths.h"
#include "tetfront/tetfront.h"

using tetfront::MeshResult;
using tetfront::Point3;
using tetfront::SurfaceMesh;
using tetfront_test::same_bits;

namespace {

SurfaceMesh times(const SurfaceMesh& s, double factor) {
  SurfaceMesh out = s;
  for (Point3& p : out.points)
    for (double& x : p) x *= factor;
  return out;
}

SurfaceMesh cube_h5() { return tetfront::read_surface(tetfront_test::data_path("cube_h5.off")); }

}  // namespace

TEST_CASE("exact scale: a cube of side 2^k meshes as the unit cube, times 2^k",
          "[stages][exact_scale]") {
  SurfaceMesh unit = cube_h5();
  for (std::size_t i = 0; i < unit.triangles.size(); ++i) unit.triangle_markers.push_back(int(i));
  const MeshResult base = tetfront::mesh_surface(unit);
  REQUIRE(base.status == tetfront::Status::ok);
  for (int k : {-600, 600}) {
    INFO("k = " << k);
    const double factor = std::ldexp(1.0, k);
    const SurfaceMesh surface = times(unit, factor);
    const MeshResult r = tetfront::mesh_surface(surface);
    REQUIRE(r.status == tetfront::Status::ok);
    CHECK(r.certified);
    CHECK(r.size_used == base.size_used * factor);
    CHECK(r.size_field.h_max == base.size_field.h_max * factor);
    // Every construction scales exactly with the coordinates: the same mesh.
    REQUIRE(r.mesh.tets == base.mesh.tets);
    CHECK(r.mesh.boundary_markers == unit.triangle_markers);
    REQUIRE(r.mesh.points.size() == base.mesh.points.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < r.mesh.points.size(); ++i) {
      const Point3& p = base.mesh.points[i];
      differ += !same_bits(r.mesh.points[i], {p[0] * factor, p[1] * factor, p[2] * factor});
    }
    CHECK(differ == 0);
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      differ += !same_bits(r.mesh.points[i], surface.points[i]);
    CHECK(differ == 0);
  }
}

TEST_CASE("exact scale: a cube of side 1e-300 meshes, certified, its volume exact",
          "[stages][exact_scale]") {
  // Before, squared lengths underflowed, every predicate fell back to exact
  // arithmetic, and the run crawled through the fallbacks for minutes.
  const SurfaceMesh surface = times(cube_h5(), 1e-300);
  const MeshResult r = tetfront::mesh_surface(surface);
  REQUIRE(r.status == tetfront::Status::ok);
  CHECK(r.certified);
  CHECK(r.size_used > 0);
  CHECK(r.size_used < 1e-299);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    moved += !same_bits(r.mesh.points[i], surface.points[i]);
  CHECK(moved == 0);
  CHECK(tetfront_test::six_volume(r.mesh) == tetfront_test::six_enclosed_volume(surface));
}
