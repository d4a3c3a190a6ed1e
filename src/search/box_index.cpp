#include "search/box_index.h"

#include <iterator>

namespace tetfront::search {

void BoxIndex::query(const CGAL::Bbox_3& box, std::vector<int>& ids) const {
  scratch_.clear();
  tree_.query(boost::geometry::index::intersects(to_box(box)), std::back_inserter(scratch_));
  for (const Value& v : scratch_) ids.push_back(v.second);
}

}  // namespace tetfront::search
