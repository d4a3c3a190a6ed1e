// Dynamic spatial indexes by id: Boost.Geometry R-trees with O(log n) insert
// and erase. BoxIndex holds the front faces, which change with every tet, so
// a static CGAL AABB tree does not fit (quadratic split: cheap inserts;
// linear and R* both cost more, measured). PointIndex holds the front nodes,
// which change far less often than they are queried (R*: better queries; a
// point is half a box's size, and meeting a box is three interval tests).
//
// A tree that has seen as many inserts and erases as it holds values is
// rebuilt by packing (Boost's bulk load): the front's faces come and go a
// million times at h = 1/40, and the nodes that incremental splits and
// erases leave overlap more and more, so each query visits more of them. At
// O(log n) per operation, amortised, the rebuilds made the generation of
// the cube 15% faster at h = 1/40 and 9% at 1/20 (1% at 1/10). A query
// answers the same ids, possibly in another order.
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
  void insert(int id, const Key& key) {
    tree_.insert({indexable(key), id});
    count_change();
  }
  void erase(int id, const Key& key) {
    tree_.remove(Value{indexable(key), id});
    count_change();
  }
  std::size_t size() const { return tree_.size(); }
  // How many times the tree was rebuilt by packing (see above).
  std::size_t repacks() const { return repacks_; }
  void clear() {
    tree_.clear();
    changes_ = 0;
  }

  // Appends the ids whose closed keys meet `box` (exact: doubles throughout).
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const;

 private:
  using Value = std::pair<Indexable, int>;
  using Tree = boost::geometry::index::rtree<Value, Split>;
  // Small trees are not worth rebuilding: kMinChanges operations at least.
  static constexpr std::size_t kMinChanges = 1024;

  void count_change() {
    if (++changes_ >= tree_.size() + kMinChanges) repack();
  }
  void repack();

  Tree tree_;
  std::size_t changes_ = 0;  // inserts and erases since the last packing
  std::size_t repacks_ = 0;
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
