#include "front/retry_filter.h"

#include <iterator>

namespace tetfront::front {

RetryFilter::BBox RetryFilter::to_box(const CGAL::Bbox_3& b) {
  return BBox(BPoint(b.xmin(), b.ymin(), b.zmin()), BPoint(b.xmax(), b.ymax(), b.zmax()));
}

void RetryFilter::rejected(int face, const CGAL::Bbox_3& searched) {
  if (face >= int(waiting_.size())) waiting_.resize(2 * face + 16, 0);
  if (waiting_[face]) return;
  waiting_[face] = 1;
  tree_.insert({to_box(searched), face});
}

void RetryFilter::front_changed(const CGAL::Bbox_3& changed) {
  hits_.clear();
  tree_.query(boost::geometry::index::intersects(to_box(changed)), std::back_inserter(hits_));
  for (const Value& v : hits_) {
    waiting_[v.second] = 0;
    tree_.remove(v);
  }
}

void RetryFilter::clear() {
  tree_.clear();
  std::fill(waiting_.begin(), waiting_.end(), 0);
}

}  // namespace tetfront::front
