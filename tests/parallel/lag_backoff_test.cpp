// LagBackoff: a pause only after the given run of lagged batches, each pause
// after lags twice the last up to 2^kMaxDoublings times the first, a batch
// that kept up resetting both, and a batch that cannot be judged changing
// nothing.
#include <catch2/catch.hpp>

#include "parallel/lag_backoff.h"

using tetfront::parallel::Lag;
using tetfront::parallel::LagBackoff;

TEST_CASE("LagBackoff: lags in a row double the pause, up to the cap", "[parallel][lag_backoff]") {
  LagBackoff backoff(16);
  CHECK(backoff.after_batch(Lag::none) == 0);
  for (int i = 0; i <= LagBackoff::kMaxDoublings; ++i)
    CHECK(backoff.after_batch(Lag::lagged) == 16 << i);
  CHECK(backoff.after_batch(Lag::lagged) == 16 << LagBackoff::kMaxDoublings);
  CHECK(backoff.after_batch(Lag::lagged) == 16 << LagBackoff::kMaxDoublings);
}

TEST_CASE("LagBackoff: a batch that kept up resets the pause", "[parallel][lag_backoff]") {
  LagBackoff backoff(4);
  CHECK(backoff.after_batch(Lag::lagged) == 4);
  CHECK(backoff.after_batch(Lag::lagged) == 8);
  CHECK(backoff.after_batch(Lag::none) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 4);
}

TEST_CASE("LagBackoff: a batch that cannot be judged changes nothing", "[parallel][lag_backoff]") {
  LagBackoff backoff(4);
  CHECK(backoff.after_batch(Lag::lagged) == 4);
  CHECK(backoff.after_batch(Lag::unknown) == 0);  // the helper was woken: no verdict
  CHECK(backoff.after_batch(Lag::lagged) == 8);   // not reset by it
  CHECK(backoff.after_batch(Lag::unknown) == 0);
  CHECK(backoff.after_batch(Lag::none) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 4);
}

TEST_CASE("LagBackoff: a pause waits for the given run of lags", "[parallel][lag_backoff]") {
  LagBackoff backoff(16, 3);
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 16);
  // A new run is needed for the next pause, which is then doubled.
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::unknown) == 0);  // does not break the run
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 32);
  // A batch that kept up breaks a run and resets the doubling.
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::none) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 0);
  CHECK(backoff.after_batch(Lag::lagged) == 16);
}
