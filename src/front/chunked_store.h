// A growing array in fixed chunks: ids stay valid and growth never copies,
// so there is no moment when an old and a new block are both alive (with a
// vector's doubling, that moment was the mesher's memory peak).
#pragma once
#include <memory>
#include <vector>

namespace tetfront::front {

template <class T, int kShift>
class ChunkedStore {
 public:
  int size() const { return size_; }
  T& operator[](int id) { return chunks_[id >> kShift][id & kMask]; }
  const T& operator[](int id) const { return chunks_[id >> kShift][id & kMask]; }
  void push_back(const T& value) {
    if ((size_ & kMask) == 0 && (size_ >> kShift) == int(chunks_.size()))
      chunks_.emplace_back(new T[kChunk]);
    (*this)[size_++] = value;
  }
  // Empties the store but keeps its chunks for reuse.
  void clear() { size_ = 0; }

 private:
  static constexpr int kChunk = 1 << kShift, kMask = kChunk - 1;
  std::vector<std::unique_ptr<T[]>> chunks_;
  int size_ = 0;
};

}  // namespace tetfront::front
