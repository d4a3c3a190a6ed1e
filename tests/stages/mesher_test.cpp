// The mesher end to end through the public API: read_surface, mesh_surface
// with the default Options, on the surfaces of data/.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>

#include "graded_shell.h"
#include "quality/quality_report.h"
#include "stages/mesh_result_checks.h"
#include "stages/mesher.h"
#include "test_paths.h"
#include "tetfront/tetfront.h"

using tetfront::MeshResult;
using tetfront::Point3;
using tetfront::SurfaceMesh;
using tetfront::TetMesh;
using tetfront_test::check_mesh_of;
using tetfront_test::identical;
using tetfront_test::same_bits;

namespace {

void check_mesh(const std::string& name, double nominal_volume, double nominal_tolerance) {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path(name));
  check_mesh_of(name, surface, tetfront::Options(), nominal_volume, nominal_tolerance);
}

}  // namespace

TEST_CASE("mesher: cube_h5", "[stages][mesher]") { check_mesh("cube_h5.off", 1.0, 0.0); }

TEST_CASE("mesher: --no-optimize gives the generated mesh", "[stages][mesher]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  tetfront::Options options;
  options.optimize = false;
  const MeshResult r = tetfront::mesh_surface(surface, options);
  REQUIRE(r.status == tetfront::Status::ok);
  CHECK_FALSE(r.optimization.ran);
  CHECK(int(r.mesh.tets.size()) == r.stage1_tets + r.stage2_tets);
  CHECK(std::count(r.mesh.tet_stage.begin(), r.mesh.tet_stage.end(), 1) == r.stage1_tets);
  CHECK(std::count(r.mesh.tet_stage.begin(), r.mesh.tet_stage.end(), 2) == r.stage2_tets);
  const MeshResult optimized = tetfront::mesh_surface(surface);
  REQUIRE(optimized.status == tetfront::Status::ok);
  // The optimisation starts from exactly the mesh that --no-optimize gives.
  CHECK(optimized.optimization.before.eta_mean ==
        tetfront::quality::measure_quality(r.mesh).eta.mean);
  CHECK(optimized.optimization.after.eta_mean > optimized.optimization.before.eta_mean);
}

TEST_CASE("mesher: the optimisation stops when a sweep gains less than optimize_min_gain",
          "[stages][mesher]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h12.off"));
  auto optimised = [&](double min_gain) {
    tetfront::Options options;
    options.optimize_min_gain = min_gain;
    const MeshResult r = tetfront::mesh_surface(surface, options);
    REQUIRE(r.status == tetfront::Status::ok);
    REQUIRE(r.certified);
    return r.optimization;
  };
  const tetfront::OptimizationReport never = optimised(0.0);
  const tetfront::OptimizationReport by_default = optimised(tetfront::Options().optimize_min_gain);
  const tetfront::OptimizationReport soon = optimised(1.0);
  // Every sweep of this cube gains something: with 0 it runs the budget.
  CHECK(never.passes == tetfront::Options().optimize_passes);
  CHECK(by_default.passes < never.passes);
  CHECK(soon.passes < by_default.passes);
  // While a sweep leaves fewer poor tets it goes on, whatever the gain.
  CHECK(soon.passes >= 2);
  CHECK(soon.after.eta_frac_above_half == 1.0);
  // The sweeps the default skips gain less than 1e-3 of mean η each.
  CHECK(never.after.eta_mean >= by_default.after.eta_mean);
  CHECK(never.after.eta_mean - by_default.after.eta_mean <
        (never.passes - by_default.passes) * tetfront::Options().optimize_min_gain);
}

