// The optimisation pass as a whole: its flip sweeps plan tets on two threads
// and carry the plans out in order, which must make the same mesh as
// planning each tet in turn on one.
#include "optimize/optimize_mesh.h"

#include <catch2/catch.hpp>
#include <cstring>

#include "test_paths.h"
#include "tetfront/tetfront.h"

using namespace tetfront;

namespace {

// The points' bits, so that -0.0 and 0.0 differ and NaN equals itself.
bool same_bits(const std::vector<Point3>& a, const std::vector<Point3>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(Point3)) == 0;
}

}  // namespace

TEST_CASE("optimize_mesh: two threads make the one-thread mesh, bit for bit", "[optimize]") {
  const SurfaceMesh surface = read_surface(tetfront_test::data_path("cube_h12.off"));
  Options generate_only;
  generate_only.optimize = false;
  const MeshResult generated = mesh_surface(surface, generate_only);
  REQUIRE(generated.converged);
  const int fixed = int(surface.points.size());
  const auto never = [] { return false; };
  optimize::OptimizeCounts one, two;
  const TetMesh a = optimize::optimize_mesh(generated.mesh, fixed, 10, 1e-3, never, one, 1);
  const TetMesh b = optimize::optimize_mesh(generated.mesh, fixed, 10, 1e-3, never, two, 2);
  // Every kind of move the plans make was made, so both paths ran.
  CHECK(one.edges_removed > 0);
  CHECK(one.edges_collapsed > 0);
  CHECK(one.edges_split > 0);
  CHECK(two.passes == one.passes);
  CHECK(two.vertices_moved == one.vertices_moved);
  CHECK(two.edges_removed == one.edges_removed);
  CHECK(two.faces_flipped == one.faces_flipped);
  CHECK(two.edges_collapsed == one.edges_collapsed);
  CHECK(two.edges_split == one.edges_split);
  CHECK(b.tets == a.tets);
  CHECK(same_bits(b.points, a.points));
  // The surface is kept: its points first, bit-exact.
  REQUIRE(a.points.size() >= surface.points.size());
  CHECK(same_bits(std::vector<Point3>(a.points.begin(), a.points.begin() + fixed),
                  surface.points));
}
