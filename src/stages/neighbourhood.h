// The front around one base face, as the tests of its candidates see it:
// the faces whose boxes meet the union of the candidates' reaches, fetched
// from the front's R-tree once; each test filters them by its own box.
#pragma once
#include <array>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/front.h"

namespace tetfront::stages {

// V2's hints: the last few distinct faces and nodes that failed a base
// face's candidates, most recent first. A thin part's base face tries
// thousands of long candidates that the same few faces of the wall across
// hide; tested first, they spare the search of the tet's box.
class ValidityHints {
 public:
  static constexpr int kSize = 8;
  void clear() { count_ = 0; }
  // b goes first; the oldest drops out when full. By value: b may be one of
  // the hints, which the shift overwrites.
  void add(front::Blocker b);
  const front::Blocker* begin() const { return recent_.data(); }
  const front::Blocker* end() const { return recent_.data() + count_; }

 private:
  std::array<front::Blocker, kSize> recent_;
  int count_ = 0;
};

struct Neighbourhood {
  int base = -1;  // the base face, never a neighbour of itself

  // When `fetched`, the front faces whose boxes meet `fetched_box`, base
  // left out, by id. Queries of the tree are sorted by id too, so filtering
  // this list answers a query inside fetched_box exactly as the tree would,
  // verdicts and blockers alike; and the answer does not depend on the
  // tree's shape, which changes wherever the front does.
  // When `due`, fetched_box is fetched at the first query (faces_meeting):
  // a base face whose candidates all fail the tests that need no
  // neighbourhood (or fail again) never pays for it. Mutable: a cache.
  mutable bool fetched = false;
  bool due = false;
  CGAL::Bbox_3 fetched_box;
  mutable std::vector<int> fetched_faces;

  // A front face with a vertex of a candidate E, and which of E's vertices
  // its own are (0-2: base, 3: apex, -1: none): Q6-Q7 match vertices by
  // these small numbers.
  struct IncidentFace {
    int id;
    std::array<int, 3> corner;
    int mask;  // the bits 1 << corner[j] of its vertices in E
  };

  // Scratch of the tests of one candidate, kept to spare allocations.
  struct Scratch {
    std::vector<int> reach_faces;  // Q2-Q7: the faces within the tests' reach
    std::vector<int> reach_nodes;  // and their nodes in it, E's own left out
    std::vector<IncidentFace> incident;  // Q6-Q7: the faces with a vertex of E
    std::vector<int> faces;         // V2: the faces whose boxes meet E's
    ValidityHints validity_hints;  // V2's, for this base face
    std::vector<int> node_stamp;  // per vertex: the last `stamp` that listed it
    int stamp = 0;
    std::vector<int> face_stamp;  // per face: the last `face_stamp_now` that listed it
    int face_stamp_now = 0;
  };
  mutable Scratch scratch;

  // The union of every box whose front this base face's tries have read
  // (queries, blockers looked up): a change outside it cannot change them.
  mutable CGAL::Bbox_3 read_box;
};

// Adds `box` to what near's tries have read.
inline void note_read(const Neighbourhood& near, const CGAL::Bbox_3& box) {
  near.read_box += box;
}

// Makes the faces of `box` due in near, to be fetched at the first query
// (see Neighbourhood::due); nothing is fetched before.
void fetch_faces_when_needed(const CGAL::Bbox_3& box, Neighbourhood& near);
// A new base face: nothing fetched (every query asks the tree), no V2 hint.
void forget_faces(Neighbourhood& near);

// The alive front faces whose boxes meet `box`, the base face left out, by
// id: filtered from the fetched faces when box lies inside the fetched box,
// else from the tree. A due fetch is made first.
void faces_meeting(const front::Front& front, const Neighbourhood& near,
                   const CGAL::Bbox_3& box, std::vector<int>& out);

// Whether faces_meeting asks the R-tree for every box (nothing fetched, or
// too many faces to filter): the tests' boxes are then costly. Makes a due
// fetch.
bool tree_answers_each_query(const front::Front& front, const Neighbourhood& near);

// The box grown by `margin` on every side.
CGAL::Bbox_3 grown(const CGAL::Bbox_3& box, double margin);

}  // namespace tetfront::stages
