// FaceHeap pops as a binary min-heap of (key, face) does: smallest key
// first, ties by face id, also when faces are pushed after popping began;
// and it tells whether an entry pushed now comes after the last pop.
#include <catch2/catch.hpp>

#include <functional>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "front/face_heap.h"

using tetfront::front::FaceHeap;

namespace {

using Entry = std::pair<double, int>;
using Reference = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

// Pops `count` faces from both, checking that they agree.
void pop_both(FaceHeap& heap, Reference& reference, int count) {
  for (int i = 0; i < count; ++i) {
    REQUIRE_FALSE(heap.empty());
    CHECK(heap.pop() == reference.top().second);
    reference.pop();
    CHECK(heap.size() == reference.size());
  }
}

}  // namespace

TEST_CASE("face heap: smallest key first, ties by face id, as a binary heap", "[front]") {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> face(0, 500);
  std::uniform_int_distribution<int> key(0, 20);  // few keys: many ties, many zeros
  FaceHeap heap;
  Reference reference;
  for (int i = 0; i < 2000; ++i) {
    const double k = key(random) < 8 ? 0.0 : 0.01 * key(random);
    const int f = face(random);
    heap.push(k, f);
    reference.emplace(k, f);
  }
  SECTION("drained at once") { pop_both(heap, reference, 2000); }
  SECTION("pushed again after popping began") {
    pop_both(heap, reference, 700);
    for (int i = 0; i < 300; ++i) {
      const double k = 0.001 * key(random);  // some below what was popped
      const int f = face(random);
      heap.push(k, f);
      reference.emplace(k, f);
    }
    pop_both(heap, reference, 1600);
  }
  CHECK(heap.empty());
}

TEST_CASE("face heap: empty, and one face pushed twice", "[front]") {
  FaceHeap heap;
  CHECK(heap.empty());
  CHECK(heap.size() == 0);
  heap.push(0.5, 3);
  heap.push(0.0, 9);
  heap.push(0.5, 3);
  CHECK(heap.size() == 3);
  CHECK(heap.pop() == 9);
  CHECK(heap.pop() == 3);
  CHECK(heap.pop() == 3);
  CHECK(heap.empty());
}

TEST_CASE("face heap: an entry ahead of the last pop is popped in its place", "[front]") {
  FaceHeap heap;
  CHECK(heap.ahead(0.0, -5));  // nothing popped yet
  heap.push(0.0, 1);
  heap.push(0.0, 5);
  heap.push(0.3, 2);
  CHECK(heap.pop() == 1);
  CHECK(heap.ahead(0.0, 3));
  CHECK_FALSE(heap.ahead(0.0, 1));  // the entry just popped
  CHECK_FALSE(heap.ahead(0.0, 0));
  heap.push(0.0, 3);  // late: between the popped 1 and the waiting 5
  CHECK(heap.size() == 3);
  CHECK(heap.pop() == 3);
  CHECK(heap.pop() == 5);
  CHECK(heap.ahead(0.1, 9));
  CHECK(heap.pop() == 2);
  CHECK_FALSE(heap.ahead(0.0, 9));  // past the zero keys
  CHECK(heap.ahead(0.3, 4));
  CHECK(heap.empty());
}

TEST_CASE("FaceHeap::peek_sorted: the next faces in pop order, late pushes left out",
          "[front][face_heap]") {
  tetfront::front::FaceHeap heap;
  heap.push(3.0, 30);
  heap.push(1.0, 10);
  heap.push(2.0, 20);
  heap.push(2.0, 5);  // ties break on the id
  REQUIRE(heap.pop() == 10);
  std::vector<int> next;
  heap.peek_sorted(2, next);
  CHECK(next == std::vector<int>{5, 20});
  heap.push(0.5, 7);  // while popping: beside the sorted part, popped first
  next.clear();
  heap.peek_sorted(10, next);
  CHECK(next == std::vector<int>{5, 20, 30});
  CHECK(heap.pop() == 7);
  CHECK(heap.pop() == 5);
  next.clear();
  heap.peek_sorted(0, next);
  CHECK(next.empty());
}
