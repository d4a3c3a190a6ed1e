// Counts the rounds in a row (passes, fills) that leave the front no smaller
// than its smallest size so far: rounds that only move the front around,
// after which a loop hands over to the next step.
#pragma once
#include <cstddef>

namespace tetfront::stages {

class StallCounter {
 public:
  explicit StallCounter(std::size_t front_size) : smallest_(front_size) {}

  // Records the front's size after a round; returns the rounds in a row
  // since the front was last at its smallest (0 when this one made it so).
  int after_round(std::size_t front_size) {
    if (front_size < smallest_) {
      smallest_ = front_size;
      rounds_ = 0;
    } else {
      ++rounds_;
    }
    return rounds_;
  }

 private:
  std::size_t smallest_;
  int rounds_ = 0;
};

}  // namespace tetfront::stages
