// The heaps H_Ω and H_Rej of paper §2.4: faces popped smallest key (area)
// first. Ties break on the face id, so the order is deterministic. Faces that
// left the front are skipped lazily by the caller.
//
// A pass fills one heap (H_Rej) and then drains it as the next pass's H_Ω,
// so what is pushed before popping begins is kept in a vector sorted once,
// at the first pop: the same order as a binary heap's, at a fraction of its
// cost. The few faces pushed while popping (a rejected face woken during a
// pass, ahead of the pass's position) go to a binary heap beside it, and a
// pop takes the smaller of the two fronts.
#pragma once
#include <algorithm>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace tetfront::front {

class FaceHeap {
 public:
  void push(double key, int face) {
    if (popping_) {
      late_.emplace(key, face);
    } else {
      sorted_.emplace_back(key, face);
    }
  }
  bool empty() const { return size() == 0; }
  std::size_t size() const { return sorted_.size() - next_ + late_.size(); }
  // The face of the smallest (key, face); the heap must not be empty.
  int pop() {
    if (!popping_) {
      std::sort(sorted_.begin(), sorted_.end());
      popping_ = true;
    }
    const bool from_late =
        next_ == sorted_.size() || (!late_.empty() && late_.top() < sorted_[next_]);
    if (from_late) {
      last_popped_ = late_.top();
      late_.pop();
    } else {
      last_popped_ = sorted_[next_++];
    }
    return last_popped_.second;
  }
  // Appends to `out` up to n of the faces next in the sorted part, in order
  // (what was pushed while popping is left out): the lookahead's guess at
  // what pops next.
  void peek_sorted(std::size_t n, std::vector<int>& out) const {
    for (std::size_t i = next_; i < sorted_.size() && n > 0; ++i, --n)
      out.push_back(sorted_[i].second);
  }
  // Whether (key, face) comes after the last entry popped (or nothing was
  // popped yet): pushed now, it is popped in this heap's order, as if it had
  // been pushed before popping began.
  bool ahead(double key, int face) const {
    return !popping_ || last_popped_ < Entry(key, face);
  }

 private:
  using Entry = std::pair<double, int>;
  std::vector<Entry> sorted_;  // pushed before the first pop; [0, next_) popped
  std::size_t next_ = 0;
  bool popping_ = false;  // from the first pop on
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> late_;
  Entry last_popped_{0.0, -1};  // read only once popping_
};

}  // namespace tetfront::front
