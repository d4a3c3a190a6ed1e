// Q2-Q7 report which test failed and what it measured, and still_fails
// reads that back at another level: it must agree with the test itself on
// both sides of the measured value, or a face would be skipped wrongly.
#include <array>
#include <catch2/catch.hpp>
#include <utility>
#include <vector>

#include "quality/distances.h"
#include "stages/candidate.h"

using tetfront::Point;
using tetfront::front::FailedTest;
using tetfront::front::Front;
using tetfront::stages::Candidate;
using tetfront::stages::Failure;
using tetfront::stages::LoopCriteria;
using tetfront::stages::Neighbourhood;
using tetfront::stages::still_fails;

namespace {

// Only min d_lp (Q3) set: the other tests pass whatever the front.
LoopCriteria edge_point_only(double bound) {
  LoopCriteria k;
  k.min_edge_point = bound;
  return k;
}

// Base face (0, 1, 2) of `points` on the front with the faces `others`, and
// its candidate with the new apex `apex`. (Built in place: the front keeps a
// reference to the points.)
struct NewApexCase {
  std::vector<Point> points;
  Front front{points};
  Neighbourhood near;
  Candidate cand;
  Point apex;

  NewApexCase(std::vector<Point> p, const std::vector<std::array<int, 3>>& others,
              const Point& new_apex)
      : points(std::move(p)), apex(new_apex) {
    near.base = front.add_or_close(0, 1, 2);
    for (const auto& f : others) front.add_or_close(f[0], f[1], f[2]);
    int blocker = -1;
    REQUIRE(tetfront::stages::make_candidate(front, {0, 1, 2}, -1, apex, cand, blocker));
  }
  bool suitable(const LoopCriteria& k, const std::vector<int>& sphere_nodes, Failure& failure) {
    return tetfront::stages::is_suitable(points, front, near, cand, k, 1.0, sphere_nodes,
                                         failure);
  }
};

}  // namespace

TEST_CASE("still_fails: validity at every level, Q2-Q7 while the bound exceeds the measure",
          "[stages][quality_criteria]") {
  CHECK(still_fails(LoopCriteria{}, 1.0, FailedTest::validity, 0.0));
  const LoopCriteria strict = edge_point_only(0.67);
  CHECK(still_fails(strict, 1.0, FailedTest::edge_point, 0.5));
  CHECK_FALSE(still_fails(strict, 1.0, FailedTest::edge_point, 0.67));  // not below it
  CHECK_FALSE(still_fails(strict, 0.5, FailedTest::edge_point, 0.5));   // bound x length
  CHECK_FALSE(still_fails(strict, 1.0, FailedTest::edge_edge, 0.0));    // a zero bound
  LoopCriteria angles;
  angles.min_face_edge_angle = M_PI / 4;  // Q6 measures the sine
  angles.min_face_face_angle = M_PI / 3;
  CHECK(still_fails(angles, 1.0, FailedTest::face_edge_angle, 0.7));
  CHECK_FALSE(still_fails(angles, 1.0, FailedTest::face_edge_angle, 0.71));
  CHECK(still_fails(angles, 1.0, FailedTest::face_face_angle, 1.0));
  CHECK_FALSE(still_fails(angles, 1.0, FailedTest::face_face_angle, 1.1));
  angles.min_face_edge_angle = 0;
  CHECK_FALSE(still_fails(angles, 1.0, FailedTest::face_edge_angle, 0.0));
}

TEST_CASE("is_suitable: a node near a new edge fails Q3 with its distance",
          "[stages][quality_criteria]") {
  // Base face (a, b, c) in z = 0, unmeshed above; the apex p is new. Front
  // node q lies 0.099 from new edge a-p, in the face (q, r, t) above.
  NewApexCase test({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.22, 0.08, 0.4}, {0.6, 0.1, 0.9},
                    {0.2, 0.6, 0.9}},
                   {{3, 4, 5}}, Point(0.3, 0.3, 0.8));
  const std::vector<Point>& points = test.points;
  const Point& p = test.apex;
  const double distance = tetfront::quality::point_segment_distance(points[3], points[0], p);
  REQUIRE(distance == Approx(0.07 * std::sqrt(2.0)));
  const std::vector<int> sphere_nodes{3};

  Failure failure;
  REQUIRE_FALSE(test.suitable(edge_point_only(0.5), sphere_nodes, failure));
  CHECK(failure.test == FailedTest::edge_point);
  CHECK(failure.measure == distance);
  // q blocks while it is a front node, whichever of its faces leave.
  CHECK(failure.blocker.kind == tetfront::front::Blocker::Kind::node);
  CHECK(failure.blocker.a == 3);
  for (double factor : {0.99, 1.01}) {
    INFO("bound = " << factor << " x the distance");
    const LoopCriteria k = edge_point_only(factor * distance);
    Failure again;
    CHECK(test.suitable(k, sphere_nodes, again) ==
          !still_fails(k, 1.0, failure.test, failure.measure));
  }
}

TEST_CASE("is_suitable: of the sphere's nodes that fail Q3, the least index blocks, in any order",
          "[stages][quality_criteria]") {
  // As above, with a second face whose node 6 is nearer the new edge a-p
  // than node 3: the blocker is node 3 all the same, whatever the order of
  // the sphere's nodes (they come in the R-tree's order).
  NewApexCase test({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.22, 0.08, 0.4}, {0.6, 0.1, 0.9},
                    {0.2, 0.6, 0.9}, {0.18, 0.12, 0.4}, {0.9, 0.9, 0.2}, {0.9, 0.2, 0.9}},
                   {{3, 4, 5}, {6, 7, 8}}, Point(0.3, 0.3, 0.8));
  const std::vector<Point>& points = test.points;
  const Point& p = test.apex;
  using tetfront::quality::point_segment_distance;
  const double d3 = point_segment_distance(points[3], points[0], p);
  const double d6 = point_segment_distance(points[6], points[0], p);
  REQUIRE(d6 < d3);
  REQUIRE(d3 < 0.5);
  for (const std::vector<int>& sphere_nodes : {std::vector<int>{3, 6}, std::vector<int>{6, 3},
                                               std::vector<int>{6, 4, 3, 5}}) {
    Failure failure;
    REQUIRE_FALSE(test.suitable(edge_point_only(0.5), sphere_nodes, failure));
    CHECK(failure.test == FailedTest::edge_point);
    CHECK(failure.blocker.kind == tetfront::front::Blocker::Kind::node);
    CHECK(failure.blocker.a == 3);
    CHECK(failure.measure == d3);
  }
  // Without nodes 3, 4 and 5 (also within 0.5), node 6 blocks, with its
  // distance; node 8 is farther than the bound.
  REQUIRE(point_segment_distance(points[8], points[0], p) > 0.5);
  Failure failure;
  REQUIRE_FALSE(test.suitable(edge_point_only(0.5), {8, 6}, failure));
  CHECK(failure.blocker.a == 6);
  CHECK(failure.measure == d6);
}
