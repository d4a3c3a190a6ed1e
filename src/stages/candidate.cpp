#include "stages/candidate.h"

namespace tetfront::stages {
namespace {

// True if (x, y, z) is a cyclic rotation of v.
bool same_cycle(const std::array<int, 3>& v, int x, int y, int z) {
  for (int r = 0; r < 3; ++r)
    if (v[r] == x && v[(r + 1) % 3] == y && v[(r + 2) % 3] == z) return true;
  return false;
}

}  // namespace

std::array<std::array<int, 3>, 3> side_faces(const Candidate& c) {
  const int a = c.base[0], b = c.base[1], cc = c.base[2], p = c.apex;
  return {{{b, cc, p}, {a, p, cc}, {a, b, p}}};
}

bool make_candidate(const front::Front& front, const std::array<int, 3>& base, int apex,
                    const Point& apex_point, Candidate& out, int& blocker) {
  out.base = base;
  out.apex = apex;
  out.apex_point = apex_point;
  out.closes = {-1, -1, -1};
  if (apex < 0) return true;
  const auto faces = side_faces(out);
  for (int i = 0; i < 3; ++i) {
    const auto& f = faces[i];
    const int id = front.find(f[0], f[1], f[2]);
    if (id < 0) continue;
    // It closes only on the reverse face, whose unmeshed side faces E.
    if (!same_cycle(front.face(id).v, f[0], f[2], f[1])) {
      blocker = id;
      return false;
    }
    out.closes[i] = id;
  }
  return true;
}

}  // namespace tetfront::stages
