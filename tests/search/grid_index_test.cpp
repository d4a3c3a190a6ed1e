// The grid indexes: the same ids as a scan of the keys, for boxes that
// touch, boxes wider than a cell, keys and queries outside the domain, and
// after erases; a grid too fine for kMaxCells gets wider cells. The compact
// box grid answers the same for boxes it keeps as float offsets and for
// those it cannot.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "search/grid_index.h"
#include "sorted_query.h"

using tetfront::Point;
using tetfront::search::BoxGrid;
using tetfront::search::CompactBoxGrid;
using tetfront::search::PointGrid;

namespace {

// A deterministic stream of doubles in [0, 1).
struct Random {
  unsigned state = 4242u;
  double operator()() {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24);
  }
};

bool contains(const CGAL::Bbox_3& box, const Point& p) {
  return box.xmin() <= p.x() && p.x() <= box.xmax() && box.ymin() <= p.y() &&
         p.y() <= box.ymax() && box.zmin() <= p.z() && p.z() <= box.zmax();
}

}  // namespace

TEST_CASE("box grid: touching boxes are hits, one answer per box", "[search]") {
  BoxGrid grid(CGAL::Bbox_3(0, 0, 0, 4, 4, 4), 1.0);
  grid.insert(0, CGAL::Bbox_3(0, 0, 0, 1, 1, 1));        // a cell wide: small
  grid.insert(1, CGAL::Bbox_3(2, 0, 0, 3, 1, 1));
  grid.insert(2, CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.5));  // a point-sized box
  grid.insert(3, CGAL::Bbox_3(0.2, 0.2, 0.2, 3.8, 3.8, 3.8));  // large: in 64 cells
  CHECK(grid.size() == 4u);
  CHECK(sorted_query(grid, CGAL::Bbox_3(1, 0, 0, 2, 1, 1)) == std::vector<int>{0, 1, 3});
  CHECK(sorted_query(grid, CGAL::Bbox_3(0.5, 0.5, 0.5, 0.6, 0.6, 0.6)) ==
        std::vector<int>{0, 2, 3});
  // One ulp off box 0's face x = 1 and off box 1's face x = 2.
  CHECK(sorted_query(grid, CGAL::Bbox_3(std::nextafter(1.0, 2.0), 0.3, 0.3,
                                        std::nextafter(2.0, 0.0), 0.4, 0.4)) ==
        std::vector<int>{3});
  // The large box answers once for a query over all its cells.
  CHECK(sorted_query(grid, CGAL::Bbox_3(-1, -1, -1, 5, 5, 5)) == std::vector<int>{0, 1, 2, 3});
  grid.erase(3, CGAL::Bbox_3(0.2, 0.2, 0.2, 3.8, 3.8, 3.8));
  grid.erase(0, CGAL::Bbox_3(0, 0, 0, 1, 1, 1));
  CHECK(grid.size() == 2u);
  CHECK(sorted_query(grid, CGAL::Bbox_3(-1, -1, -1, 5, 5, 5)) == std::vector<int>{1, 2});
}

TEST_CASE("box grid: random boxes, moves and queries answer as a scan does", "[search]") {
  // Boxes up to 1.5 cells wide (some small, some in several cells) in and
  // around the domain [0, 10]^3, with cells 1 wide; queries of all sizes.
  BoxGrid grid(CGAL::Bbox_3(0, 0, 0, 10, 10, 10), 1.0);
  Random next;
  const auto random_box = [&](double size) {
    const double x = 12 * next() - 1, y = 12 * next() - 1, z = 12 * next() - 1;
    return CGAL::Bbox_3(x, y, z, x + size * next(), y + size * next(), z + size * next());
  };
  std::vector<CGAL::Bbox_3> boxes;
  for (int id = 0; id < 1500; ++id) {
    boxes.push_back(random_box(1.5));
    grid.insert(id, boxes.back());
  }
  const auto scan = [&](const CGAL::Bbox_3& q) {
    std::vector<int> ids;
    for (int id = 0; id < int(boxes.size()); ++id)
      if (CGAL::do_overlap(boxes[id], q)) ids.push_back(id);
    return ids;
  };
  for (int round = 0; round < 4; ++round) {
    for (int k = 0; k < 500; ++k) {
      const int id = int(next() * 1500) % 1500;
      grid.erase(id, boxes[id]);
      boxes[id] = random_box(1.5);
      grid.insert(id, boxes[id]);
    }
    for (int q = 0; q < 100; ++q) {
      const CGAL::Bbox_3 query = random_box(q % 2 == 0 ? 0.5 : 4.0);
      CHECK(sorted_query(grid, query) == scan(query));
    }
  }
  CHECK(grid.size() == 1500u);
  // A query that touches box 7 at its high corner only.
  const CGAL::Bbox_3 corner(boxes[7].xmax(), boxes[7].ymax(), boxes[7].zmax(), 30, 30, 30);
  const std::vector<int> hits = sorted_query(grid, corner);
  CHECK(std::find(hits.begin(), hits.end(), 7) != hits.end());
  CHECK(hits == scan(corner));
}

