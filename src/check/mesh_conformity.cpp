// Face checks of a tet mesh: every face is used once (boundary) or twice by
// tets on opposite sides of it.
#include <algorithm>

#include "check/bucket_sort.h"
#include "check/mesh_checks.h"

namespace tetfront::check {
namespace {

// Faces of a positively oriented tet, outward, opposite each vertex.
constexpr int kOutwardFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct FaceRecord {
  std::array<int, 3> key;  // sorted canonical vertices
  int slot;                // 4 * live position + local face
  int opposite;            // the tet's canonical vertex opposite the face
  bool same_face(const FaceRecord& o) const {
    return key[0] == o.key[0] && key[1] == o.key[1] && key[2] == o.key[2];
  }
  bool operator<(const FaceRecord& o) const {
    if (key[0] != o.key[0]) return key[0] < o.key[0];
    if (key[1] != o.key[1]) return key[1] < o.key[1];
    if (key[2] != o.key[2]) return key[2] < o.key[2];
    return slot < o.slot;
  }
};

// Face `f` of live tet `t`, oriented out of it, and its opposite vertex.
struct OrientedFace {
  Triangle v;
  int opposite;
};

OrientedFace oriented_face(const MeshState& s, int t, int f) {
  const auto c = s.canonical_tet(t);
  const int* local = kOutwardFaces[f];
  OrientedFace face{{c[local[0]], c[local[1]], c[local[2]]}, c[f]};
  if (s.sign[t] < 0) std::swap(face.v[1], face.v[2]);
  return face;
}

std::vector<FaceRecord> sorted_faces(const MeshState& s) {
  std::vector<FaceRecord> faces;
  faces.reserve(4 * s.live.size());
  for (std::size_t i = 0; i < s.live.size(); ++i) {
    const auto c = s.canonical_tet(s.live[i]);
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key = {c[kOutwardFaces[f][0]], c[kOutwardFaces[f][1]],
                                c[kOutwardFaces[f][2]]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, static_cast<int>(4 * i + f), c[f]});
    }
  }
  return bucket_sorted(std::move(faces), s.mesh.points.size(), [](const FaceRecord& f) { return f.key[0]; });
}

std::string face_text(const MeshState& s, const Triangle& v) {
  std::string text = "face (vertices " + index_list({v[0], v[1], v[2]}) + ") at";
  for (const int i : v) text += " " + coordinates(s.mesh.points[i]);
  return text;
}

class FaceChecker {
 public:
  FaceChecker(const MeshState& s, DefectLog& log)
      : s_(s), log_(log),
        overshared_(log.open("overshared_faces", "faces shared by more than two tets")),
        same_side_(log.open("same_side_faces", "interior faces whose two tets lie on the same side")) {}

  // The face group [b, e) of `faces`, all with one key: a boundary face and
  // an interior pair are recorded for check_in_tet_order, an overshared face
  // is reported.
  void visit(const std::vector<FaceRecord>& faces, std::size_t b, std::size_t e) {
    if (partner_.empty()) partner_.assign(4 * s_.live.size(), {kBoundary, -1});
    if (e - b == 2) {
      partner_[faces[b].slot] = {faces[b + 1].slot, faces[b + 1].opposite};
      partner_[faces[b + 1].slot] = {faces[b].slot, faces[b].opposite};
    } else if (e - b > 2) {
      const OrientedFace first = oriented_face(s_, tet_of(faces[b].slot), faces[b].slot % 4);
      std::vector<long long> tets;
      for (std::size_t i = b; i < e; ++i) {
        tets.push_back(tet_of(faces[i].slot));
        partner_[faces[i].slot] = {kOvershared, -1};
      }
      log_.note(overshared_, tets, [&] {
        return face_text(s_, first.v) + " shared by tets " + index_list(tets);
      });
      for (const long long u : tets) log_.mark_tet(static_cast<int>(u));
      log_.mark_face(first.v);
    }
  }

  // The boundary faces and the sides of the interior pairs, tet by tet: the
  // neighbours of a tet are mostly near it in memory.
  void check_in_tet_order() {
    for (int slot = 0; slot < static_cast<int>(partner_.size()); ++slot) {
      const Partner& other = partner_[slot];
      if (other.slot == kBoundary) {
        boundary_.push_back({oriented_face(s_, tet_of(slot), slot % 4).v, tet_of(slot)});
      } else if (other.slot > slot) {
        check_pair(slot, other);
      }
    }
  }

  std::vector<BoundaryFace> boundary() {
    std::sort(boundary_.begin(), boundary_.end(),
              [](const BoundaryFace& a, const BoundaryFace& b) {
                return a.tet != b.tet ? a.tet < b.tet : a.v < b.v;
              });
    return std::move(boundary_);
  }

 private:
  static constexpr int kBoundary = -1, kOvershared = -2;
  // Per slot: the other slot of its face (or kBoundary, kOvershared) and that
  // tet's vertex opposite the face, kept here so that the side test reads no
  // other tet.
  struct Partner {
    int slot, opposite;
  };

  int tet_of(int slot) const { return s_.live[slot / 4]; }

  // The first tet lies on the negative side of its outward face; the second
  // must lie on the positive side.
  void check_pair(int first_slot, const Partner& second) {
    const int t = tet_of(first_slot);
    const OrientedFace first = oriented_face(s_, t, first_slot % 4);
    const auto& p = s_.points;
    if (CGAL::orientation(p[first.v[0]], p[first.v[1]], p[first.v[2]], p[second.opposite]) == CGAL::POSITIVE)
      return;
    const int u = tet_of(second.slot);
    log_.note(same_side_, {std::min(t, u), std::max(t, u)}, [&] {
      return "tets " + std::to_string(std::min(t, u)) + " and " + std::to_string(std::max(t, u)) +
             " on one side of " + face_text(s_, first.v);
    });
    log_.mark_tet(t);
    log_.mark_tet(u);
    log_.mark_face(first.v);
  }

  const MeshState& s_;
  DefectLog& log_;
  const int overshared_, same_side_;
  std::vector<Partner> partner_;
  std::vector<BoundaryFace> boundary_;
};

}  // namespace

std::vector<BoundaryFace> check_faces(const MeshState& state, DefectLog& log) {
  const std::vector<FaceRecord> faces = sorted_faces(state);
  FaceChecker checker(state, log);
  for (std::size_t b = 0, e = 0; b < faces.size(); b = e) {
    for (e = b + 1; e < faces.size() && faces[e].same_face(faces[b]); ++e) {
    }
    checker.visit(faces, b, e);
  }
  checker.check_in_tet_order();
  return checker.boundary();
}

}  // namespace tetfront::check
