// The progress line on stderr: stage, level, loop, tets, front size, rate.
// Shown only when enabled and stderr is a terminal; it never affects the mesh.
// It also polls the caller's stop request (Options::should_stop).
#pragma once
#include <chrono>
#include <functional>

namespace tetfront::stages {

class Progress {
 public:
  Progress(bool enabled, std::function<bool()> should_stop);
  ~Progress();
  // A tet was made. It and rejected() ask should_stop every 256 calls, or
  // after a second since it was last asked.
  void update(int stage, int level, int loop, std::size_t tets, std::size_t front);
  // A base face was tried and rejected: a pass over a front that makes few
  // tets must still ask should_stop now and then (one face can take seconds:
  // a needle's search sphere may hold thousands of nodes).
  void rejected() { tick(); }

  // Asks should_stop now; true once it has returned true.
  bool poll();
  bool stopped() const { return stopped_; }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_, last_poll_;
  std::function<bool()> should_stop_;
  bool stopped_ = false;
  unsigned events_ = 0;  // tets made and base faces rejected

  void tick();
};

}  // namespace tetfront::stages