namespace {

// A box whose doubles are the domain centre (5, 5, 5) plus floats, as the
// front makes its boxes (front/front.h).
CGAL::Bbox_3 centre_plus_floats(const CGAL::Bbox_3& b) {
  const auto at = [](double x) { return 5.0 + double(float(x - 5.0)); };
  return {at(b.xmin()), at(b.ymin()), at(b.zmin()), at(b.xmax()), at(b.ymax()), at(b.zmax())};
}

}  // namespace

TEST_CASE("compact box grid: float-offset boxes in the cells, exact answers", "[search]") {
  CompactBoxGrid grid(CGAL::Bbox_3(0, 0, 0, 10, 10, 10), 1.0);
  BoxGrid plain(CGAL::Bbox_3(0, 0, 0, 10, 10, 10), 1.0);
  Random next;
  std::vector<CGAL::Bbox_3> boxes;
  int offsets = 0;
  for (int id = 0; id < 2000; ++id) {
    const double x = 12 * next() - 1, y = 12 * next() - 1, z = 12 * next() - 1;
    CGAL::Bbox_3 b(x, y, z, x + 0.9 * next(), y + 0.9 * next(), z + 0.9 * next());
    // Even ids as the front's boxes; odd ones of any doubles (most have no
    // exact float offset: they go to the R-tree).
    if (id % 2 == 0) b = centre_plus_floats(b), ++offsets;
    boxes.push_back(b);
    grid.insert(id, b);
    plain.insert(id, b);
  }
  CHECK(grid.in_cells() >= std::size_t(offsets));
  CHECK(grid.in_cells() < grid.size());
  for (int q = 0; q < 300; ++q) {
    const double x = 12 * next() - 1, y = 12 * next() - 1, z = 12 * next() - 1,
                 s = (q % 2 == 0 ? 0.5 : 3.0) * next();
    const CGAL::Bbox_3 query(x, y, z, x + s, y + s, z + s);
    CHECK(sorted_query(grid, query) == sorted_query(plain, query));
  }
  // One double ulp beyond box 0's faces: a float comparison would hit it.
  const CGAL::Bbox_3& b = boxes[0];
  const double above = std::nextafter(b.xmax(), 20.0), below = std::nextafter(b.xmin(), -20.0);
  CHECK(sorted_query(grid, CGAL::Bbox_3(above, b.ymin(), b.zmin(), above, b.ymax(), b.zmax())) ==
        sorted_query(plain, CGAL::Bbox_3(above, b.ymin(), b.zmin(), above, b.ymax(), b.zmax())));
  const std::vector<int> off_low =
      sorted_query(grid, CGAL::Bbox_3(below - 1, b.ymin(), b.zmin(), below, b.ymax(), b.zmax()));
  CHECK(std::find(off_low.begin(), off_low.end(), 0) == off_low.end());
  const std::vector<int> touching = sorted_query(
      grid, CGAL::Bbox_3(b.xmax(), b.ymax(), b.zmax(), b.xmax() + 1, b.ymax() + 1, b.zmax() + 1));
  CHECK(std::find(touching.begin(), touching.end(), 0) != touching.end());
  // Queries that touch a box's face, or miss it by one double ulp, on each
  // axis and side: the float comparisons answer as the doubles do.
  for (int id = 0; id < 400; id += 2) {
    const CGAL::Bbox_3& k = boxes[id];
    for (int a = 0; a < 3; ++a)
      for (const double at : {k.max(a), std::nextafter(k.max(a), 20.0), k.min(a),
                              std::nextafter(k.min(a), -20.0)}) {
        double low[3] = {k.xmin(), k.ymin(), k.zmin()}, high[3] = {k.xmax(), k.ymax(), k.zmax()};
        low[a] = high[a] = at;
        const CGAL::Bbox_3 q(low[0], low[1], low[2], high[0], high[1], high[2]);
        CHECK(sorted_query(grid, q) == sorted_query(plain, q));
      }
  }
  // Erased from where they were kept, cells or tree.
  for (int id = 0; id < 2000; id += 3) grid.erase(id, boxes[id]), plain.erase(id, boxes[id]);
  CHECK(grid.size() == plain.size());
  CHECK(sorted_query(grid, CGAL::Bbox_3(-2, -2, -2, 12, 12, 12)) ==
        sorted_query(plain, CGAL::Bbox_3(-2, -2, -2, 12, 12, 12)));
}

