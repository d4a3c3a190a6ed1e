// The stall counter that stops Stage 2's last level and a round's Steiner
// fills: rounds in a row since the front was last at its smallest.
#include <catch2/catch.hpp>

#include "stages/parameters.h"
#include "stages/stall_counter.h"

using tetfront::stages::StallCounter;

TEST_CASE("stall counter: counts rounds since the front was smallest", "[stages][stall]") {
  StallCounter stall(100);
  CHECK(stall.after_round(100) == 1);  // no smaller than at the start
  CHECK(stall.after_round(120) == 2);  // larger
  CHECK(stall.after_round(99) == 0);   // a new smallest resets
  CHECK(stall.after_round(99) == 1);   // equal is no progress
  CHECK(stall.after_round(150) == 2);
  CHECK(stall.after_round(100) == 3);  // smaller than the last, not than the smallest
  CHECK(stall.after_round(0) == 0);
}

TEST_CASE("stall counter: the options' bound reaches Stage 2's parameters", "[stages][stall]") {
  tetfront::Options o;
  CHECK(o.last_level_stall_passes == 20);
  o.last_level_stall_passes = 7;
  CHECK(tetfront::stages::derive_parameters(o, 1.0).last_level_stall_passes == 7);
}
