// closed_boxes_meet: the answer of CGAL::do_overlap (and of a per-axis test
// for a point) on touching, nested, apart, degenerate and NaN keys, since the
// grid scans and the fetched-face filter rely on it being the same.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "search/closed_boxes_meet.h"

using tetfront::Point;
using tetfront::search::closed_boxes_meet;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The axis-by-axis test of a closed point against a closed box.
bool point_in_box(const Point& p, const CGAL::Bbox_3& b) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < b.min(a) || b.max(a) < p[a]) return false;
  return true;
}

// Boxes on a small lattice, so that many pairs touch on a face, an edge or
// a corner, plus flat and point-like ones.
std::vector<CGAL::Bbox_3> lattice_boxes() {
  std::vector<CGAL::Bbox_3> boxes;
  const std::array<double, 4> at{0.0, 1.0, 2.0, 3.0};
  for (double x : at)
    for (double y : at)
      for (double z : at)
        for (double w : {0.0, 1.0, 2.0}) boxes.emplace_back(x, y, z, x + w, y + 1, z + w);
  return boxes;
}

}  // namespace

TEST_CASE("closed boxes meet: as CGAL::do_overlap on touching and apart boxes", "[search]") {
  const std::vector<CGAL::Bbox_3> boxes = lattice_boxes();
  int hits = 0, misses = 0;
  for (const CGAL::Bbox_3& a : boxes)
    for (const CGAL::Bbox_3& b : boxes) {
      const bool expected = CGAL::do_overlap(a, b);
      REQUIRE(closed_boxes_meet(a, b) == expected);
      (expected ? hits : misses)++;
    }
  // Both answers occur often, touching pairs among the hits.
  CHECK(hits > 1000);
  CHECK(misses > 1000);
  CHECK(closed_boxes_meet(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), CGAL::Bbox_3(1, 1, 1, 2, 2, 2)));
  const double above = std::nextafter(1.0, 2.0);
  CHECK_FALSE(
      closed_boxes_meet(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), CGAL::Bbox_3(1, 1, above, 2, 2, 2)));
}

TEST_CASE("closed boxes meet: a point on the box's faces, corners and just outside", "[search]") {
  const CGAL::Bbox_3 box(0, 0, 0, 1, 2, 3);
  const double below = std::nextafter(0.0, -1.0);
  for (const Point& p : {Point(0, 0, 0), Point(1, 2, 3), Point(0.5, 2, 1), Point(1, 1, 0),
                         Point(below, 1, 1), Point(0.5, std::nextafter(2.0, 3.0), 1),
                         Point(0.5, 1, 3.5), Point(-1, -1, -1)}) {
    INFO(p);
    CHECK(closed_boxes_meet(p, box) == point_in_box(p, box));
    CHECK(closed_boxes_meet(p, box) == CGAL::do_overlap(p.bbox(), box));
  }
  CHECK(closed_boxes_meet(Point(0, 0, 0), box));
  CHECK_FALSE(closed_boxes_meet(Point(below, 1, 1), box));
}

TEST_CASE("closed boxes meet: NaN answers as the axis-by-axis tests do", "[search]") {
  // A comparison with NaN is false, so no axis rejects: both tests say "meets".
  const CGAL::Bbox_3 box(0, 0, 0, 1, 1, 1);
  const CGAL::Bbox_3 nan_box(kNaN, 0, 0, kNaN, 1, 1);
  CHECK(closed_boxes_meet(nan_box, box) == CGAL::do_overlap(nan_box, box));
  CHECK(closed_boxes_meet(Point(kNaN, 0.5, 0.5), box) == point_in_box(Point(kNaN, 0.5, 0.5), box));
  // A NaN on one axis does not hide a miss on another.
  const CGAL::Bbox_3 far(kNaN, 5, 0, kNaN, 6, 1);
  CHECK_FALSE(closed_boxes_meet(far, box));
  CHECK(closed_boxes_meet(far, box) == CGAL::do_overlap(far, box));
}
