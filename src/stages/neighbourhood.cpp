#include "stages/neighbourhood.h"

#include <algorithm>

namespace tetfront::stages {

void gather_neighbourhood(const front::Front& front, int base, const CGAL::Bbox_3& box,
                          Neighbourhood& out) {
  out.base = base;
  out.faces.clear();
  front.faces_near(box, out.faces);
  out.faces.erase(std::remove(out.faces.begin(), out.faces.end(), base), out.faces.end());
}

void faces_meeting(const front::Front& front, const Neighbourhood& near,
                   const CGAL::Bbox_3& box, std::vector<int>& out) {
  // Past this size a query costs less than a scan (thin CAD triangles have
  // long boxes that fill neighbourhoods).
  constexpr std::size_t kScanLimit = 512;
  out.clear();
  if (near.faces.size() <= kScanLimit) {
    for (int f : near.faces)
      if (CGAL::do_overlap(front.face(f).box, box)) out.push_back(f);
    return;
  }
  front.faces_near(box, out);
  out.erase(std::remove(out.begin(), out.end(), near.base), out.end());
}

CGAL::Bbox_3 grown(const CGAL::Bbox_3& b, double m) {
  return CGAL::Bbox_3(b.xmin() - m, b.ymin() - m, b.zmin() - m, b.xmax() + m, b.ymax() + m,
                      b.zmax() + m);
}

}  // namespace tetfront::stages