TEST_CASE("mesher: should_stop cancels, in generation and in optimisation", "[stages][mesher]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h12.off"));
  for (int stop_at : {1, 3, 40}) {
    INFO("stop at poll " << stop_at);
    int polls = 0;
    tetfront::Options options;
    options.should_stop = [&] { return ++polls >= stop_at; };
    const MeshResult r = tetfront::mesh_surface(surface, options);
    CHECK(r.status == tetfront::Status::cancelled);
    CHECK_FALSE(r.certified);
    CHECK(polls == stop_at);  // asked no more once it said stop
  }
  // Never stopping polls, and changes nothing.
  int polls = 0;
  tetfront::Options options;
  options.should_stop = [&] { return ++polls < 0; };
  const MeshResult r = tetfront::mesh_surface(surface, options);
  CHECK(r.status == tetfront::Status::ok);
  CHECK(polls > 40);
  CHECK(identical(r.mesh, tetfront::mesh_surface(surface).mesh));
}

TEST_CASE("mesher: a time limit stops generation, or the optimisation and keeps its mesh",
          "[stages][mesher]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  // A clock that advances one second per reading: the limit passes at a
  // chosen poll of the run, whatever the machine's speed.
  int readings = 0;
  const std::function<double()> clock = [&] { return double(readings++); };
  tetfront::Options options;
  options.time_limit = 1e9;
  const MeshResult roomy = tetfront::stages::mesh_surface_with_clock(surface, options, clock);
  REQUIRE(roomy.status == tetfront::Status::ok);
  CHECK_FALSE(roomy.time_limit_reached);
  CHECK(identical(roomy.mesh, tetfront::mesh_surface(surface).mesh));
  const int all_readings = readings;
  bool cut_generation = false, cut_optimisation = false;
  for (int limit = 1; limit < all_readings; ++limit) {
    INFO("time limit " << limit << " of " << all_readings << " readings");
    readings = 0;
    options.time_limit = limit - 0.5;
    const MeshResult r = tetfront::stages::mesh_surface_with_clock(surface, options, clock);
    // Reading k (from 0) says k seconds: the limit passed if the run read `limit`. (A poll a
    // second after the last one depends on the machine: the count may differ by run.)
    REQUIRE(r.time_limit_reached == (readings > limit));
    if (!r.time_limit_reached) continue;
    if (!r.converged) {
      cut_generation = true;
      CHECK(r.status == tetfront::Status::not_converged);
      CHECK_FALSE(r.certified);
      CHECK(r.front_faces_left > 0);
    } else {
      // The mesh as the optimisation left it: whole, certified, not yet as good.
      cut_optimisation = true;
      CHECK(r.status == tetfront::Status::ok);
      CHECK(r.certified);
      CHECK(r.optimization.cut_by_time_limit);
      CHECK(r.optimization.passes < roomy.optimization.passes);
      if (r.optimization.passes > 0) CHECK(r.optimization.after.eta_mean > r.optimization.before.eta_mean);
    }
  }
  CHECK(cut_generation);
  CHECK(cut_optimisation);
}

TEST_CASE("mesher: a run that does not converge says where its front was left",
          "[stages][mesher]") {
  // Stopped before the first pass: the front is the outer and the cavity's shell, two
  // components.
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_cavity.off"));
  tetfront::Options options;
  options.time_limit = 1e-9;
  const MeshResult r = tetfront::mesh_surface(surface, options);
  REQUIRE_FALSE(r.converged);
  CHECK(r.front_components_left == 2);
  REQUIRE(r.front_regions.size() == 2);
  CHECK(r.front_regions[0].faces >= r.front_regions[1].faces);
  CHECK(r.front_regions[0].faces + r.front_regions[1].faces == r.front_faces_left);
  tetfront::Point3 low = surface.points.front(), high = low;
  for (const tetfront::Point3& p : surface.points)
    for (int k = 0; k < 3; ++k) low[k] = std::min(low[k], p[k]), high[k] = std::max(high[k], p[k]);
  // The outer shell has the most faces and spans the input's box; the cavity lies inside it.
  CHECK(r.front_regions[0].min == low);
  CHECK(r.front_regions[0].max == high);
  for (int k = 0; k < 3; ++k) {
    CHECK(r.front_regions[1].min[k] > low[k]);
    CHECK(r.front_regions[1].max[k] < high[k]);
    CHECK(r.front_regions[1].min[k] < r.front_regions[1].max[k]);
  }
}

