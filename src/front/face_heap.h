// The heaps H_Ω and H_Rej of paper §2.4: faces popped smallest key (area)
// first. Ties break on the face id, so the order is deterministic. Faces that
// left the front are skipped lazily by the caller.
//
// A pass fills one heap (H_Rej) and then drains it as the next pass's H_Ω,
// and most of what it holds are faces the retry filter skips, popped and
// pushed again every pass. So this is a vector sorted once when popping
// begins (a push after that sorts what is left again): the same order as a
// binary heap's, at a fraction of its cost.
#pragma once
#include <algorithm>
#include <utility>
#include <vector>

namespace tetfront::front {

class FaceHeap {
 public:
  void push(double key, int face) {
    if (next_ > 0) {  // popping had begun: keep what is left, then sort again
      entries_.erase(entries_.begin(), entries_.begin() + next_);
      next_ = 0;
    }
    entries_.emplace_back(key, face);
    sorted_ = false;
  }
  bool empty() const { return next_ == entries_.size(); }
  std::size_t size() const { return entries_.size() - next_; }
  // The face of the smallest (key, face); the heap must not be empty.
  int pop() {
    if (!sorted_) {
      std::sort(entries_.begin(), entries_.end());
      sorted_ = true;
    }
    return entries_[next_++].second;
  }

 private:
  using Entry = std::pair<double, int>;
  std::vector<Entry> entries_;
  std::size_t next_ = 0;  // entries_[0, next_) were popped
  bool sorted_ = true;
};

}  // namespace tetfront::front
