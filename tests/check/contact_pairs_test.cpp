// The contact check tests only the box pairs with a boundary tet when the
// orientation and face checks found nothing (mesh_overlap.cpp proves that
// this finds the same defects). Here both ways must give the same report on
// valid meshes, on meshes with overlaps, hanging vertices and folds, and on
// meshes whose defects make the check fall back to all pairs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "check/structured_mesh.h"
#include "tetfront/check.h"

using namespace tetfront;
using tetfront_test::add_box;
using tetfront_test::failing;

namespace {

CheckReport check(const TetMesh& mesh, bool all_pairs) {
  TetCheckOptions options;
  options.all_box_pairs = all_pairs;
  return check_tet_mesh(mesh, nullptr, options);
}

// Same classes, counts and offenders; returns the number of pairs tested
// with the boundary tets only and with all pairs.
std::pair<double, double> require_same_defects(const TetMesh& mesh) {
  const CheckReport some = check(mesh, false), all = check(mesh, true);
  REQUIRE(some.defects.size() == all.defects.size());
  for (std::size_t i = 0; i < some.defects.size(); ++i) {
    INFO(some.defects[i].key);
    CHECK(some.defects[i].count == all.defects[i].count);
    REQUIRE(some.defects[i].first.size() == all.defects[i].first.size());
    for (std::size_t k = 0; k < some.defects[i].first.size(); ++k)
      CHECK(some.defects[i].first[k].indices == all.defects[i].first[k].indices);
  }
  CHECK(some.marked_tets == all.marked_tets);
  return {some.find_figure("contact_pairs_tested")->value,
          all.find_figure("contact_pairs_tested")->value};
}

// Moves every vertex by up to `amount` in each coordinate.
void jitter(TetMesh& mesh, double amount, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-amount, amount);
  for (Point3& p : mesh.points)
    for (double& x : p) x += offset(random);
}

}  // namespace

TEST_CASE("a valid box: fewer pairs tested, nothing found either way") {
  TetMesh mesh;
  add_box(mesh, 4, 4, 4, {0, 0, 0});
  jitter(mesh, 0.1, 1);
  const auto [some, all] = require_same_defects(mesh);
  CHECK(failing(check(mesh, false)).empty());
  CHECK(some < all);
}

// True when the only defects are contacts, so that the boundary pairs were
// the first (and deciding) test.
bool contacts_only(const CheckReport& r) {
  const auto keys = failing(r);
  return !keys.empty() && std::all_of(keys.begin(), keys.end(), [](const std::string& k) {
    return k == "overlapping_tets" || k == "nonconforming_contacts";
  });
}

TEST_CASE("folds, overlaps and hanging vertices: the same defects either way") {
  int decided_by_boundary_pairs = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    INFO("seed " << seed);
    TetMesh mesh;
    add_box(mesh, 3, 3, 3, {0, 0, 0});
    // A second box beside, touching or crossing the first.
    const double shift = 2.5 + 0.05 * (seed % 13);
    add_box(mesh, 2, 2, 2, {shift, 0.37 * (seed % 3), 0.41 * (seed % 2)});
    // Large moves fold some tets; small ones leave them valid.
    jitter(mesh, seed % 4 == 0 ? 0.6 : 0.15, seed);
    require_same_defects(mesh);
    decided_by_boundary_pairs += contacts_only(check(mesh, false));
  }
  CHECK(decided_by_boundary_pairs >= 10);
}

TEST_CASE("a hanging vertex on a face shared by two boxes is found with the boundary tets") {
  TetMesh mesh;
  add_box(mesh, 2, 2, 2, {0, 0, 0});
  add_box(mesh, 1, 1, 1, {2, 0.5, 0.5});  // its face x = 2 lies inside the first box's
  require_same_defects(mesh);
  CHECK(failing(check(mesh, false)).count("nonconforming_contacts") == 1);
}
