// Dynamic spatial indexes by id: Boost.Geometry R-trees with O(log n) insert
// and erase. BoxIndex holds the front faces, which change with every tet, so
// a static CGAL AABB tree does not fit (quadratic split: cheap inserts;
// linear and R* both cost more, measured). PointIndex holds the front nodes,
// which change far less often than they are queried (R*: better queries; a
// point is half a box's size, and meeting a box is three interval tests).
#pragma once
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "kernel.h"

namespace tetfront::search {

using BPoint = boost::geometry::model::point<double, 3, boost::geometry::cs::cartesian>;
using BBox = boost::geometry::model::box<BPoint>;

inline BBox to_bbox(const CGAL::Bbox_3& b) {
  return BBox(BPoint(b.xmin(), b.ymin(), b.zmin()), BPoint(b.xmax(), b.ymax(), b.zmax()));
}
inline BPoint to_bpoint(const Point& p) { return BPoint(p.x(), p.y(), p.z()); }

// Ids by their Key (a box or a point), indexed as `Indexable`.
template <class Key, class Indexable, class Split, Indexable (*indexable)(const Key&)>
class IdIndex {
 public:
  void insert(int id, const Key& key) { tree_.insert({indexable(key), id}); }
  void erase(int id, const Key& key) { tree_.remove(Value{indexable(key), id}); }
  std::size_t size() const { return tree_.size(); }
  void clear() { tree_.clear(); }

  // Appends the ids whose closed keys meet `box` (exact: doubles throughout).
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const;

 private:
  using Value = std::pair<Indexable, int>;
  boost::geometry::index::rtree<Value, Split> tree_;
};

using BoxIndex =
    IdIndex<CGAL::Bbox_3, BBox, boost::geometry::index::quadratic<16>, to_bbox>;
using PointIndex = IdIndex<Point, BPoint, boost::geometry::index::rstar<16>, to_bpoint>;
// Boxes inserted and erased far more often than queried (the retry
// filter's search spheres: twenty of each per query): linear split, the
// cheapest insert.
using LinearBoxIndex =
    IdIndex<CGAL::Bbox_3, BBox, boost::geometry::index::linear<16>, to_bbox>;

}  // namespace tetfront::search