TEST_CASE("mesher: a time limit of a nanosecond stops Stage 1", "[stages][mesher]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h12.off"));
  tetfront::Options options;
  options.time_limit = 1e-9;
  const MeshResult r = tetfront::mesh_surface(surface, options);
  CHECK(r.status == tetfront::Status::not_converged);
  CHECK(r.time_limit_reached);
  CHECK(r.restarts == 0);  // no restart after the limit
  CHECK(r.stage2_tets == 0);
}

TEST_CASE("mesher: the boundary keeps the surface's triangle markers", "[stages][mesher]") {
  SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  for (std::size_t i = 0; i < surface.triangles.size(); ++i)
    surface.triangle_markers.push_back(int(i % 7) - 2);  // any ints, 0 and below too
  for (const bool optimize : {false, true}) {
    tetfront::Options options;
    options.optimize = optimize;
    const MeshResult r = tetfront::mesh_surface(surface, options);
    REQUIRE(r.status == tetfront::Status::ok);
    CHECK(r.mesh.boundary == surface.triangles);
    CHECK(r.mesh.boundary_markers == surface.triangle_markers);
  }
  surface.triangle_markers.clear();
  CHECK(tetfront::mesh_surface(surface).mesh.boundary_markers.empty());
}

TEST_CASE("optimize_tet_mesh: a generated mesh gets the mesher's own optimisation",
          "[stages][mesher][optimize]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  tetfront::Options generate_only;
  generate_only.optimize = false;
  for (const double scale : {1.0, std::ldexp(1.0, 600)}) {
    INFO("scale " << scale);
    SurfaceMesh scaled = surface;
    for (Point3& p : scaled.points)
      for (double& x : p) x *= scale;
    const MeshResult generated = tetfront::mesh_surface(scaled, generate_only);
    const MeshResult meshed = tetfront::mesh_surface(scaled);
    REQUIRE(generated.status == tetfront::Status::ok);
    REQUIRE(meshed.status == tetfront::Status::ok);
    // The surface's points are the first, as optimize_tet_mesh numbers them:
    // the same fixed vertices, so the same sweeps and the same mesh.
    const MeshResult r = tetfront::optimize_tet_mesh(generated.mesh);
    REQUIRE(r.status == tetfront::Status::ok);
    CHECK(r.certified);
    CHECK(identical(r.mesh, meshed.mesh));
    CHECK(r.optimization.after.eta_mean == meshed.optimization.after.eta_mean);
  }
}

TEST_CASE("optimize_tet_mesh: any numbering; the boundary, its markers and points kept",
          "[stages][mesher][optimize]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  tetfront::Options generate_only;
  generate_only.optimize = false;
  const TetMesh generated = tetfront::mesh_surface(surface, generate_only).mesh;
  // Reversed numbering: the interior vertices first.
  const int n = int(generated.points.size());
  TetMesh reversed;
  for (int v = n - 1; v >= 0; --v) reversed.points.push_back(generated.points[v]);
  auto flip = [n](auto cells) {
    for (auto& cell : cells)
      for (int& v : cell) v = n - 1 - v;
    return cells;
  };
  reversed.tets = flip(generated.tets);
  reversed.boundary = flip(generated.boundary);
  for (std::size_t i = 0; i < reversed.boundary.size(); ++i)
    reversed.boundary_markers.push_back(int(i % 5));
  const MeshResult r = tetfront::optimize_tet_mesh(reversed);
  REQUIRE(r.status == tetfront::Status::ok);
  CHECK(r.certified);
  CHECK(r.optimization.after.eta_mean > r.optimization.before.eta_mean);
  CHECK(r.optimization.after.dihedral_min >= r.optimization.before.dihedral_min);
  // Boundary vertices first, in index order: the surface's, from the last.
  const int b = int(surface.points.size());
  int moved = 0;
  for (int v = 0; v < b; ++v) moved += !same_bits(r.mesh.points[v], reversed.points[n - b + v]);
  CHECK(moved == 0);
  CHECK(r.mesh.boundary_markers == reversed.boundary_markers);
  // Each boundary triangle as given, renumbered: the same corners, bit-exact.
  REQUIRE(r.mesh.boundary.size() == reversed.boundary.size());
  for (std::size_t i = 0; i < r.mesh.boundary.size(); ++i)
    for (int k = 0; k < 3; ++k)
      moved += !same_bits(r.mesh.points[r.mesh.boundary[i][k]],
                          reversed.points[reversed.boundary[i][k]]);
  CHECK(moved == 0);
  tetfront::Options one_thread;
  one_thread.threads = 1;
  const MeshResult again = tetfront::optimize_tet_mesh(reversed, one_thread);
  CHECK(identical(again.mesh, r.mesh));
}

