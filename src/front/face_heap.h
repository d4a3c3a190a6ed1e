// The heaps H_Ω and H_Rej of paper §2.4: min-heaps of face ids keyed by area.
// Ties break on the face id, so the order is deterministic. Faces that left
// the front are skipped lazily by the caller.
#pragma once
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace tetfront::front {

class FaceHeap {
 public:
  void push(double key, int face) { heap_.emplace(key, face); }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  int pop() {
    const int face = heap_.top().second;
    heap_.pop();
    return face;
  }

 private:
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
};

}  // namespace tetfront::front
