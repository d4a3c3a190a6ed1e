// A second thread for batches of independent jobs: the generation's
// lookahead (stages/lookahead.h) and the optimisation's flip plans
// (optimize/optimize_mesh.cpp). A result that must not depend on timing
// needs jobs whose results do not depend on the thread.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include "parallel/lag_backoff.h"

namespace tetfront::parallel {

// A second thread that runs the jobs of a batch beside the caller. Batches
// come every few hundred microseconds, so both sides spin a while before
// they sleep or yield: a condition variable's wake-up took as long as a
// batch (the cube at h = 1/20 gained 9% with it, 19% with the spin).
class BatchHelper {
 public:
  BatchHelper() : thread_([this] { loop(); }) {}
  ~BatchHelper() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_.store(true);
    }
    wake_.notify_one();
    thread_.join();
  }
  BatchHelper(const BatchHelper&) = delete;
  BatchHelper& operator=(const BatchHelper&) = delete;
  // Runs job(i, thread) for every i < n, each once, on this thread (thread
  // 0) and the helper (1); returns when all are done, with whether this
  // thread waited for the helper longer than it worked (Lag::lagged), or
  // unknown when the helper had to be woken: then it lags by its wake-up,
  // whether it has a core or not. A job that throws stops the batch (the
  // jobs not begun are not run), and run rethrows it here once the helper
  // is done.
  Lag run(int n, const std::function<void(int, int)>& job) {
    const auto start = std::chrono::steady_clock::now();
    job_ = &job;
    n_ = n;
    next_.store(0);
    busy_.store(true);
    round_.fetch_add(1);  // publishes job_ and n_
    bool woken = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (sleeping_) wake_.notify_one(), woken = true;
    }
    work(0);
    const auto worked = std::chrono::steady_clock::now();
    for (int spin = 0; busy_.load(); ++spin) pause(spin);
    job_ = nullptr;
    // A search that threw (out of memory, say) throws here, on this thread,
    // once the helper is done with the batch.
    for (std::exception_ptr& error : errors_)
      if (error) std::rethrow_exception(std::exchange(error, nullptr));
    if (woken) return Lag::unknown;
    return lag_of(worked - start, std::chrono::steady_clock::now() - worked);
  }

 private:
  // Spins, yielding the core after the first few: another process (ctest
  // -j2, two meshes at once) or a machine with one core then gets it.
  static constexpr int kSpins = 20000;
  static void pause(int spin) {
    if (spin >= 64) std::this_thread::yield();
  }
  void work(int thread) {
    try {
      for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) (*job_)(i, thread);
    } catch (...) {
      errors_[thread] = std::current_exception();
      next_.store(n_);  // the other thread takes no more
    }
  }
  void loop() {
    long seen = 0;
    for (;;) {
      for (int spin = 0; spin < kSpins && round_.load() == seen && !quit_.load(); ++spin)
        pause(spin);
      if (round_.load() == seen) {
        std::unique_lock<std::mutex> lock(mutex_);
        sleeping_ = true;
        wake_.wait(lock, [&] { return quit_.load() || round_.load() != seen; });
        sleeping_ = false;
      }
      if (quit_.load()) return;
      seen = round_.load();
      work(1);
      busy_.store(false);  // publishes the searches
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  bool sleeping_ = false;  // under mutex_
  const std::function<void(int, int)>* job_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  std::atomic<bool> busy_{false}, quit_{false};
  std::atomic<long> round_{0};
  std::exception_ptr errors_[2];  // per thread, of the last batch
  std::thread thread_;
};

}  // namespace tetfront::parallel
