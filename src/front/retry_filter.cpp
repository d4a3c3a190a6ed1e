#include "front/retry_filter.h"

#include <algorithm>

namespace tetfront::front {

void RetryFilter::rejected(int face, const CGAL::Bbox_3& searched) {
  if (face >= int(waiting_.size())) {
    waiting_.resize(2 * face + 16, 0);
    searched_.resize(waiting_.size());
  }
  if (waiting_[face]) return;
  waiting_[face] = 1;
  searched_[face] = searched;
  index_.insert(face, searched);
}

void RetryFilter::front_changed(const CGAL::Bbox_3& changed) {
  hits_.clear();
  index_.query(changed, hits_);
  for (int face : hits_) {
    waiting_[face] = 0;
    index_.erase(face, searched_[face]);
  }
}

void RetryFilter::clear() {
  index_.clear();
  std::fill(waiting_.begin(), waiting_.end(), 0);
}

}  // namespace tetfront::front
