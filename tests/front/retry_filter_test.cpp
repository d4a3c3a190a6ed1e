// The retry filter: a rejected face waits until one of its events (its
// blocker leaving the front, a front edge from its base to a tried node, a
// node in its search sphere) wakes it, and a stale wait never wakes a newer
// rejection.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "front/retry_filter.h"

using tetfront::front::Blocker;
using tetfront::front::CandidateVerdict;
using tetfront::front::RetryFilter;
using tetfront::front::SearchSphere;

namespace {

const SearchSphere kSearch{tetfront::Point(0.5, 0.5, 0.5), 0.5, 0.4};  // box [0, 1]³
const std::vector<CandidateVerdict> kNoVerdicts;
const RetryFilter::CouldUse kAnyNode = [](const std::array<int, 3>&, const SearchSphere&) {
  return true;
};

}  // namespace

TEST_CASE("retry filter: a rejected face waits for its blocker", "[front][retry_filter]") {
  RetryFilter filter;
  filter.rejected(5, {0, 1, 2}, kSearch, {7}, {Blocker::face(10)}, kNoVerdicts);
  CHECK(filter.unchanged(5));
  CHECK_FALSE(filter.unchanged(4));
  filter.face_removed(11);  // not its blocker
  CHECK(filter.unchanged(5));
  filter.face_removed(10);
  CHECK_FALSE(filter.unchanged(5));
}

TEST_CASE("retry filter: a front edge from the base to a tried node wakes it",
          "[front][retry_filter]") {
  RetryFilter filter;
  filter.rejected(5, {0, 1, 2}, kSearch, {7}, {}, kNoVerdicts);
  filter.face_added({0, 1, 8});  // its edges meet no tried node
  CHECK(filter.unchanged(5));
  filter.face_added({3, 7, 2});  // edge (7, 2), either way round
  CHECK_FALSE(filter.unchanged(5));
}

TEST_CASE("retry filter: a node in the sphere's box that could be a candidate wakes it",
          "[front][retry_filter]") {
  RetryFilter filter;
  filter.rejected(5, {0, 1, 2}, kSearch, {}, {}, kNoVerdicts);
  int asked = 0;
  const RetryFilter::CouldUse never = [&](const std::array<int, 3>& base,
                                          const SearchSphere& sphere) {
    ++asked;
    CHECK(base == std::array<int, 3>{0, 1, 2});
    CHECK(sphere.radius == kSearch.radius);
    CHECK(sphere.min_quality == kSearch.min_quality);
    return false;
  };
  filter.node_added(CGAL::Bbox_3(2, 2, 2, 2, 2, 2), kAnyNode);  // outside the box
  CHECK(filter.unchanged(5));
  filter.node_added(CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.5), never);  // no candidate
  CHECK(asked == 1);
  CHECK(filter.unchanged(5));
  filter.node_added(CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.5), kAnyNode);
  CHECK_FALSE(filter.unchanged(5));
}

TEST_CASE("retry filter: a stale wait does not wake a newer rejection",
          "[front][retry_filter]") {
  RetryFilter filter;
  filter.rejected(5, {0, 1, 2}, kSearch, {7}, {Blocker::face(10)}, kNoVerdicts);
  filter.face_removed(10);  // woken
  filter.rejected(5, {0, 1, 2}, kSearch, {8}, {Blocker::face(11)}, kNoVerdicts);
  filter.face_added({0, 7, 9});  // the first rejection's edge (0, 7)
  CHECK(filter.unchanged(5));
  filter.face_added({1, 8, 9});  // the second's edge (1, 8)
  CHECK_FALSE(filter.unchanged(5));
}

TEST_CASE("retry filter: every face waiting on one event wakes, and waits reuse storage",
          "[front][retry_filter]") {
  RetryFilter filter;
  for (int round = 0; round < 3; ++round) {
    for (int face = 0; face < 100; ++face)
      filter.rejected(face, {0, 1, 2}, kSearch, {}, {Blocker::face(1000)}, kNoVerdicts);
    for (int face = 0; face < 100; ++face) REQUIRE(filter.unchanged(face));
    filter.face_removed(1000);
    int still = 0;
    for (int face = 0; face < 100; ++face) still += filter.unchanged(face);
    CHECK(still == 0);
    filter.clear();  // a new level
  }
}

