#include "stages/retreat.h"

#include <algorithm>
#include <unordered_map>

namespace tetfront::stages {
namespace {

struct KeyHash {
  std::size_t operator()(const std::array<int, 3>& t) const {
    std::uint64_t h = std::uint32_t(t[0]);
    h = h * 0x9E3779B97F4A7C15ull ^ std::uint32_t(t[1]);
    h = h * 0x9E3779B97F4A7C15ull ^ std::uint32_t(t[2]);
    return std::size_t(h ^ (h >> 29));
  }
};

std::array<int, 3> sorted_key(int a, int b, int c) {
  std::array<int, 3> k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

}  // namespace

int retreat_from_front(BuildState& s) {
  // The front faces, keyed by vertex set; a tet with such a face lies behind it.
  std::unordered_map<std::array<int, 3>, int, KeyHash> front_keys;
  for (int f : s.front.alive_faces()) {
    const auto& v = s.front.face(f).v;
    front_keys.emplace(sorted_key(v[0], v[1], v[2]), f);
  }
  std::vector<int> doomed;
  for (int t = 0; t < int(s.tets.size()); ++t) {
    if (!s.tet_alive[t]) continue;
    const Tet& v = s.tets[t];
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> face;
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != skip) face[j++] = v[i];
      if (front_keys.count(sorted_key(face[0], face[1], face[2]))) {
        doomed.push_back(t);
        break;
      }
    }
  }
  for (int t : doomed) s.remove_tet(t);
  return int(doomed.size());
}

}  // namespace tetfront::stages
