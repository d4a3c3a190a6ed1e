// Edge split: a new vertex on an interior edge, moved into the ring's cavity
// and smoothed; the volume stays exact, every tet positive; refused (and the
// mesh left as it was) on a boundary edge.
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

#include "optimize/complex_support.h"
#include "optimize/split_edges.h"
#include "optimize/tet_complex.h"

using namespace tetfront;
using optimize::TetComplex;
using namespace tetfront_test;

namespace {

// Three long thin tets around the axis (3, 4) of a tall bipyramid, all
// vertices fixed (as on a surface): no smoothing can help them.
TetMesh tall_ring() {
  TetMesh m;
  m.points = {{1, 0, 0}, {-0.5, 0.8660254037844386, 0}, {-0.5, -0.8660254037844386, 0},
              {0, 0, 1.5}, {0, 0, -1.5}};
  m.tets = {{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}};
  auto p = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  for (Tet& t : m.tets)
    if (CGAL::orientation(p(t[0]), p(t[1]), p(t[2]), p(t[3])) != CGAL::POSITIVE)
      std::swap(t[2], t[3]);
  return m;
}

}  // namespace

TEST_CASE("splitting the long axis of a thin ring", "[optimize]") {
  const TetMesh mesh = tall_ring();
  REQUIRE(all_positive(mesh));
  TetComplex m(mesh, 5);
  const double before = worst_objective(m);
  REQUIRE(optimize::split_edge(m, 3, 4));
  const TetMesh after = m.to_tet_mesh({});
  CHECK(after.points.size() == 6);
  CHECK(after.tets.size() == 6);
  CHECK(all_positive(after));
  CHECK(six_volume(after) == six_volume(mesh));
  CHECK(worst_objective(m) > before);
  for (int i = 0; i < 5; ++i) CHECK(after.points[i] == mesh.points[i]);  // fixed stay
}

TEST_CASE("no split of an edge whose tets do not close around it", "[optimize]") {
  TetComplex m(tall_ring(), 5);
  // (0, 1) is on the ring's outer boundary: one tet, no closed link.
  CHECK_FALSE(optimize::split_edge(m, 0, 1));
  CHECK(m.to_tet_mesh({}).tets.size() == 3);
  CHECK(m.vertex_count() == 5);
}
