// Whether closed boxes (or a point and a box) meet, as CGAL::do_overlap
// answers, but with no branch: in the scans of a grid cell or of a fetched
// list most keys miss the box on an axis that varies, and a branch per axis
// was mispredicted (the cell scan was 12% of the cube's generation). A
// comparison with NaN is false here as in an axis-by-axis test.
#pragma once
#include <CGAL/Bbox_3.h>

#include "kernel.h"

namespace tetfront::search {

inline bool closed_boxes_meet(const CGAL::Bbox_3& key, const CGAL::Bbox_3& box) {
  return !(key.xmax() < box.xmin()) & !(box.xmax() < key.xmin()) &
         !(key.ymax() < box.ymin()) & !(box.ymax() < key.ymin()) &
         !(key.zmax() < box.zmin()) & !(box.zmax() < key.zmin());
}

inline bool closed_boxes_meet(const Point& key, const CGAL::Bbox_3& box) {
  return !(key.x() < box.xmin()) & !(box.xmax() < key.x()) & !(key.y() < box.ymin()) &
         !(box.ymax() < key.y()) & !(key.z() < box.zmin()) & !(box.zmax() < key.z());
}

}  // namespace tetfront::search