TEST_CASE("point grid: closed boxes, points outside the domain, erase", "[search]") {
  PointGrid grid(CGAL::Bbox_3(0, 0, 0, 19, 19, 19), 1.5);
  std::vector<Point> points;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) points.emplace_back(i, j, k);
  points.emplace_back(-7, 3, 3);    // outside: kept in a border cell
  points.emplace_back(40, 40, 40);
  for (int id = 0; id < int(points.size()); ++id) grid.insert(id, points[id]);
  REQUIRE(grid.size() == 8002u);
  CHECK(sorted_query(grid, CGAL::Bbox_3(1, 1, 1, 2, 2, 2)) ==
        std::vector<int>{421, 422, 441, 442, 821, 822, 841, 842});
  CHECK(sorted_query(grid, CGAL::Bbox_3(1, 1, 1, std::nextafter(2.0, 0.0), 2, 2)) ==
        std::vector<int>{421, 422, 441, 442});
  CHECK(sorted_query(grid, CGAL::Bbox_3(-8, 2.5, 2.5, -6, 3.5, 3.5)) == std::vector<int>{8000});
  CHECK(sorted_query(grid, CGAL::Bbox_3(39, 39, 39, 41, 41, 41)) == std::vector<int>{8001});
  Random next;
  for (int q = 0; q < 200; ++q) {
    const double x = 24 * next() - 2, y = 24 * next() - 2, z = 24 * next() - 2, s = 4 * next();
    const CGAL::Bbox_3 query(x, y, z, x + s, y + s, z + s);
    std::vector<int> expected;
    for (int id = 0; id < int(points.size()); ++id)
      if (contains(query, points[id])) expected.push_back(id);
    CHECK(sorted_query(grid, query) == expected);
  }
  grid.erase(421, points[421]);
  CHECK(sorted_query(grid, CGAL::Bbox_3(1, 1, 1, 2, 2, 2)).size() == 7u);
  CHECK(grid.size() == 8001u);
}

TEST_CASE("compact box grid: far from the origin, tiny boxes, odd queries", "[search]") {
  // A domain 1e-6 wide at 1e7: the floats are far finer than the doubles'
  // steps there, so a query's offsets are found by bisection.
  const double c = 1e7, w = 1e-6;
  CompactBoxGrid grid(CGAL::Bbox_3(c, c, c, c + w, c + w, c + w), w / 8);
  BoxGrid plain(CGAL::Bbox_3(c, c, c, c + w, c + w, c + w), w / 8);
  const double centre = c + w / 2;
  Random next;
  for (int id = 0; id < 500; ++id) {
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = centre + double(float((next() - 0.5) * 1.2 * w));
      hi[a] = centre + double(float(lo[a] - centre + w / 16 * next()));
      if (hi[a] < lo[a]) std::swap(lo[a], hi[a]);
    }
    const CGAL::Bbox_3 b(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    grid.insert(id, b);
    plain.insert(id, b);
  }
  CHECK(grid.in_cells() == grid.size());
  for (int q = 0; q < 300; ++q) {
    const double x = c + (1.2 * next() - 0.1) * w, y = c + (1.2 * next() - 0.1) * w,
                 z = c + (1.2 * next() - 0.1) * w, s = w / 4 * next();
    const CGAL::Bbox_3 query(x, y, z, x + s, y + s, z + s);
    CHECK(sorted_query(grid, query) == sorted_query(plain, query));
  }
  // Infinite and NaN query bounds answer as the doubles do.
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (const CGAL::Bbox_3& q : {CGAL::Bbox_3(-inf, -inf, -inf, inf, inf, inf),
                                CGAL::Bbox_3(-inf, c, c, c + w / 2, c + w, inf),
                                CGAL::Bbox_3(inf, c, c, inf, c + w, c + w),
                                CGAL::Bbox_3(nan, c, c, nan, c + w / 2, c + w / 2),
                                CGAL::Bbox_3(-1e300, -1e300, -1e300, 1e300, 1e300, 1e300)})
    CHECK(sorted_query(grid, q) == sorted_query(plain, q));
}

