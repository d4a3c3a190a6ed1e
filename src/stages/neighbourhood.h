// The front around one base face, as the tests of its candidates see it:
// each test asks the front's R-tree for the faces near its own tet (a tet's
// reach is about a third of the volume around the whole search sphere).
#pragma once
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/front.h"

namespace tetfront::stages {

struct Neighbourhood {
  int base = -1;  // the base face, never a neighbour of itself

  // Scratch of the tests of one candidate, kept to spare allocations.
  struct Scratch {
    std::vector<int> faces;
    std::vector<int> node_stamp;  // per vertex: the last `stamp` that listed it
    int stamp = 0;
  };
  mutable Scratch scratch;
};

// The alive front faces whose boxes meet `box`, the base face left out, in
// no fixed order.
void faces_meeting(const front::Front& front, const Neighbourhood& near,
                   const CGAL::Bbox_3& box, std::vector<int>& out);

// The box grown by `margin` on every side.
CGAL::Bbox_3 grown(const CGAL::Bbox_3& box, double margin);

}  // namespace tetfront::stages
