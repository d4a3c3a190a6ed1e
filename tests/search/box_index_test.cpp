// The R-tree indexes: closed boxes (a touch is a hit, exactly), erase by id
// and key, and the same answers from the box and the point index.
#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "search/box_index.h"

using tetfront::Point;
using tetfront::search::BoxIndex;
using tetfront::search::PointIndex;

namespace {

template <class Index>
std::vector<int> sorted_query(const Index& index, const CGAL::Bbox_3& box) {
  std::vector<int> ids;
  index.query(box, ids);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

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
