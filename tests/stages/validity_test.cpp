// V1-V2 (is_valid) with its hint: the face or node that failed the base
// face's previous candidate is tested first. It must never change a
// verdict, only which blocker a rejection reports.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "stages/candidate.h"

using tetfront::Point;
using tetfront::front::Blocker;
using tetfront::front::Front;
using tetfront::stages::Candidate;
using tetfront::stages::Neighbourhood;

namespace {

// Base face (0, 1, 2) in z = 0, unmeshed above; over it, a wall of two
// front faces at z = 0.5 (3, 4, 5), (3, 5, 6) and one standing face (7, 8, 9).
struct WalledFront {
  std::vector<Point> points{{0, 0, 0},     {1, 0, 0},    {0, 1, 0},      {-1, -1, 0.5},
                            {2, -1, 0.5},  {2, 2, 0.5},  {-1, 2, 0.5},   {0.6, 0.6, 0.1},
                            {0.9, 0.6, 0.1}, {0.6, 0.6, 0.4}};
  Front front{points};
  int base = front.add_or_close(0, 1, 2);
  int wall_a = front.add_or_close(3, 4, 5);
  int wall_b = front.add_or_close(3, 5, 6);
  int standing = front.add_or_close(7, 8, 9);
};

Candidate new_node_candidate(const Front& front, const Point& p) {
  Candidate c;
  int unused = -1;
  REQUIRE(tetfront::stages::make_candidate(front, {0, 1, 2}, -1, p, c, unused));
  return c;
}

bool valid_with_hint(const WalledFront& w, const Candidate& c, const Blocker& hint,
                     Blocker& blocker) {
  Neighbourhood near;
  near.base = w.base;
  if (hint.some()) near.scratch.validity_hints.add(hint);
  return tetfront::stages::is_valid(w.points, w.front, near, c, blocker);
}

}  // namespace

TEST_CASE("is_valid: the hint is reported when it blocks, and changes no verdict",
          "[stages][validity]") {
  const WalledFront w;
  // An apex above the wall: the tet crosses both wall faces.
  const Candidate high = new_node_candidate(w.front, Point(0.3, 0.3, 1.0));
  Blocker blocker;
  REQUIRE_FALSE(valid_with_hint(w, high, {}, blocker));
  REQUIRE(blocker.kind == Blocker::Kind::face);
  const int other_wall = blocker.a == w.wall_a ? w.wall_b : w.wall_a;
  CHECK_FALSE(valid_with_hint(w, high, Blocker::face(other_wall), blocker));
  CHECK(blocker.kind == Blocker::Kind::face);
  CHECK(blocker.a == other_wall);

  // A low apex: valid, whatever the hint (a face that misses it, a node outside).
  const Candidate low = new_node_candidate(w.front, Point(0.2, 0.2, 0.05));
  CHECK(valid_with_hint(w, low, {}, blocker));
  CHECK(valid_with_hint(w, low, Blocker::face(w.wall_a), blocker));
  CHECK(valid_with_hint(w, low, Blocker::node(9), blocker));
  CHECK(valid_with_hint(w, low, Blocker::edge(3, 5), blocker));  // not a V2 blocker

  // A node hint inside the tet blocks as that node.
  const Candidate wide = new_node_candidate(w.front, Point(0.8, 0.8, 0.6));
  CHECK_FALSE(valid_with_hint(w, wide, Blocker::node(9), blocker));
  CHECK(blocker.kind == Blocker::Kind::node);
  CHECK(blocker.a == 9);
}

TEST_CASE("is_valid: any hint gives the verdict of no hint (random apexes)",
          "[stages][validity]") {
  const WalledFront w;
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> coordinate(-0.5, 1.5), height(0.01, 1.2);
  const std::vector<Blocker> hints{Blocker::face(w.wall_a), Blocker::face(w.wall_b),
                                   Blocker::face(w.standing), Blocker::node(7),
                                   Blocker::node(8), Blocker::node(9)};
  int invalid = 0, valid = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Point p(coordinate(random), coordinate(random), height(random));
    const Candidate c = new_node_candidate(w.front, p);
    Blocker plain;
    const bool verdict = valid_with_hint(w, c, {}, plain);
    (verdict ? valid : invalid) += 1;
    for (const Blocker& hint : hints) {
      INFO("apex " << p << ", hint kind " << int(hint.kind) << " id " << hint.a);
      Blocker blocker;
      REQUIRE(valid_with_hint(w, c, hint, blocker) == verdict);
      CHECK(blocker.some() == !verdict);
    }
  }
  // Both verdicts occur, so the comparison is not vacuous.
  CHECK(valid > 20);
  CHECK(invalid > 20);
}
