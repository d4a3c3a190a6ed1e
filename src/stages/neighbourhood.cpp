#include "stages/neighbourhood.h"

#include <algorithm>

#include "search/closed_boxes_meet.h"

namespace tetfront::stages {

namespace {

// Above this many fetched faces the tree answers a small box faster than a
// scan of the list (the needles of thin CAD plates put thousands of faces in
// one fetch); both give the same faces in the same order.
constexpr std::size_t kMaxFilteredFaces = 256;

bool contains(const CGAL::Bbox_3& outer, const CGAL::Bbox_3& inner) {
  for (int i = 0; i < 3; ++i)
    if (inner.min(i) < outer.min(i) || inner.max(i) > outer.max(i)) return false;
  return true;
}

// The fetch that Neighbourhood::due asks for, once.
void make_due_fetch(const front::Front& front, const Neighbourhood& near) {
  if (!near.due || near.fetched) return;
  near.fetched_faces.clear();
  front.faces_near(near.fetched_box, near.fetched_faces);
  note_read(near, near.fetched_box);
  auto& f = near.fetched_faces;
  f.erase(std::remove(f.begin(), f.end(), near.base), f.end());
  // A longer list is never filtered (the tree answers each query): unsorted.
  if (f.size() <= kMaxFilteredFaces) std::sort(f.begin(), f.end());
  near.fetched = true;
}

}  // namespace

void fetch_faces_when_needed(const CGAL::Bbox_3& box, Neighbourhood& near) {
  near.fetched = false;
  near.due = true;
  near.fetched_box = box;
}

void forget_faces(Neighbourhood& near) {
  near.fetched = false;
  near.due = false;
  near.scratch.validity_hints.clear();
  near.read_box = CGAL::Bbox_3();
}

void ValidityHints::add(front::Blocker b) {
  int i = 0;  // where b is, or the last slot
  while (i < count_ && !(recent_[i].kind == b.kind && recent_[i].a == b.a)) ++i;
  if (i == count_) {
    if (count_ < kSize) ++count_;
    i = count_ - 1;
  }
  for (; i > 0; --i) recent_[i] = recent_[i - 1];
  recent_[0] = b;
}

bool tree_answers_each_query(const front::Front& front, const Neighbourhood& near) {
  make_due_fetch(front, near);
  return !near.fetched || near.fetched_faces.size() > kMaxFilteredFaces;
}

void faces_meeting(const front::Front& front, const Neighbourhood& near,
                   const CGAL::Bbox_3& box, std::vector<int>& out) {
  make_due_fetch(front, near);
  out.clear();
  if (near.fetched && near.fetched_faces.size() <= kMaxFilteredFaces &&
      contains(near.fetched_box, box)) {
    // Each written, and kept only where the boxes meet.
    out.resize(near.fetched_faces.size());
    std::size_t n = 0;
    for (int f : near.fetched_faces) {
      out[n] = f;
      n += search::closed_boxes_meet(front.box(f), box);
    }
    out.resize(n);
    return;
  }
  front.faces_near(box, out);
  note_read(near, box);
  out.erase(std::remove(out.begin(), out.end(), near.base), out.end());
  std::sort(out.begin(), out.end());
}

CGAL::Bbox_3 grown(const CGAL::Bbox_3& b, double m) {
  return CGAL::Bbox_3(b.xmin() - m, b.ymin() - m, b.zmin() - m, b.xmax() + m, b.ymax() + m,
                      b.zmax() + m);
}

}  // namespace tetfront::stages
