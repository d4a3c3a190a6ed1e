// The topological moves on small configurations: 2-3 and edge removal
// (3-2, 4-4) keep the volume exactly, keep every tet positive, and are
// refused where they would not improve the worst tet or would be invalid.
#include <catch2/catch.hpp>
#include <optional>
#include <cmath>

#include "optimize/complex_support.h"
#include "optimize/flip_faces.h"
#include "optimize/remove_edges.h"
#include "optimize/tet_complex.h"

using namespace tetfront;
using optimize::TetComplex;
using namespace tetfront_test;

namespace {

// A flat bipyramid: triangle (0, 1, 2) in z = 0 with apexes 3 above and 4
// below at height `h`. Two tets share the wide triangle.
TetMesh bipyramid(double h, double apex_x = 0.0) {
  TetMesh m;
  m.points = {{1, 0, 0}, {-0.5, 0.8660254037844386, 0}, {-0.5, -0.8660254037844386, 0},
              {apex_x, 0, h}, {apex_x, 0, -h}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  return m;
}

}  // namespace

TEST_CASE("2-3 flip of a flat bipyramid", "[optimize]") {
  TetComplex m(bipyramid(0.3), 5);
  REQUIRE(all_positive(m));
  const Exact before = six_volume(m);
  const double worst_before = std::min(m.objective(0), m.objective(1));
  int corner = 3;  // the face opposite apex 3
  REQUIRE(optimize::flip_face_2_3(m, 0, corner, 0.0));
  CHECK(alive_tets(m) == 3);
  CHECK(all_positive(m));
  CHECK(six_volume(m) == before);
  for (int t = 2; t < m.tet_slots(); ++t) CHECK(m.objective(t) > worst_before);
  SECTION("and the 3-2 edge removal undoes nothing it should not") {
    // The new edge (3, 4) is now the best configuration: removing it would
    // bring back the flat pair, so it is refused.
    CHECK_FALSE(optimize::remove_edge(m, 3, 4, 0.0));
    CHECK(alive_tets(m) == 3);
  }
}

TEST_CASE("3-2 edge removal of a tall bipyramid split around its axis", "[optimize]") {
  // Apexes at the regular height over the middle triangle: the two tets on
  // that triangle are regular, the three around the long axis (3, 4) are not.
  TetMesh mesh = bipyramid(std::sqrt(2.0));
  mesh.tets = {{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}};
  TetComplex m(mesh, 5);
  if (!all_positive(m)) {  // orient the ring the other way
    mesh.tets = {{3, 4, 1, 0}, {3, 4, 2, 1}, {3, 4, 0, 2}};
    m = TetComplex(mesh, 5);
  }
  REQUIRE(all_positive(m));
  const Exact before = six_volume(m);
  // Planning leaves the mesh as it is and finds the move remove_edge makes.
  const std::optional<optimize::Replacement> plan = optimize::plan_edge_removal(m, 3, 4, 0.0);
  REQUIRE(plan);
  CHECK(alive_tets(m) == 3);
  CHECK(plan->old.size() == 3);
  CHECK(plan->fresh.size() == 2);
  TetComplex applied = m;
  applied.apply(*plan, optimize::kOptimizedStage);
  REQUIRE(optimize::remove_edge(m, 3, 4, 0.0));
  CHECK(alive_tets(m) == 2);
  CHECK(all_positive(m));
  CHECK(six_volume(m) == before);
  for (int t = 0; t < m.tet_slots(); ++t) {
    CHECK(applied.alive(t) == m.alive(t));
    CHECK(applied.tet(t) == m.tet(t));
  }
}

TEST_CASE("2-3 flip is refused when the new edge misses the shared face", "[optimize]") {
  // Apexes far outside the triangle: the segment (3, 4) does not cross it, so
  // one of the three new tets would be inverted.
  TetComplex m(bipyramid(0.3, 3.0), 5);
  REQUIRE(all_positive(m));
  CHECK_FALSE(optimize::flip_face_2_3(m, 0, 3, 0.0));
  CHECK(alive_tets(m) == 2);
}

TEST_CASE("no flip across a boundary face or of an open edge ring", "[optimize]") {
  TetMesh single;
  single.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  single.tets = {{0, 1, 2, 3}};
  TetComplex m(single, 4);
  for (int corner = 0; corner < 4; ++corner) CHECK_FALSE(optimize::flip_face_2_3(m, 0, corner, 0.0));
  CHECK_FALSE(optimize::remove_edge(m, 0, 1, 0.0));
  TetComplex pair(bipyramid(0.3), 5);
  CHECK_FALSE(optimize::remove_edge(pair, 0, 1, 0.0));  // two tets: not a closed ring
}

TEST_CASE("edge removal keeps the volume when the ring holds a tet too flat to measure",
          "[optimize]") {
  // Three tets around edge (0, 3), from a thin CAD plate (abc_00000001):
  // vertices 2, 3 and 4 lie within 3e-5 of each other, so a ring tet's
  // inexact volume is not positive (objective -1) while its exact
  // orientation is. No 3-2 triangulation of this ring is positive; the
  // removal once replaced the ring by nothing, opening a hole.
  TetMesh mesh;
  mesh.points = {{0.24126547574996948, 0, 7.8899225627537817e-05},
                 {0.22206680476665497, -0.047776101577484242, 3.2878766432986595e-05},
                 {0.21941875215898202, -0.076563678880312749, 0.0025022672200809},
                 {0.21942111513587603, -0.076563693321822515, 0.0025234895650341638},
                 {0.21942229662432305, -0.076563700542577398, 0.0025341007375107956}};
  mesh.tets = {{0, 1, 2, 3}, {0, 3, 2, 4}, {0, 4, 1, 3}};
  for (double mean_eta : {0.0, 0.05, 0.2, 0.5, 1.0}) {
    CAPTURE(mean_eta);
    TetComplex m(mesh, 1);
    REQUIRE(all_positive(m));
    REQUIRE(worst_objective(m) == -1.0);
    const Exact before = six_volume(m);
    optimize::remove_edge(m, 0, 3, mean_eta);
    CHECK(all_positive(m));
    CHECK(six_volume(m) == before);
    CHECK(alive_tets(m) >= 2);
  }
}
