// FlatKeyMap against std::unordered_map under random inserts, finds and
// erases: the backward-shift deletion must keep every other key findable.
#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <random>
#include <unordered_map>

#include "front/flat_key_map.h"

using tetfront::front::FlatKeyMap;

TEST_CASE("flat key map: random inserts, finds and erases agree with unordered_map",
          "[front]") {
  std::mt19937_64 random(11);
  // Few distinct keys, many with tag bits as the retry filter's: long probe
  // runs, and erases inside them.
  std::uniform_int_distribution<std::uint64_t> id(0, 3000);
  std::uniform_int_distribution<int> op(0, 9);
  auto key_of = [&](std::uint64_t i) {
    return (i % 3 == 0) ? i : (i | (std::uint64_t(1) << 31) | (std::uint64_t(i % 2) << 63));
  };
  FlatKeyMap<int> map;
  std::unordered_map<std::uint64_t, int> reference;
  for (int step = 0; step < 200000; ++step) {
    const std::uint64_t key = key_of(id(random));
    const int o = op(random);
    if (o < 5) {
      const auto [value, inserted] = map.try_emplace(key, step);
      const auto [it, ref_inserted] = reference.try_emplace(key, step);
      REQUIRE(inserted == ref_inserted);
      REQUIRE(*value == it->second);
      if (!inserted) *value = it->second = step;  // a value set through the pointer holds
    } else if (o < 8) {
      map.erase(key);
      reference.erase(key);
    } else {
      const int* found = map.find(key);
      const auto it = reference.find(key);
      REQUIRE((found != nullptr) == (it != reference.end()));
      if (found) REQUIRE(*found == it->second);
    }
    REQUIRE(map.size() == reference.size());
  }
  std::map<std::uint64_t, int> listed;
  map.for_each([&](std::uint64_t key, int& value) { listed[key] = value; });
  CHECK(listed == std::map<std::uint64_t, int>(reference.begin(), reference.end()));
  for (const auto& [key, value] : reference) {
    REQUIRE(map.find(key) != nullptr);
    CHECK(*map.find(key) == value);
  }
  map.clear();
  CHECK(map.size() == 0);
  CHECK(map.find(key_of(3)) == nullptr);
}

TEST_CASE("flat key map: an empty map finds and erases nothing", "[front]") {
  FlatKeyMap<int> map;
  CHECK(map.find(42) == nullptr);
  map.erase(42);
  CHECK(map.size() == 0);
  CHECK(map.try_emplace(42, 7).second);
  CHECK_FALSE(map.try_emplace(42, 8).second);
  CHECK(*map.find(42) == 7);
}
