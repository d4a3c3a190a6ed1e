#include "search/box_index.h"

#include <boost/iterator/function_output_iterator.hpp>

namespace tetfront::search {

template <class Key, class Indexable, class Split, Indexable (*indexable)(const Key&)>
void IdIndex<Key, Indexable, Split, indexable>::query(const CGAL::Bbox_3& box,
                                                      std::vector<int>& ids) const {
  // Each hit's id goes straight into `ids`, with no copy of the values.
  tree_.query(boost::geometry::index::intersects(to_bbox(box)),
              boost::make_function_output_iterator([&ids](const Value& v) {
                ids.push_back(v.second);
              }));
}

template <class Key, class Indexable, class Split, Indexable (*indexable)(const Key&)>
void IdIndex<Key, Indexable, Split, indexable>::repack() {
  std::vector<Value> values(tree_.begin(), tree_.end());
  tree_.clear();  // before the packed tree is built: the two never coexist
  tree_ = Tree(values.begin(), values.end());
  changes_ = 0;
  ++repacks_;
}

template class IdIndex<CGAL::Bbox_3, BBox, boost::geometry::index::quadratic<16>, to_bbox>;
template class IdIndex<Point, BPoint, boost::geometry::index::rstar<16>, to_bpoint>;
template class IdIndex<CGAL::Bbox_3, BBox, boost::geometry::index::linear<16>, to_bbox>;

}  // namespace tetfront::search
