// The progress line on stderr: stage, level, loop (or fallback round, or
// optimisation sweep), tets, front size, rate, and the restart after the
// first try. Shown only when enabled and stderr is a terminal; it never
// affects the mesh.
// It also polls the caller's stop request (Options::should_stop) and the
// run's time limit (Options::time_limit).
#pragma once
#include <chrono>
#include <functional>
#include <string>

namespace tetfront::stages {

class Progress {
 public:
  // `out_of_time` (may be empty) says whether the run's time limit passed;
  // it is asked with should_stop.
  Progress(bool enabled, std::function<bool()> should_stop,
           std::function<bool()> out_of_time = {});
  ~Progress();
  // A tet was made. It and rejected() ask should_stop every 256 calls, or
  // after a second since it was last asked.
  void update(int stage, int level, int loop, std::size_t tets, std::size_t front);
  // A convergence fallback round begins or goes on (a round of star and
  // Steiner fills on a large front can take minutes without a tet update).
  void fallback(int round, std::size_t tets, std::size_t front);
  // Optimisation sweep `sweep` (from 1) of at most `max_sweeps` begins.
  void optimizing(int sweep, int max_sweeps, std::size_t tets);
  // The restart by size perturbation now running (0: the first try); the
  // tet count starts again from the surface at each, and so does the rate's
  // clock (the whole run's seconds made a restart's rate look slow).
  void set_restart(int restart);
  // A base face was tried and rejected: a pass over a front that makes few
  // tets must still ask should_stop now and then (one face can take seconds:
  // a needle's search sphere may hold thousands of nodes).
  void rejected() { tick(); }

  // Asks should_stop and out_of_time now; true once either has returned true.
  bool poll();
  bool stopped() const { return cancelled_ || out_of_time_; }
  bool cancelled() const { return cancelled_; }      // by should_stop
  bool out_of_time() const { return out_of_time_; }  // by the time limit

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_, last_poll_;
  std::function<bool()> should_stop_, out_of_time_check_;
  bool cancelled_ = false, out_of_time_ = false;
  unsigned events_ = 0;  // tets made and base faces rejected
  int restart_ = 0;

  void tick();
  void show(const std::string& line);
};

// The texts of the line (without the terminal's erase codes), for update(),
// fallback() and optimizing(); the prefix "restart K: " after the first try.
std::string stage_line(int restart, int stage, int level, int loop, std::size_t tets,
                       std::size_t front, double tets_per_second);
std::string fallback_line(int restart, int round, std::size_t tets, std::size_t front);
std::string optimizing_line(int sweep, int max_sweeps, std::size_t tets);

}  // namespace tetfront::stages
