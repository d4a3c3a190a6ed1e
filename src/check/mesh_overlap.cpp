// Contact checks of a tet mesh: two live tets whose bounding boxes meet are
// tested exactly (predicates/tet_pair.h), which finds overlaps even where
// every face is matched.
//
// Which pairs need the test. When the earlier checks found nothing (all live
// tets positive in one convention, every face used once or by two tets on
// opposite sides), the tets form a 3-chain whose boundary is the faces used
// once, so the number of tets covering a point off those faces is the winding
// number of the boundary faces around it; it changes only across them. If
// some point were covered twice, the region of highest cover would be left,
// across a boundary face f, into a region covered less, so f's own tet would
// overlap another tet just inside f. And a contact away from the shared
// sub-simplex at a point whose neighbourhood the tets cover once is an
// overlap; where they do not cover it, the point lies on a boundary face, whose
// tet then meets the other tet improperly. So then the pairs with a tet that
// has a boundary face are tested first; only if they show a defect are all
// pairs tested, to count every defect.
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

#include "check/mesh_checks.h"
#include "predicates/tet_pair.h"

namespace tetfront::check {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;

// Below this many boxes CGAL's box intersection scans pairs instead of
// splitting further. Its default, 10, spent most of the contact check in
// sorting: on an 860k-tet mesh (60k tets on the boundary) 4.4 s, against
// 1.8-2.5 s at 1,000-3,000 and 3.7 s at 10,000, with the same pairs.
constexpr std::ptrdiff_t kBoxCutoff = 1500;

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

// The classes that must be empty for the boundary-tet pairs to suffice.
constexpr const char* kChainDefects[] = {
    "vertex_index_out_of_range", "nonfinite_vertices", "degenerate_tets", "inverted_tets",
    "duplicate_tets", "overshared_faces", "same_side_faces"};

// Per tet (input index): it has a boundary face.
std::vector<char> boundary_tet_flags(const MeshState& s, const std::vector<BoundaryFace>& boundary) {
  std::vector<char> flags(s.mesh.tets.size(), 0);
  for (const BoundaryFace& f : boundary) flags[f.tet] = 1;
  return flags;
}

std::vector<Box> boundary_tet_boxes(const MeshState& s, const std::vector<BoundaryFace>& boundary) {
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < boundary.size(); ++i)
    if (i == 0 || boundary[i].tet != boundary[i - 1].tet) boxes.push_back(tet_box(s, boundary[i].tet));
  return boxes;
}

}  // namespace

void check_contacts(const MeshState& state, const std::vector<BoundaryFace>& boundary,
                    bool all_pairs, DefectLog& log) {
  const bool chain_is_sound = std::all_of(
      std::begin(kChainDefects), std::end(kChainDefects), [&](const char* key) { return log.count(key) == 0; });
  const int nonconforming = log.open(
      "nonconforming_contacts",
      "tet pairs meeting other than in a shared sub-simplex (hanging vertices, T-junctions)");
  const int overlapping = log.open("overlapping_tets", "tet pairs whose interiors intersect");
  std::vector<Box> boxes;
  boxes.reserve(state.live.size());
  for (const int t : state.live) boxes.push_back(tet_box(state, t));
  std::vector<std::pair<int, int>> contacts, overlaps;
  long long tested = 0;
  auto test = [&](int t, int u) {
    ++tested;
    // Tets sharing a face are decided by the face check (same side or not).
    if (shared_count(state.canonical_tet(t), state.canonical_tet(u)) >= 3) return;
    const TetContact c = predicates::classify_tet_pair(positive_tet(state, t), positive_tet(state, u));
    if (c == TetContact::nonconforming) contacts.emplace_back(t, u);
    if (c == TetContact::overlap) overlaps.emplace_back(t, u);
  };
  std::string tested_what = " (all box pairs)";
  if (chain_is_sound && !all_pairs) {
    std::vector<Box> boundary_boxes = boundary_tet_boxes(state, boundary);
    const std::vector<char> is_boundary = boundary_tet_flags(state, boundary);
    // Each pair of two boundary tets comes twice (and each with itself once).
    CGAL::box_intersection_d(boundary_boxes.begin(), boundary_boxes.end(), boxes.begin(), boxes.end(),
                             [&](const Box& a, const Box& b) {
                               const int t = a.info(), u = b.info();
                               if (t == u || (is_boundary[u] && u < t)) return;
                               test(std::min(t, u), std::max(t, u));
                             },
                             kBoxCutoff);
    tested_what = " (the box pairs with a boundary tet)";
  }
  // Nothing found among the boundary pairs proves there is nothing; anything
  // found is counted in full over all pairs.
  if (!chain_is_sound || all_pairs || !contacts.empty() || !overlaps.empty()) {
    if (chain_is_sound && !all_pairs) tested_what = " (the box pairs with a boundary tet, then all box pairs)";
    contacts.clear();
    overlaps.clear();
    CGAL::box_self_intersection_d(
        boxes.begin(), boxes.end(),
        [&](const Box& a, const Box& b) {
          test(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
        },
        kBoxCutoff);
  }
  log.figure("contact_pairs_tested", std::to_string(tested) + tested_what, static_cast<double>(tested));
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
