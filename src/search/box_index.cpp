#include "search/box_index.h"

#include <boost/iterator/function_output_iterator.hpp>

namespace tetfront::search {
namespace {

// Writes each hit's id straight into `ids`, with no copy of the values.
template <class Value>
auto ids_of(std::vector<int>& ids) {
  return boost::make_function_output_iterator([&ids](const Value& v) { ids.push_back(v.second); });
}

}  // namespace

void BoxIndex::query(const CGAL::Bbox_3& box, std::vector<int>& ids) const {
  tree_.query(boost::geometry::index::intersects(to_box(box)), ids_of<Value>(ids));
}

void PointIndex::query(const CGAL::Bbox_3& box, std::vector<int>& ids) const {
  const BBox b(BPoint(box.xmin(), box.ymin(), box.zmin()), BPoint(box.xmax(), box.ymax(), box.zmax()));
  tree_.query(boost::geometry::index::intersects(b), ids_of<Value>(ids));
}

}  // namespace tetfront::search
