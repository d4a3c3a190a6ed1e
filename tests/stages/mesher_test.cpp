// The mesher end to end through the public API: read_surface, mesh_surface
// with the default Options, on the surfaces of data/.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "exact_volume.h"
#include "graded_shell.h"
#include "kernel.h"
#include "quality/quality_report.h"
#include "test_paths.h"
#include "tetfront/tetfront.h"

using tetfront::MeshResult;
using tetfront::Point3;
using tetfront::SurfaceMesh;
using tetfront::TetMesh;
using tetfront_test::Exact;
using tetfront_test::six_volume;

namespace {

// 6 x the volume enclosed by the surface, exactly (divergence theorem: the
// sum over the outward triangles of det(p0, p1, p2)).
Exact six_enclosed_volume(const SurfaceMesh& s) {
  const Point3 origin = {0, 0, 0};
  Exact sum = 0;
  for (const tetfront::Triangle& t : s.triangles)
    sum += six_volume(origin, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
  return sum;
}

bool same_bits(const Point3& a, const Point3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool identical(const TetMesh& a, const TetMesh& b) {
  if (a.points.size() != b.points.size() || a.tets != b.tets || a.boundary != b.boundary ||
      a.tet_stage != b.tet_stage)
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (!same_bits(a.points[i], b.points[i])) return false;
  return true;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Meshes `surface` and checks everything a user relies on; returns the result.
MeshResult check_mesh_of(const std::string& name, const SurfaceMesh& surface,
                         const tetfront::Options& options, double nominal_volume,
                         double nominal_tolerance) {
  INFO(name);
  const auto start = std::chrono::steady_clock::now();
  const MeshResult r = tetfront::mesh_surface(surface, options);
  const double first_run = seconds_since(start);
  std::cout << name << ": " << r.mesh.tets.size() << " tets (" << r.stage1_tets << " + "
            << r.stage2_tets << "), " << r.restarts << " restarts, " << r.star_fills
            << " star fills, " << r.retreats << " retreats, " << first_run << " s\n";
  for (const std::string& f : r.certificate_failures) UNSCOPED_INFO("certificate: " << f);
  INFO("front faces left: " << r.front_faces_left << ", restarts " << r.restarts);
  REQUIRE(r.status == tetfront::Status::ok);
  REQUIRE(r.converged);
  REQUIRE(r.certified);
  CHECK(r.certificate_failures.empty());
  CHECK(r.front_faces_left == 0);
  const TetMesh& m = r.mesh;
  REQUIRE(!m.tets.empty());
  // The optimisation ran on the generated mesh and made it no worse.
  const tetfront::OptimizationReport& o = r.optimization;
  REQUIRE(o.ran);
  CHECK(o.before.tets == r.stage1_tets + r.stage2_tets);
  CHECK(o.after.tets == int(m.tets.size()));
  CHECK(o.after.eta_mean >= o.before.eta_mean);
  CHECK(o.after.eta_min >= o.before.eta_min);
  CHECK(o.after.dihedral_min >= o.before.dihedral_min);
  CHECK(o.after.dihedrals_below_10 <= o.before.dihedrals_below_10);
  REQUIRE(m.tet_stage.size() == m.tets.size());
  CHECK(std::count_if(m.tet_stage.begin(), m.tet_stage.end(),
                      [](std::uint8_t s) { return s < 1 || s > 3; }) == 0);
  CHECK(std::count(m.tet_stage.begin(), m.tet_stage.end(), 1) <= r.stage1_tets);

  // The input vertices come first, bit-exact, in input order.
  REQUIRE(m.points.size() >= surface.points.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < surface.points.size(); ++i) moved += !same_bits(m.points[i], surface.points[i]);
  CHECK(moved == 0);

  // Every tet positively oriented (exactly), vertex indices in range.
  const int n = int(m.points.size());
  std::size_t out_of_range = 0, not_positive = 0;
  for (const tetfront::Tet& t : m.tets) {
    bool in_range = true;
    for (int v : t) in_range &= v >= 0 && v < n;
    if (!in_range) {
      ++out_of_range;
      continue;
    }
    auto p = [&](int v) { return tetfront::Point(m.points[v][0], m.points[v][1], m.points[v][2]); };
    not_positive += CGAL::orientation(p(t[0]), p(t[1]), p(t[2]), p(t[3])) != CGAL::POSITIVE;
  }
  REQUIRE(out_of_range == 0);
  CHECK(not_positive == 0);

  // The tets fill exactly the enclosed volume.
  const Exact tets = six_volume(m), enclosed = six_enclosed_volume(surface);
  REQUIRE(enclosed > 0);
  const double relative = CGAL::to_double(CGAL::abs(tets - enclosed) / enclosed);
  INFO("volume: tets " << CGAL::to_double(tets) / 6 << ", enclosed "
                       << CGAL::to_double(enclosed) / 6 << ", relative difference " << relative);
  CHECK(relative <= 1e-12);
  CHECK(tets == enclosed);  // the identity holds exactly for a certified mesh
  CHECK(std::abs(CGAL::to_double(enclosed) / 6 - nominal_volume) <= nominal_tolerance);

  // Deterministic: a second run gives the same mesh, element by element.
  const MeshResult again = tetfront::mesh_surface(surface, options);
  REQUIRE(again.status == tetfront::Status::ok);
  CHECK(again.mesh.points.size() == m.points.size());
  CHECK(again.mesh.tets.size() == m.tets.size());
  CHECK(identical(again.mesh, m));
  CHECK(again.restarts == r.restarts);
  CHECK(again.stage1_tets == r.stage1_tets);
  return r;
}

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
