// A dynamic spatial index of boxes by id: a Boost.Geometry R-tree (quadratic
// split: cheap inserts) with O(log n) insert and erase. It holds the front
// faces, which change with every tet, so a static CGAL AABB tree does not
// fit, and the retry filter's searched boxes.
#pragma once
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "kernel.h"

namespace tetfront::search {

class BoxIndex {
 public:
  void insert(int id, const CGAL::Bbox_3& box) { tree_.insert({to_box(box), id}); }
  void erase(int id, const CGAL::Bbox_3& box) { tree_.remove(Value{to_box(box), id}); }
  std::size_t size() const { return tree_.size(); }

  void clear() { tree_.clear(); }

  // Appends the ids whose closed boxes meet `box` (exact: boxes of doubles).
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const;

 private:
  using BPoint = boost::geometry::model::point<double, 3, boost::geometry::cs::cartesian>;
  using BBox = boost::geometry::model::box<BPoint>;
  using Value = std::pair<BBox, int>;

  static BBox to_box(const CGAL::Bbox_3& b) {
    return BBox(BPoint(b.xmin(), b.ymin(), b.zmin()), BPoint(b.xmax(), b.ymax(), b.zmax()));
  }

  boost::geometry::index::rtree<Value, boost::geometry::index::quadratic<16>> tree_;
};

// The same for points: a point is half a box's size and meeting a box is
// three interval tests, not six.
class PointIndex {
 public:
  void insert(int id, const Point& p) { tree_.insert({to_point(p), id}); }
  void erase(int id, const Point& p) { tree_.remove(Value{to_point(p), id}); }
  std::size_t size() const { return tree_.size(); }
  void clear() { tree_.clear(); }

  // Appends the ids of the points in the closed box (exact).
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const;

 private:
  using BPoint = boost::geometry::model::point<double, 3, boost::geometry::cs::cartesian>;
  using BBox = boost::geometry::model::box<BPoint>;
  using Value = std::pair<BPoint, int>;

  static BPoint to_point(const Point& p) { return BPoint(p.x(), p.y(), p.z()); }

  boost::geometry::index::rtree<Value, boost::geometry::index::rstar<16>> tree_;
};

}  // namespace tetfront::search
