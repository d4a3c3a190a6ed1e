#include "stages/neighbourhood.h"

#include <algorithm>

namespace tetfront::stages {

void faces_meeting(const front::Front& front, const Neighbourhood& near,
                   const CGAL::Bbox_3& box, std::vector<int>& out) {
  out.clear();
  front.faces_near(box, out);
  out.erase(std::remove(out.begin(), out.end(), near.base), out.end());
}

CGAL::Bbox_3 grown(const CGAL::Bbox_3& b, double m) {
  return CGAL::Bbox_3(b.xmin() - m, b.ymin() - m, b.zmin() - m, b.xmax() + m, b.ymax() + m,
                      b.zmax() + m);
}

}  // namespace tetfront::stages
