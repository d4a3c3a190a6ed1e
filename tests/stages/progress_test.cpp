// Progress: when the caller's stop request is asked.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "stages/progress.h"

using tetfront::stages::Progress;

TEST_CASE("progress: a pass that only rejects faces still asks should_stop",
          "[stages][progress]") {
  int polls = 0;
  Progress progress(false, [&] { return ++polls >= 2; });
  for (int i = 0; i < 255; ++i) progress.rejected();
  CHECK(polls == 0);  // cheap: not asked per face
  progress.rejected();
  CHECK(polls == 1);
  CHECK_FALSE(progress.stopped());
  for (int i = 0; i < 256; ++i) progress.rejected();
  CHECK(polls == 2);
  CHECK(progress.stopped());
  for (int i = 0; i < 1024; ++i) progress.rejected();
  CHECK(polls == 2);  // asked no more once it said stop
}

TEST_CASE("progress: tets made ask should_stop every 256", "[stages][progress]") {
  int polls = 0;
  Progress progress(false, [&] { return ++polls < 0; });
  for (int i = 0; i < 1024; ++i) progress.update(1, 1, 1, std::size_t(i), 10);
  CHECK(polls == 4);
  CHECK_FALSE(progress.stopped());
}

TEST_CASE("progress: a slow rejection asks should_stop after a second", "[stages][progress]") {
  int polls = 0;
  Progress progress(false, [&] { return ++polls < 0; });
  progress.rejected();
  CHECK(polls == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  progress.rejected();  // one face that took over a second
  CHECK(polls == 1);
}

TEST_CASE("progress: the line names the stage, or the fallback round, and the restart",
          "[stages][progress]") {
  using tetfront::stages::fallback_line;
  using tetfront::stages::stage_line;
  CHECK(stage_line(0, 2, 4, 17, 419470, 33914, 2060.4) ==
        "stage 2 level 4 loop 17: 419470 tets, front 33914, 2060 tets/s");
  CHECK(fallback_line(0, 3, 464850, 14276) == "fallback round 3: 464850 tets, front 14276");
  // After a restart the tets count from the surface again: the line says so.
  CHECK(stage_line(1, 1, 2, 1, 5000, 900, 0) ==
        "restart 1: stage 1 level 2 loop 1: 5000 tets, front 900, 0 tets/s");
  CHECK(fallback_line(2, 1, 10, 4) == "restart 2: fallback round 1: 10 tets, front 4");
}

TEST_CASE("progress: the optimisation's line names its sweep", "[stages][progress]") {
  CHECK(tetfront::stages::optimizing_line(3, 10, 61292) ==
        "optimisation sweep 3 of at most 10: 61292 tets generated");
}
