// A tet mesh renumbered for the optimiser, whose fixed vertices are the
// first ones (optimize_mesh's contract): the vertices of the boundary
// triangles first, in increasing index, then the others, in increasing index.
#pragma once
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::optimize {

struct BoundaryFirst {
  TetMesh mesh;              // renumbered; boundary_markers and tet_stage kept
  int boundary_vertices = 0;  // how many come first
};

BoundaryFirst boundary_vertices_first(const TetMesh& mesh);

// mesh.boundary with each triangle that is a face of a tet turned as that
// face is seen from outside a positively oriented tet (TetGen writes its
// .face inward): reversed where it is not; the others are left as they are,
// for the check to name.
std::vector<Triangle> outward_boundary(const TetMesh& mesh);

}  // namespace tetfront::optimize
