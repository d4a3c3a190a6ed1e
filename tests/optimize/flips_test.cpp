// The topological moves on small configurations: 2-3 and edge removal
// (3-2, 4-4) keep the volume exactly, keep every tet positive, and are
// refused where they would not improve the worst tet or would be invalid.
#include <catch2/catch.hpp>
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
  REQUIRE(optimize::remove_edge(m, 3, 4, 0.0));
  CHECK(alive_tets(m) == 2);
  CHECK(all_positive(m));
  CHECK(six_volume(m) == before);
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