TEST_CASE("mesher: cube_h12", "[stages][mesher]") { check_mesh("cube_h12.off", 1.0, 0.0); }

TEST_CASE("mesher: sphere", "[stages][mesher]") {
  check_mesh("sphere.off", 4.0 / 3.0 * CGAL_PI, 0.03 * 4.0 / 3.0 * CGAL_PI);
}

TEST_CASE("mesher: cube with a cavity", "[stages][mesher]") {
  // Unit cube minus the cavity [0.3, 0.7]^3: 1 - 0.4^3 (up to the rounding of
  // 0.3 and 0.7 in doubles).
  check_mesh("cube_cavity.off", 1.0 - 0.064, 1e-12);
}

TEST_CASE("mesher: torus", "[stages][mesher]") {
  check_mesh("torus.off", 2 * CGAL_PI * CGAL_PI * 1.0 * 0.4 * 0.4,
             0.05 * 2 * CGAL_PI * CGAL_PI * 0.16);
}

TEST_CASE("mesher: a plate thinner than h_E converges in its first try's fallback rounds",
          "[stages][mesher]") {
  // 0.2 thick at h_E 0.35 (its mean edge): with 8 fallback rounds every
  // restart ended with a cavity of 40 faces through the plate (exit 4).
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("hard/plate.off"));
  const MeshResult r = check_mesh_of("plate.off", surface, tetfront::Options(), 3.2, 1e-12, false);
  CHECK(r.restarts == 0);
}

TEST_CASE("mesher: a graded surface gets a graded size field by default", "[stages][mesher]") {
  const SurfaceMesh surface = tetfront_test::graded_shell_surface(2);
  const double volume = 4.0 / 3 * M_PI * (1 - 0.008);  // of the round shell; the
  // icospheres enclose a little less
  const MeshResult graded =
      check_mesh_of("graded shell, automatic", surface, tetfront::Options(), volume, 0.3);
  const tetfront::SizeFieldReport& f = graded.size_field;
  CHECK(f.graded);
  CHECK(f.gradation == 1.3);
  CHECK(f.h_min > 0);
  CHECK(f.h_max > 4 * f.h_min);  // the surface's own spread
  CHECK(f.ratio_mean > 0.7);
  CHECK(f.ratio_mean < 1.4);
  CHECK(f.ratio_frac_within > 0.6);

  tetfront::Options uniform;
  uniform.size_mode = tetfront::SizeMode::uniform;
  const MeshResult constant = check_mesh_of("graded shell, uniform", surface, uniform, volume, 0.3);
  CHECK_FALSE(constant.size_field.graded);
  CHECK(constant.size_field.h_min == constant.size_field.h_max);
  // One h_E for all: far fewer of its edges match it than in the graded mesh.
  CHECK(constant.size_field.ratio_frac_within < f.ratio_frac_within);
}

TEST_CASE("mesher: a uniform surface stays uniform unless graded is asked", "[stages][mesher]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h5.off"));
  CHECK_FALSE(tetfront::mesh_surface(surface).size_field.graded);
  tetfront::Options graded;
  graded.size_mode = tetfront::SizeMode::graded;
  const MeshResult r = check_mesh_of("cube_h5, graded", surface, graded, 1.0, 0.0);
  CHECK(r.size_field.graded);
  CHECK(r.size_field.h_max <= r.size_used);  // capped by the largest surface size
}
