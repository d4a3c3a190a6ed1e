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
