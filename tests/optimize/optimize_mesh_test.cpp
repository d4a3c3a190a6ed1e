// The optimisation pass as a whole: its flip sweeps plan tets on two threads
// and carry the plans out in order, which must make the same mesh as
// planning each tet in turn on one.
#include "optimize/optimize_mesh.h"

#include <catch2/catch.hpp>
#include <cmath>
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

// A closed cylinder as CAD tessellates it: `segments` points per rim, the
// side in one band of needle triangles, each cap a fan from its centre.
SurfaceMesh fan_cylinder(int segments, double radius, double height) {
  SurfaceMesh s;
  for (double z : {0.0, height})
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * M_PI * i / segments;
      s.points.push_back({radius * std::cos(a), radius * std::sin(a), z});
    }
  const int bottom = int(s.points.size()), top = bottom + 1;
  s.points.push_back({0, 0, 0});
  s.points.push_back({0, 0, height});
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    s.triangles.push_back({i, j, segments + j});
    s.triangles.push_back({i, segments + j, segments + i});
    s.triangles.push_back({bottom, j, i});
    s.triangles.push_back({top, segments + i, segments + j});
  }
  return s;
}

}  // namespace

TEST_CASE("optimize_mesh: never worse than the generated mesh", "[optimize]") {
  // Every tet of a thin pin is poor, so every move serves its worst tet.
  // Collapses and flips that raised it took the pin's few good tets with
  // them: mean η fell from 0.129 to 0.004 before such sweeps were undone
  // (and run again with moves that keep the mean: 0.218).
  const auto [segments, radius, height] = GENERATE(table<int, double, double>(
      {{24, 0.05, 3.0}, {48, 0.5, 2.0}, {96, 0.5, 0.3}, {64, 1.0, 0.5}}));
  CAPTURE(segments, radius, height);
  const MeshResult r = mesh_surface(fan_cylinder(segments, radius, height), Options{});
  REQUIRE(r.converged);
  CHECK(r.certified);
  const QualitySummary& before = r.optimization.before;
  const QualitySummary& after = r.optimization.after;
  CHECK(after.eta_mean >= before.eta_mean);
  CHECK(after.eta_min >= before.eta_min);
  CHECK(after.dihedral_min >= before.dihedral_min);
}

TEST_CASE("optimize_mesh: sweeps undone for the mean are run again keeping it", "[optimize]") {
  // On this plate, thinner than h, the sweeps end below the generated mean
  // η. Run again from the generated mesh with moves that keep the mean,
  // they still remove its slivers (4.1 degrees before; 18.5 after).
  const SurfaceMesh surface = read_surface(tetfront_test::data_path("gmsh_thin_plate.off"));
  const MeshResult r = mesh_surface(surface, Options{});
  REQUIRE(r.converged);
  CHECK(r.certified);
  const OptimizationReport& o = r.optimization;
  CHECK(o.sweeps_undone > 0);
  CHECK(o.after.eta_mean >= o.before.eta_mean);
  CHECK(o.after.eta_min >= o.before.eta_min);
  CHECK(o.after.dihedral_min > o.before.dihedral_min + 10);
  CHECK(o.after.tets_with_dihedral_below_10 == 0);
}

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
