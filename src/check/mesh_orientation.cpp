// Orientation checks of a tet mesh: zero volume, the convention, duplicates.
#include <algorithm>

#include "check/bucket_sort.h"
#include "check/mesh_checks.h"

namespace tetfront::check {
namespace {

std::string tet_text(const MeshState& s, int t) {
  const Tet& v = s.mesh.tets[t];
  std::string text = "tet " + std::to_string(t) + " (vertices " +
                     index_list({v[0], v[1], v[2], v[3]}) + ") at";
  for (const int i : v) text += " " + coordinates(s.mesh.points[i]);
  return text;
}

bool geometric(const MeshState& s, int t) {
  if (!s.indices_ok[t]) return false;
  const Tet& v = s.mesh.tets[t];
  return std::all_of(v.begin(), v.end(), [&](int i) { return s.finite[i] != 0; });
}

void orient_all(MeshState& s, DefectLog& log) {
  const int degenerate = log.open("degenerate_tets", "degenerate tets (zero volume)");
  s.sign.assign(s.mesh.tets.size(), 0);
  for (int t = 0; t < static_cast<int>(s.mesh.tets.size()); ++t) {
    if (!geometric(s, t)) continue;
    const auto c = s.canonical_tet(t);
    s.sign[t] = static_cast<signed char>(
        CGAL::orientation(s.points[c[0]], s.points[c[1]], s.points[c[2]], s.points[c[3]]));
    if (s.sign[t] != 0) continue;
    log.note(degenerate, {t}, [&] { return tet_text(s, t); });
    log.mark_tet(t);
  }
}

// The convention is the sign of the majority (positive on a tie); the
// others are inverted.
void check_convention(MeshState& s, DefectLog& log) {
  const long long positive = std::count(s.sign.begin(), s.sign.end(), 1);
  const long long negative = std::count(s.sign.begin(), s.sign.end(), -1);
  s.convention = positive >= negative ? 1 : -1;
  log.figure("orientation_convention",
             std::string(s.convention > 0 ? "positive" : "negative") + " (" +
                 std::to_string(positive) + " positive, " + std::to_string(negative) +
                 " negative tets)",
             s.convention);
  const int inverted = log.open("inverted_tets", "inverted tets (against the mesh's orientation)");
  for (int t = 0; t < static_cast<int>(s.sign.size()); ++t) {
    if (s.sign[t] != -s.convention) continue;
    log.note(inverted, {t}, [&] { return tet_text(s, t); });
    log.mark_tet(t);
  }
}

// Same vertex set as an earlier tet; the first of each set stays live.
void check_duplicates(MeshState& s, DefectLog& log) {
  const int duplicate = log.open("duplicate_tets", "duplicate tets (same vertices as an earlier tet)");
  struct Key {
    std::array<int, 4> v;
    int tet;
    bool operator<(const Key& o) const { return v != o.v ? v < o.v : tet < o.tet; }
  };
  std::vector<Key> keys;
  keys.reserve(s.mesh.tets.size());
  for (int t = 0; t < static_cast<int>(s.mesh.tets.size()); ++t) {
    if (s.sign[t] == 0) continue;
    std::array<int, 4> v = s.canonical_tet(t);
    std::sort(v.begin(), v.end());
    keys.push_back({v, t});
  }
  keys = bucket_sorted(std::move(keys), s.mesh.points.size(), [](const Key& k) { return k.v[0]; });
  std::vector<std::pair<int, int>> duplicates;  // (tet, the earlier one)
  for (std::size_t b = 0, e = 0; b < keys.size(); b = e) {
    s.live.push_back(keys[b].tet);
    for (e = b + 1; e < keys.size() && keys[e].v == keys[b].v; ++e)
      duplicates.emplace_back(keys[e].tet, keys[b].tet);
  }
  std::sort(s.live.begin(), s.live.end());
  std::sort(duplicates.begin(), duplicates.end());
  for (const auto& [t, first] : duplicates) {
    log.note(duplicate, {first, t}, [&, t = t, first = first] {
      return "tet " + std::to_string(t) + " repeats tet " + std::to_string(first) + ": " +
             tet_text(s, t);
    });
    log.mark_tet(t);
  }
}

}  // namespace

void check_orientation(MeshState& state, DefectLog& log) {
  orient_all(state, log);
  check_convention(state, log);
  check_duplicates(state, log);
}

}  // namespace tetfront::check
