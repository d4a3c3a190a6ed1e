// The part of the front around one base face, gathered once per base face
// from the front's R-tree and shared by every candidate tet on that face.
#pragma once
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/front.h"

namespace tetfront::stages {

struct Neighbourhood {
  int base = -1;           // the base face
  std::vector<int> faces;  // alive front faces, base face excluded

  // Scratch of the tests of one candidate, kept to spare allocations.
  struct Scratch {
    std::vector<int> faces;
    std::vector<int> node_stamp;  // per vertex: the last `stamp` that listed it
    int stamp = 0;
  };
  mutable Scratch scratch;
};

// Fills `out` with the front around `box` (base face `base` left out).
void gather_neighbourhood(const front::Front& front, int base, const CGAL::Bbox_3& box,
                          Neighbourhood& out);

// The gathered faces whose boxes meet `box` (which must lie inside the
// gathered box), in no fixed order. A large neighbourhood is asked through
// the front's R-tree instead of scanned.
void faces_meeting(const front::Front& front, const Neighbourhood& near,
                   const CGAL::Bbox_3& box, std::vector<int>& out);

// The box grown by `margin` on every side.
CGAL::Bbox_3 grown(const CGAL::Bbox_3& box, double margin);

}  // namespace tetfront::stages
