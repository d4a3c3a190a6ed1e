// A hash map from 64-bit keys to small values, in one flat array (open
// addressing, linear probing, deletion by backward shift): for the retry
// filter's waiter lists, whose keys come and go a million times a mesh. A
// std::unordered_map paid a heap node per key and a pointer chase per lookup
// (its insertions were 4% of the generation). Key ~0 is reserved. Iteration
// order is the table's, so callers must not let results depend on it.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

namespace tetfront::front {

template <class Value>
class FlatKeyMap {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

  // The value of `key`, inserted as `value` if absent; true if inserted.
  // Pointers into the map (from here or find) last until the next
  // try_emplace or erase, which may move entries.
  std::pair<Value*, bool> try_emplace(std::uint64_t key, const Value& value) {
    if (4 * (size_ + 1) > 3 * slots_.size()) grow();
    std::size_t i = home(key);
    while (slots_[i].key != kEmpty) {
      if (slots_[i].key == key) return {&slots_[i].value, false};
      i = (i + 1) & mask();
    }
    slots_[i] = {key, value};
    ++size_;
    return {&slots_[i].value, true};
  }

  Value* find(std::uint64_t key) {
    if (slots_.empty()) return nullptr;
    for (std::size_t i = home(key); slots_[i].key != kEmpty; i = (i + 1) & mask())
      if (slots_[i].key == key) return &slots_[i].value;
    return nullptr;
  }

  // Removes `key` if present.
  void erase(std::uint64_t key) {
    if (slots_.empty()) return;
    std::size_t i = home(key);
    while (slots_[i].key != key) {
      if (slots_[i].key == kEmpty) return;
      i = (i + 1) & mask();
    }
    // Backward shift: pull each later entry of the run back into the hole
    // unless its home lies cyclically in (hole, its slot].
    for (std::size_t j = (i + 1) & mask(); slots_[j].key != kEmpty; j = (j + 1) & mask()) {
      const std::size_t h = home(slots_[j].key);
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if (stays) continue;
      slots_[i] = slots_[j];
      i = j;
    }
    slots_[i].key = kEmpty;
    --size_;
  }

  // Calls f(key, value&) for every entry, in table order.
  template <class F>
  void for_each(F f) {
    for (Slot& s : slots_)
      if (s.key != kEmpty) f(s.key, s.value);
  }

  std::size_t size() const { return size_; }
  void clear() {
    slots_.clear();
    size_ = 0;
  }

 private:
  struct Slot {
    std::uint64_t key = kEmpty;
    Value value{};
  };

  std::size_t mask() const { return slots_.size() - 1; }
  // splitmix64's finaliser: the keys are ids with tag bits, far from uniform.
  std::size_t home(std::uint64_t key) const {
    key ^= key >> 30;
    key *= 0xbf58476d1ce4e5b9ULL;
    key ^= key >> 27;
    key *= 0x94d049bb133111ebULL;
    key ^= key >> 31;
    return std::size_t(key) & mask();
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    size_ = 0;
    for (const Slot& s : old)
      if (s.key != kEmpty) try_emplace(s.key, s.value);
  }

  std::vector<Slot> slots_;  // a power of two in size, at most 3/4 full
  std::size_t size_ = 0;
};

}  // namespace tetfront::front