TEST_CASE("retry filter: a node or an edge blocks until it leaves the front",
          "[front][retry_filter]") {
  RetryFilter filter;
  filter.rejected(5, {0, 1, 2}, kSearch, {}, {Blocker::node(9)}, kNoVerdicts);
  filter.rejected(6, {0, 1, 2}, kSearch, {}, {Blocker::edge(12, 4)}, kNoVerdicts);
  filter.face_removed(9);  // a face with the same id as the node: not it
  filter.edge_left(4, 13);
  filter.node_left(12);  // an end of the edge, not the edge
  CHECK(filter.unchanged(5));
  CHECK(filter.unchanged(6));
  filter.node_left(9);
  CHECK_FALSE(filter.unchanged(5));
  CHECK(filter.unchanged(6));
  filter.edge_left(12, 4);  // either way round
  CHECK_FALSE(filter.unchanged(6));
}

TEST_CASE("retry filter: a new level wakes every face but keeps its verdicts",
          "[front][retry_filter]") {
  RetryFilter filter;
  const std::vector<CandidateVerdict> verdicts{
      {7, Blocker::face(10), {-1, -1, -1}, 0, tetfront::front::FailedTest::edge_point, 0.25f}};
  filter.rejected(5, {0, 1, 2}, kSearch, {7}, {Blocker::face(10)}, verdicts);
  REQUIRE(filter.verdicts(5).size() == 1);
  filter.clear();
  CHECK_FALSE(filter.unchanged(5));
  // A verdict says at which levels it holds (stages::still_fails), so it
  // outlives the level that made it...
  REQUIRE(filter.verdicts(5).size() == 1);
  CHECK(filter.verdicts(5)[0].measure == 0.25f);
  filter.face_removed(10);  // its old waits are gone: nothing to wake, no crash
  CHECK_FALSE(filter.unchanged(5));
  // ... but not its face.
  filter.face_removed(5);
  CHECK(filter.verdicts(5).empty());
}

TEST_CASE("retry filter: verdicts pass from one stage's filter to the next", "[front][retry_filter]") {
  RetryFilter stage1;
  const std::vector<CandidateVerdict> verdicts{
      {7, Blocker::face(10), {-1, -1, -1}, 0, tetfront::front::FailedTest::edge_point, 0.25f},
      {-1, Blocker::node(3), {-1, -1, -1}, 1, tetfront::front::FailedTest::validity, 0.0f}};
  stage1.rejected(5, {0, 1, 2}, kSearch, {7}, {Blocker::face(10), Blocker::node(3)}, verdicts);
  RetryFilter::VerdictsByFace handed = stage1.take_verdicts();
  CHECK(stage1.verdicts(5).empty());  // handed over, not copied
  RetryFilter stage2;
  stage2.adopt_verdicts(std::move(handed));
  CHECK_FALSE(stage2.unchanged(5));  // the new stage tries every face again...
  REQUIRE(stage2.verdicts(5).size() == 2);  // ... knowing what failed its candidates
  CHECK(stage2.verdicts(5)[0].apex == 7);
  CHECK(stage2.verdicts(5)[1].apex == -1);
  CHECK(stage2.verdicts(5)[1].blocker.kind == Blocker::Kind::node);
  stage2.face_removed(5);
  CHECK(stage2.verdicts(5).empty());
}

TEST_CASE("retry filter: a level with the same candidates wakes only the faces it may help",
          "[front][retry_filter]") {
  RetryFilter filter;
  const std::vector<CandidateVerdict> loose{
      {7, Blocker::face(10), {-1, -1, -1}, 0, tetfront::front::FailedTest::edge_point, 0.25f}};
  const std::vector<CandidateVerdict> tight{
      {8, Blocker::face(11), {-1, -1, -1}, 0, tetfront::front::FailedTest::edge_point, 0.01f}};
  filter.rejected(5, {0, 1, 2}, kSearch, {7}, {Blocker::face(10)}, loose);
  filter.rejected(6, {3, 4, 5}, kSearch, {8}, {Blocker::face(11)}, tight);
  // The new level's Q3 bound is 0.2: face 5's candidate passes it now.
  std::vector<int> asked;
  filter.next_level([&](int face, const std::vector<CandidateVerdict>& verdicts) {
    asked.push_back(face);
    REQUIRE(verdicts.size() == 1);
    return verdicts[0].measure < 0.2f;
  });
  std::sort(asked.begin(), asked.end());
  CHECK(asked == std::vector<int>{5, 6});
  CHECK_FALSE(filter.unchanged(5));
  CHECK(filter.unchanged(6));
  // The one kept asleep still waits for its blocker...
  filter.face_removed(10);
  CHECK(filter.unchanged(6));
  filter.face_removed(11);
  CHECK_FALSE(filter.unchanged(6));
  // ... and a face woken before the level is not asked again.
  asked.clear();
  filter.next_level([&](int face, const std::vector<CandidateVerdict>&) {
    asked.push_back(face);
    return true;
  });
  CHECK(asked.empty());
}