TEST_CASE("point grid: a sweeping front, its cells filled and left, answers as a scan", "[search]") {
  // A slab of points moves through the domain as a front does: cells fill
  // up and are left empty behind it.
  PointGrid grid(CGAL::Bbox_3(0, 0, 0, 20, 20, 20), 1.0);
  Random next;
  std::vector<Point> points(3000);
  std::vector<bool> in(points.size(), false);
  for (int step = 0; step < 40; ++step) {
    const double z = 0.5 * step;
    for (int id = 0; id < int(points.size()); ++id) {
      if (in[id] && next() < 0.5) continue;  // half stay a step longer
      if (in[id]) grid.erase(id, points[id]);
      points[id] = Point(20 * next(), 20 * next(), z + 2 * next());
      grid.insert(id, points[id]);
      in[id] = true;
    }
    REQUIRE(grid.size() == points.size());
    for (int q = 0; q < 10; ++q) {
      const double x = 20 * next(), y = 20 * next(), s = 3 * next();
      const CGAL::Bbox_3 query(x, y, z - 1, x + s, y + s, z + 1 + s);
      std::vector<int> expected;
      for (int id = 0; id < int(points.size()); ++id)
        if (contains(query, points[id])) expected.push_back(id);
      CHECK(sorted_query(grid, query) == expected);
    }
  }
  grid.clear();
  CHECK(sorted_query(grid, CGAL::Bbox_3(0, 0, 0, 20, 20, 20)).empty());
  grid.insert(7, Point(1, 1, 1));
  CHECK(sorted_query(grid, CGAL::Bbox_3(0, 0, 0, 20, 20, 20)) == std::vector<int>{7});
}

TEST_CASE("grid: too many cells for the domain, so wider cells", "[search]") {
  // 1e-3 cells over [0, 1]^3 would be 1e9 cells.
  PointGrid grid(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 1e-3);
  const double side = grid.cell_side();
  CHECK(side > 1e-3);
  CHECK(std::pow(std::ceil(1.0 / side), 3) <= double(PointGrid::kMaxCells));
  grid.insert(0, Point(0.5, 0.5, 0.5));
  grid.insert(1, Point(0.5, 0.5, 0.5 + 1e-4));
  CHECK(sorted_query(grid, CGAL::Bbox_3(0.5, 0.5, 0.5, 0.5, 0.5, 0.50005)) ==
        std::vector<int>{0});
  // A cell size of 0 or NaN: one cell, still exact.
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    PointGrid one(CGAL::Bbox_3(0, 0, 0, 2, 2, 2), bad);
    CHECK(one.cell_side() == 2.0);
    one.insert(0, Point(1, 1, 1));
    CHECK(sorted_query(one, CGAL::Bbox_3(1, 1, 1, 1, 1, 1)) == std::vector<int>{0});
  }
  // A flat domain: one cell across its zero extent.
  BoxGrid flat(CGAL::Bbox_3(0, 0, 0, 4, 4, 0), 1.0);
  flat.insert(0, CGAL::Bbox_3(1, 1, -1, 2, 2, 1));
  CHECK(sorted_query(flat, CGAL::Bbox_3(1.5, 1.5, 0, 1.5, 1.5, 0)) == std::vector<int>{0});
}
