// Sorting of mesh records keyed by vertex indices: a stable radix sort on
// their first (lowest) vertex, 11 bits a pass so that the scatter stays in
// cache, then a comparison sort of each run of one vertex, which is small (a
// vertex's star). The order is that of std::sort with the record's
// operator<, whose first key must be bucket(record), in [0, bucket_count).
#pragma once
#include <algorithm>
#include <array>
#include <vector>

namespace tetfront::check {

template <class Record, class Bucket>
std::vector<Record> bucket_sorted(std::vector<Record> records, std::size_t bucket_count,
                                  Bucket bucket) {
  if (records.empty()) return records;
  constexpr int kBits = 11;
  constexpr std::size_t kDigits = std::size_t(1) << kBits;
  std::vector<Record> scratch(records.size());
  for (int shift = 0; (bucket_count - 1) >> shift > 0; shift += kBits) {
    std::array<std::size_t, kDigits + 1> start{};
    for (const Record& r : records) ++start[((bucket(r) >> shift) & (kDigits - 1)) + 1];
    for (std::size_t d = 0; d < kDigits; ++d) start[d + 1] += start[d];
    for (const Record& r : records) scratch[start[(bucket(r) >> shift) & (kDigits - 1)]++] = r;
    records.swap(scratch);
  }
  for (std::size_t b = 0, e = 0; b < records.size(); b = e) {
    for (e = b + 1; e < records.size() && bucket(records[e]) == bucket(records[b]); ++e) {
    }
    std::sort(records.begin() + b, records.begin() + e);
  }
  return records;
}

}  // namespace tetfront::check