TEST_CASE("retry filter: stale waiters are dropped, live ones still wake",
          "[front][retry_filter]") {
  RetryFilter filter;
  filter.rejected(0, {0, 1, 2}, kSearch, {7}, {Blocker::face(1000000)}, kNoVerdicts);
  std::vector<int> tried;
  for (int q = 100; q < 100 + RetryFilter::kMaxEdgeWaitNodes; ++q) tried.push_back(q);
  const int edge_waits = 3 * RetryFilter::kMaxEdgeWaitNodes;
  int face = 1;
  for (int round = 0; round < 5; ++round) {
    // 10,000 faces wait on their blocker and on 3 base edges per tried
    // node; the blocker wakes them, and their edge waits go stale.
    for (int i = 0; i < 10000; ++i)
      filter.rejected(face++, {0, 1, 2}, kSearch, tried, {Blocker::face(900000 + round)},
                      kNoVerdicts);
    filter.face_removed(900000 + round);
  }
  REQUIRE(5 * 10000 * edge_waits > (1 << 20));  // without the drop, more than the bound
  // A live wait that shares its event with stale ones of every round; the
  // drop is checked at each rejection.
  filter.rejected(face, {0, 1, 2}, kSearch, {100}, {}, kNoVerdicts);
  const int live = 4 + 3;  // face 0's blocker and base edges to node 7; `face`'s edges
  CHECK(filter.waiter_links() <= 2 * live + (1 << 20));
  CHECK(filter.waiter_links() >= live);
  filter.face_added({1, 100, 3});  // edge (1, 100): stale for the others, live for `face`
  CHECK_FALSE(filter.unchanged(face));
  for (int f = 1; f < face; ++f) REQUIRE_FALSE(filter.unchanged(f));
  CHECK(filter.unchanged(0));
  filter.face_added({0, 7, 9});
  CHECK_FALSE(filter.unchanged(0));
}

TEST_CASE("retry filter: a face that tried many nodes waits for any new face at its base",
          "[front][retry_filter]") {
  RetryFilter filter;
  std::vector<int> many, few;
  for (int q = 100; q <= 100 + RetryFilter::kMaxEdgeWaitNodes; ++q) many.push_back(q);
  few.assign(many.begin(), many.begin() + RetryFilter::kMaxEdgeWaitNodes);
  filter.rejected(5, {0, 1, 2}, kSearch, many, {}, kNoVerdicts);
  filter.rejected(6, {0, 1, 2}, kSearch, few, {}, kNoVerdicts);
  filter.face_added({3, 4, 100});  // no base vertex
  CHECK(filter.unchanged(5));
  CHECK(filter.unchanged(6));
  filter.face_added({2, 3, 4});  // base vertex 2, but no tried node
  CHECK_FALSE(filter.unchanged(5));
  CHECK(filter.unchanged(6));
  filter.face_added({2, 4, 101});  // edge (2, 101)
  CHECK_FALSE(filter.unchanged(6));
}

TEST_CASE("retry filter: a measure rounds up to a float", "[front][retry_filter]") {
  using tetfront::front::rounded_up;
  for (double value : {0.1, 1.0 / 3.0, 0.67 * 0.05, 1e-30, 0.5, 0.0}) {
    INFO(value);
    const float f = rounded_up(value);
    CHECK(double(f) >= value);
    // The smallest float that is: one step down is below the value.
    if (double(f) > value) CHECK(double(std::nextafter(f, -1.0f)) < value);
  }
  CHECK(rounded_up(0.5) == 0.5f);
}

