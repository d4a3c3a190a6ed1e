// The progress line on stderr: stage, level, loop, tets, front size, rate.
// Shown only when enabled and stderr is a terminal; it never affects the mesh.
#pragma once
#include <chrono>

namespace tetfront::stages {

class Progress {
 public:
  explicit Progress(bool enabled);
  ~Progress();
  void update(int stage, int level, int loop, std::size_t tets, std::size_t front);

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace tetfront::stages
