// The R-tree indexes: closed boxes (a touch is a hit, exactly), erase by id
// and key, and the same answers from the box and the point index.
#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "search/box_index.h"
#include "sorted_query.h"

using tetfront::Point;
using tetfront::search::BoxIndex;
using tetfront::search::PointIndex;

TEST_CASE("point index: closed boxes, erase, many points", "[search]") {
  PointIndex index;
  // A 20 x 20 x 20 grid: enough points for several tree levels.
  int id = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) index.insert(id++, Point(i, j, k));
  REQUIRE(index.size() == 8000u);
  // The box [1, 2]^3 holds 8 grid points, those on its faces included.
  const CGAL::Bbox_3 box(1, 1, 1, 2, 2, 2);
  const std::vector<int> hits = sorted_query(index, box);
  CHECK(hits == std::vector<int>{421, 422, 441, 442, 821, 822, 841, 842});
  // Just off the face x = 2 by one ulp: that layer is out.
  const CGAL::Bbox_3 short_box(1, 1, 1, std::nextafter(2.0, 0.0), 2, 2);
  CHECK(sorted_query(index, short_box) == std::vector<int>{421, 422, 441, 442});
  index.erase(421, Point(1, 1, 1));
  CHECK(sorted_query(index, box).size() == 7u);
  index.clear();
  CHECK(sorted_query(index, box).empty());
}

TEST_CASE("box index: boxes that touch are hits", "[search]") {
  BoxIndex index;
  index.insert(0, CGAL::Bbox_3(0, 0, 0, 1, 1, 1));
  index.insert(1, CGAL::Bbox_3(2, 0, 0, 3, 1, 1));
  index.insert(2, CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.5));  // a point-sized box
  CHECK(sorted_query(index, CGAL::Bbox_3(1, 0, 0, 2, 1, 1)) == std::vector<int>{0, 1});
  CHECK(sorted_query(index, CGAL::Bbox_3(0.5, 0.5, 0.5, 0.6, 0.6, 0.6)) ==
        std::vector<int>{0, 2});
  CHECK(sorted_query(index, CGAL::Bbox_3(1.5, 0, 0, 1.9, 1, 1)).empty());
  index.erase(0, CGAL::Bbox_3(0, 0, 0, 1, 1, 1));
  CHECK(sorted_query(index, CGAL::Bbox_3(1, 0, 0, 2, 1, 1)) == std::vector<int>{1});
  CHECK(index.size() == 2u);
}

TEST_CASE("box index: the packed rebuilds under churn answer as a scan does", "[search]") {
  // 2,000 boxes up to 1 wide at random places in [0, 20]^3, then 6,000 moves
  // (an erase and an insert each): far past the rebuild threshold (size +
  // 1024 operations), so the tree is packed several times between queries.
  BoxIndex index;
  std::vector<CGAL::Bbox_3> boxes;
  unsigned state = 12345u;
  const auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24);
  };
  const auto random_box = [&] {
    const double x = 20 * next(), y = 20 * next(), z = 20 * next();
    return CGAL::Bbox_3(x, y, z, x + next(), y + next(), z + next());
  };
  for (int id = 0; id < 2000; ++id) {
    boxes.push_back(random_box());
    index.insert(id, boxes.back());
  }
  const auto scan = [&](const CGAL::Bbox_3& q) {
    std::vector<int> ids;
    for (int id = 0; id < int(boxes.size()); ++id)
      if (CGAL::do_overlap(boxes[id], q)) ids.push_back(id);
    return ids;
  };
  for (int round = 0; round < 6; ++round) {
    for (int k = 0; k < 1000; ++k) {
      const int id = int(next() * 2000) % 2000;
      index.erase(id, boxes[id]);
      boxes[id] = random_box();
      index.insert(id, boxes[id]);
    }
    for (int q = 0; q < 50; ++q) {
      const CGAL::Bbox_3 query = random_box();
      CHECK(sorted_query(index, query) == scan(query));
    }
  }
  CHECK(index.size() == 2000u);
  CHECK(index.repacks() >= 3u);
  // Touching is still a hit after the rebuilds.
  const CGAL::Bbox_3 corner(boxes[7].xmax(), boxes[7].ymax(), boxes[7].zmax(), 30, 30, 30);
  const std::vector<int> hits = sorted_query(index, corner);
  CHECK(std::find(hits.begin(), hits.end(), 7) != hits.end());
}

TEST_CASE("point index: inserts alone never rebuild; erases count", "[search]") {
  PointIndex index;
  const auto grid_point = [](int i) { return Point(i % 17, (i / 17) % 17, i / 289); };
  for (int i = 0; i < 5000; ++i) index.insert(i, grid_point(i));
  CHECK(index.repacks() == 0u);
  for (int i = 0; i < 5000; i += 2) index.erase(i, grid_point(i));
  // Packed after 512 erases (5,512 changes, 4,488 held + 1,024); the other
  // 1,988 stay below the packed tree's 4,488 + 1,024.
  CHECK(index.repacks() == 1u);
  std::vector<int> ids;
  index.query(CGAL::Bbox_3(0, 0, 0, 16, 16, 20), ids);
  CHECK(ids.size() == 2500u);
  for (int id : ids) CHECK(id % 2 == 1);
}