TEST_CASE("retry filter: each woken face is logged once, by its event or a new level",
          "[front][retry_filter]") {
  RetryFilter filter;
  for (int face : {5, 6, 7})
    filter.rejected(face, {0, 1, 2}, kSearch, {}, {Blocker::face(10 + face)}, kNoVerdicts);
  CHECK(filter.woken().empty());
  filter.face_removed(15);
  CHECK(filter.woken() == std::vector<int>{5});
  filter.face_removed(15);  // its waits are gone: not logged again
  CHECK(filter.woken() == std::vector<int>{5});
  filter.clear_woken();
  // A level that keeps face 6 asleep wakes face 7 alone.
  filter.next_level([](int face, const std::vector<CandidateVerdict>&) { return face == 6; });
  CHECK(filter.woken() == std::vector<int>{7});
  filter.clear_woken();
  filter.clear();  // every face still asleep wakes
  CHECK(filter.woken() == std::vector<int>{6});
  CHECK_FALSE(filter.unchanged(6));
}

TEST_CASE("retry filter: with its spheres in a grid, the same nodes wake the same faces",
          "[front][retry_filter]") {
  // 400 faces with spheres of radius 0.3 to 1 along a line, some asleep on
  // a blocker that leaves; then new nodes at the corners of unit steps,
  // each waking what its box meets. One filter on an R-tree, one on a grid
  // of cells 1.5 wide (most spheres in one cell, the widest in several).
  RetryFilter trees, grids;
  grids.use_grid(CGAL::Bbox_3(0, 0, 0, 40, 2, 2), 1.5);
  for (RetryFilter* filter : {&trees, &grids})
    for (int face = 0; face < 400; ++face) {
      const SearchSphere sphere{tetfront::Point(0.1 * face, 1, 1), 0.3 + 0.7 * (face % 8) / 7.0,
                                0.4};
      filter->rejected(face, {0, 1, 2}, sphere, {}, {Blocker::face(1000 + face % 3)},
                       kNoVerdicts);
    }
  trees.face_removed(1000);
  grids.face_removed(1000);  // faces 0, 3, 6, ... wake
  const auto awake = [](const RetryFilter& filter) {
    std::vector<int> faces;
    for (int face = 0; face < 400; ++face)
      if (!filter.unchanged(face)) faces.push_back(face);
    return faces;
  };
  CHECK(awake(grids) == awake(trees));
  for (int step = 0; step < 40; step += 3) {
    const CGAL::Bbox_3 node(step, 0.5 * (step % 5), 1, step, 0.5 * (step % 5), 1);
    trees.node_added(node, kAnyNode);
    grids.node_added(node, kAnyNode);
    CHECK(awake(grids) == awake(trees));
  }
  CHECK(awake(trees).size() > 150u);  // the nodes woke faces
  CHECK(awake(trees).size() < 400u);  // and not all
}

TEST_CASE("retry filter: a NaN search sphere is not indexed and breaks no other wake",
          "[front][retry_filter]") {
  // A needle face whose ideal node rounded to NaN once put a NaN box into
  // the R-tree of spheres; the tree then failed to erase other spheres, and
  // a later new node met a face no longer waiting (a segmentation fault on
  // plate_4x4x0.2_two_layers of bench/hard_surfaces.py).
  const double nan = std::nan("");
  const SearchSphere broken{tetfront::Point(nan, nan, nan), nan, 0.4};
  CHECK_FALSE(broken.is_finite());
  CHECK(kSearch.is_finite());
  RetryFilter filter;
  for (int face = 0; face < 40; ++face)  // enough spheres for a tree of several nodes
    filter.rejected(face, {0, 1, 2}, face % 3 == 0 ? broken : kSearch, {}, {Blocker::face(100)},
                    kNoVerdicts);
  int asked = 0;
  const RetryFilter::CouldUse count_and_wake = [&](const std::array<int, 3>&,
                                                   const SearchSphere& sphere) {
    ++asked;
    CHECK(sphere.is_finite());
    return true;
  };
  filter.node_added(CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.5), count_and_wake);
  CHECK(asked == 26);  // the faces with finite spheres, each once
  for (int face = 0; face < 40; ++face) CHECK(filter.unchanged(face) == (face % 3 == 0));
  filter.clear_woken();
  // Their spheres left the index: a second node meets none of them.
  filter.node_added(CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.5), count_and_wake);
  CHECK(asked == 26);
  CHECK(filter.woken().empty());
  filter.face_removed(100);  // the NaN-sphere faces still wake on their blocker
  for (int face = 0; face < 40; ++face) CHECK_FALSE(filter.unchanged(face));
}
