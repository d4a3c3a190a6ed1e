// What a user relies on in every mesh_surface result: converged and
// certified, the optimisation no worse, the input vertices first and
// bit-exact, every tet positive and the enclosed volume filled exactly (all
// decided exactly), and, when asked, the same mesh on a second run.
#pragma once
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>

#include "exact_volume.h"
#include "kernel.h"
#include "tetfront/tetfront.h"

namespace tetfront_test {

using tetfront::MeshResult;
using tetfront::Point3;
using tetfront::SurfaceMesh;
using tetfront::TetMesh;


// 6 x the volume enclosed by the surface, exactly (divergence theorem: the
// sum over the outward triangles of det(p0, p1, p2)).
inline Exact six_enclosed_volume(const SurfaceMesh& s) {
  const Point3 origin = {0, 0, 0};
  Exact sum = 0;
  for (const tetfront::Triangle& t : s.triangles)
    sum += six_volume(origin, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
  return sum;
}

inline bool same_bits(const Point3& a, const Point3& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

inline bool identical(const TetMesh& a, const TetMesh& b) {
  if (a.points.size() != b.points.size() || a.tets != b.tets || a.boundary != b.boundary ||
      a.tet_stage != b.tet_stage)
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (!same_bits(a.points[i], b.points[i])) return false;
  return true;
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Meshes `surface` and checks everything a user relies on; returns the result.
inline MeshResult check_mesh_of(const std::string& name, const SurfaceMesh& surface,
                                const tetfront::Options& options, double nominal_volume,
                                double nominal_tolerance, bool check_rerun = true) {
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
  CHECK(r.front_components_left == 0);
  CHECK(r.front_regions.empty());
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
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    moved += !same_bits(m.points[i], surface.points[i]);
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

  if (!check_rerun) return r;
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

}  // namespace tetfront_test
