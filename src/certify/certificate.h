// The exact certificate of a tet mesh of a closed surface:
//  - every tet is positively oriented (exact orientation);
//  - every interior face is shared by exactly two tets lying on opposite
//    sides of it (exact);
//  - the boundary faces are exactly the input triangles, oriented outward;
//  - for a second-order mesh, every tet's Jacobian is positive over the
//    whole tet (numerics/p2_jacobian.h), so its edge nodes fold none.
// Together these make the tets cover the enclosed volume exactly once: each
// generic point is covered by as many positive tets as the boundary's winding
// number around it.
#pragma once
#include <string>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::certify {

struct Certificate {
  bool ok = true;
  std::vector<std::string> failures;  // one line per defect class, with a count and an example
};

Certificate certify_mesh(const TetMesh& mesh, const std::vector<Triangle>& input_triangles);

}  // namespace tetfront::certify
