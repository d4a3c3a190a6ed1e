// When to work on one thread only, after a batch on two lagged: see
// LagBackoff. Used by the lookahead and both halves of the optimisation.
#pragma once
#include <algorithm>

namespace tetfront::parallel {

// How a batch on two threads went for the caller: the helper kept up, kept
// it waiting longer than it worked, or cannot be judged (it was asleep).
enum class Lag { none, lagged, unknown };

// The verdict on a batch whose helper was awake: lagged when the caller
// waited for it longer than the caller worked.
template <class Duration>
Lag lag_of(Duration worked, Duration waited) {
  return waited > worked ? Lag::lagged : Lag::none;
}

// How much work to do on one thread after batches on two lagged (the
// helper kept the caller waiting longer than the caller worked). A helper
// that lags batch after batch has no core of its own for long (ctest -j2,
// a second mesh, any other busy process), and every batch tried then costs
// a wait on the scheduler: each pause after lags doubles the next, up to
// 2^kMaxDoublings times the first, and a batch that does not lag resets it.
// (The cube at h = 1/30 beside one busy process: 21.7 s before this, when
// the lookahead's pause was fixed and the optimisation had none, 17.9-18.1 s
// with it, 15.8 s on one thread; alone on the machine, the same as before.)
class LagBackoff {
 public:
  static constexpr int kMaxDoublings = 6;
  // A pause of `first_pause` after `lags_to_pause` lagged batches in a row.
  // (The flip sweeps' short batches lag now and then on an idle machine,
  // when the helper's last plan is a long one: they wait for 3, which kept
  // the cube at h = 1/30's optimisation at 2.7-2.9 s, against 3.0-3.6 s.)
  explicit LagBackoff(int first_pause, int lags_to_pause = 1)
      : first_pause_(first_pause), lags_to_pause_(lags_to_pause) {}
  // The pause after a batch, in the caller's units of work: 0 unless it
  // ends a run of lags. A batch that cannot be judged changes nothing.
  int after_batch(Lag lag) {
    if (lag == Lag::unknown) return 0;
    if (lag == Lag::none) {
      lags_ = doublings_ = 0;
      return 0;
    }
    if (++lags_ < lags_to_pause_) return 0;
    lags_ = 0;
    return first_pause_ << std::min(doublings_++, kMaxDoublings);
  }

 private:
  int first_pause_, lags_to_pause_;
  int lags_ = 0;       // lagged batches in a row, since the last pause
  int doublings_ = 0;  // pauses since the last batch that did not lag
};

}  // namespace tetfront::parallel
