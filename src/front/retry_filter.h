// Skips base faces whose outcome cannot have changed. A face rejected at a
// quality level is rejected again at that level until a tet is made inside
// the box of front its decision read; so a pass re-tries only the faces
// whose box some new tet touched. This saves work without changing the mesh.
#pragma once
#include <vector>

#include <CGAL/Bbox_3.h>

#include "search/box_index.h"

namespace tetfront::front {

class RetryFilter {
 public:
  // Face `face` was rejected after reading the front inside `searched`.
  void rejected(int face, const CGAL::Bbox_3& searched);
  // A tet was made inside `changed`: faces that read that region must retry.
  void front_changed(const CGAL::Bbox_3& changed);
  // True when the face was rejected and nothing it read has changed since.
  bool unchanged(int face) const { return face < int(waiting_.size()) && waiting_[face]; }
  // A new quality level: every face must be tried again.
  void clear();

 private:
  search::BoxIndex index_;
  std::vector<char> waiting_;
  std::vector<CGAL::Bbox_3> searched_;  // per waiting face, as indexed
  std::vector<int> hits_;
};

}  // namespace tetfront::front
