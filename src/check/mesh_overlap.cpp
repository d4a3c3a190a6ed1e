// Contact checks of a tet mesh: any two live tets whose bounding boxes meet
// are tested exactly (predicates/tet_pair.h), which finds overlaps even where
// every face is matched.
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

#include "check/mesh_checks.h"
#include "predicates/tet_pair.h"

namespace tetfront::check {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
using predicates::IndexedTet;
using predicates::TetContact;

// The box of a live tet: the exact min and max of its coordinates.
Box tet_box(const MeshState& s, int t) {
  double lo[3], hi[3];
  const Point3& p0 = s.mesh.points[s.mesh.tets[t][0]];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = p0[k];
  for (const int v : s.mesh.tets[t])
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], s.mesh.points[v][k]);
      hi[k] = std::max(hi[k], s.mesh.points[v][k]);
    }
  return Box(lo, hi, t);
}

// The tet with canonical indices, positively oriented.
IndexedTet positive_tet(const MeshState& s, int t) {
  const auto c = s.canonical_tet(t);
  IndexedTet tet{c, {s.points[c[0]], s.points[c[1]], s.points[c[2]], s.points[c[3]]}};
  if (s.sign[t] < 0) {
    std::swap(tet.id[0], tet.id[1]);
    std::swap(tet.p[0], tet.p[1]);
  }
  return tet;
}

int shared_count(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  int n = 0;
  for (const int v : a) n += std::count(b.begin(), b.end(), v) > 0;
  return n;
}

std::string pair_text(const MeshState& s, int t, int u) {
  auto tet = [&](int i) {
    const Tet& v = s.mesh.tets[i];
    std::string text = "tet " + std::to_string(i) + " (vertices " + index_list({v[0], v[1], v[2], v[3]}) + ") at";
    for (const int k : v) text += " " + coordinates(s.mesh.points[k]);
    return text;
  };
  return tet(t) + "; " + tet(u);
}

}  // namespace

void check_contacts(const MeshState& state, DefectLog& log) {
  const int nonconforming = log.open(
      "nonconforming_contacts",
      "tet pairs meeting other than in a shared sub-simplex (hanging vertices, T-junctions)");
  const int overlapping = log.open("overlapping_tets", "tet pairs whose interiors intersect");
  std::vector<Box> boxes;
  boxes.reserve(state.live.size());
  for (const int t : state.live) boxes.push_back(tet_box(state, t));
  std::vector<std::pair<int, int>> contacts, overlaps;
  auto test = [&](const Box& a, const Box& b) {
    const int t = std::min(a.info(), b.info()), u = std::max(a.info(), b.info());
    // Tets sharing a face are decided by the face check (same side or not).
    if (shared_count(state.canonical_tet(t), state.canonical_tet(u)) >= 3) return;
    const TetContact c = predicates::classify_tet_pair(positive_tet(state, t), positive_tet(state, u));
    if (c == TetContact::nonconforming) contacts.emplace_back(t, u);
    if (c == TetContact::overlap) overlaps.emplace_back(t, u);
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  for (auto [handle, pairs] : {std::make_pair(nonconforming, &contacts), std::make_pair(overlapping, &overlaps)}) {
    std::sort(pairs->begin(), pairs->end());
    for (const auto& [t, u] : *pairs) {
      log.note(handle, {t, u}, [&, t = t, u = u] { return pair_text(state, t, u); });
      log.mark_tet(t);
      log.mark_tet(u);
    }
  }
}

}  // namespace tetfront::check
