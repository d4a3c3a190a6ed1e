// The ids an index answers for a box, sorted: the search indexes answer in
// orders of their own.
#pragma once
#include <algorithm>
#include <vector>

#include <CGAL/Bbox_3.h>

template <class Index>
std::vector<int> sorted_query(const Index& index, const CGAL::Bbox_3& box) {
  std::vector<int> ids;
  index.query(box, ids);
  std::sort(ids.begin(), ids.end());
  return ids;
}
