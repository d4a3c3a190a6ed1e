// The part of the front around one base face, gathered once per base face
// from the front's R-tree and shared by every candidate tet on that face.
#pragma once
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/front.h"

namespace tetfront::stages {

struct Neighbourhood {
  std::vector<int> faces;                  // alive front faces, base face excluded
  std::vector<int> nodes;                  // their distinct vertices and the base face's
  std::vector<int> node_stamp;             // per vertex: the gather that last listed it
  std::vector<int> node_face;              // per listed vertex: a gathered face that has it
  int stamp = 0;
};

// Fills `out` with the front around `box` (base face `base` left out).
void gather_neighbourhood(const front::Front& front, int base, const CGAL::Bbox_3& box,
                          Neighbourhood& out);

// The box grown by `margin` on every side.
CGAL::Bbox_3 grown(const CGAL::Bbox_3& box, double margin);

}  // namespace tetfront::stages
