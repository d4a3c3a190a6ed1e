// The exact tet-pair contact classification on touching, coplanar, shared
// face/edge/vertex and edge-crossing configurations.
#include <catch2/catch.hpp>

#include "predicates/tet_pair.h"

using namespace tetfront;
using namespace tetfront::predicates;

namespace {

IndexedTet tet(std::array<int, 4> id, std::array<Point, 4> p) {
  if (CGAL::orientation(p[0], p[1], p[2], p[3]) < 0) {
    std::swap(id[0], id[1]);
    std::swap(p[0], p[1]);
  }
  return {id, p};
}

const Point o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);

}  // namespace

TEST_CASE("tets sharing a face: opposite sides are proper, the same side overlaps") {
  const IndexedTet a = tet({0, 1, 2, 3}, {o, x, y, z});
  CHECK(classify_tet_pair(a, tet({0, 1, 2, 4}, {o, x, y, Point(0.2, 0.2, -1)})) == TetContact::proper);
  CHECK(classify_tet_pair(a, tet({0, 1, 2, 4}, {o, x, y, Point(0.2, 0.2, 0.5)})) == TetContact::overlap);
}

TEST_CASE("tets sharing an edge or a vertex") {
  const IndexedTet a = tet({0, 1, 2, 3}, {o, x, y, z});
  // Across the edge o-z, in the wedge beside a: proper.
  CHECK(classify_tet_pair(a, tet({0, 3, 4, 5}, {o, z, Point(-1, 0.5, 0), Point(-1, -0.5, 0)})) == TetContact::proper);
  // Folded back into a: overlap.
  CHECK(classify_tet_pair(a, tet({0, 3, 4, 5}, {o, z, Point(1, 1, 0), Point(0.5, 1, 0)})) == TetContact::overlap);
  // Sharing o only, mirrored through it: proper.
  CHECK(classify_tet_pair(a, tet({0, 4, 5, 6}, {o, Point(-1, 0, 0), Point(0, -1, 0), Point(0, 0, -1)})) == TetContact::proper);
  // Sharing o only, pointing into a: overlap.
  CHECK(classify_tet_pair(a, tet({0, 4, 5, 6}, {o, Point(1, 0.1, 0.1), Point(0.1, 1, 0.1), Point(0.1, 0.1, 1)})) ==
        TetContact::overlap);
  // Sharing o, with a coplanar face beside a's face z = 0 (a flat boundary).
  CHECK(classify_tet_pair(a, tet({0, 2, 4, 5}, {o, y, Point(-1, 0, 0), Point(-0.2, 0.3, 1)})) == TetContact::proper);
}

TEST_CASE("vertex-disjoint tets: apart, touching and crossing") {
  const IndexedTet a = tet({0, 1, 2, 3}, {o, x, y, z});
  CHECK(classify_tet_pair(a, tet({4, 5, 6, 7}, {Point(2, 2, 2), Point(3, 2, 2), Point(2, 3, 2), Point(2, 2, 3)})) ==
        TetContact::proper);
  // A vertex of b inside a's face x + y + z = 1: a hanging vertex.
  const Point on_face(0.25, 0.25, 0.5);
  CHECK(classify_tet_pair(a, tet({4, 5, 6, 7}, {on_face, Point(1, 1, 1), Point(2, 1, 1), Point(1, 2, 1)})) ==
        TetContact::nonconforming);
  // Coplanar contact of faces z = 0 across the plane: touching, not overlap.
  CHECK(classify_tet_pair(a, tet({4, 5, 6, 7}, {Point(0.1, 0.1, 0), Point(2, 0.1, 0), Point(0.1, 2, 0), Point(0.1, 0.1, -1)})) ==
        TetContact::nonconforming);
  // Edges crossing, separable only by an edge-edge axis: apart.
  const IndexedTet flat_x = tet({0, 1, 2, 3}, {Point(-1, 0, 0), Point(1, 0, 0), Point(0, 0.1, -1), Point(0, -0.1, -1)});
  CHECK(classify_tet_pair(flat_x, tet({4, 5, 6, 7}, {Point(0, -1, 0.01), Point(0, 1, 0.01), Point(0.1, 0, 1), Point(-0.1, 0, 1)})) ==
        TetContact::proper);
  CHECK(classify_tet_pair(flat_x, tet({4, 5, 6, 7}, {Point(0, -1, -0.01), Point(0, 1, -0.01), Point(0.1, 0, 1), Point(-0.1, 0, 1)})) ==
        TetContact::overlap);
}

TEST_CASE("exactness: a contact 1e-17 off the plane is not a touch") {
  const IndexedTet a = tet({0, 1, 2, 3}, {Point(1e7, 1e7, 1e7), Point(1e7 + 1, 1e7, 1e7), Point(1e7, 1e7 + 1, 1e7), Point(1e7, 1e7, 1e7 + 1)});
  const double below = std::nextafter(1e7, 0.0);
  // b's top vertex one ulp below a's bottom face z = 1e7: apart.
  CHECK(classify_tet_pair(a, tet({4, 5, 6, 7}, {Point(1e7 + 0.2, 1e7 + 0.2, below), Point(1e7 - 1, 1e7, 1e7 - 1), Point(1e7 + 1, 1e7 - 1, 1e7 - 1), Point(1e7, 1e7 + 2, 1e7 - 1)})) ==
        TetContact::proper);
  // Exactly on it: a hanging vertex.
  CHECK(classify_tet_pair(a, tet({4, 5, 6, 7}, {Point(1e7 + 0.25, 1e7 + 0.25, 1e7), Point(1e7 - 1, 1e7, 1e7 - 1), Point(1e7 + 1, 1e7 - 1, 1e7 - 1), Point(1e7, 1e7 + 2, 1e7 - 1)})) ==
        TetContact::nonconforming);
}
