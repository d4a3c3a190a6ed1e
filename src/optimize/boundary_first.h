// A tet mesh renumbered for the optimiser, whose fixed vertices are the
// first ones (optimize_mesh's contract): the vertices of the boundary
// triangles and of the faces between regions (elements::region_interfaces)
// first, in increasing index, then the others, in increasing index.
#pragma once
#include <string>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::optimize {

struct BoundaryFirst {
  TetMesh mesh;              // renumbered; boundary_markers, tet_stage, tet_regions kept
  int boundary_vertices = 0;  // how many come first
};

BoundaryFirst boundary_vertices_first(const TetMesh& mesh);

// Per triangle of mesh.boundary, whether it is a face between two regions
// (elements::region_interfaces) rather than a boundary face: a Gmsh mesh of
// several volumes lists these with its surfaces. The optimiser keeps them
// as it keeps every face between regions.
std::vector<char> listed_interfaces(const TetMesh& mesh);

// mesh.boundary with each triangle that is a face of a tet turned as that
// face is seen from outside a positively oriented tet (TetGen writes its
// .face inward): reversed where it is not; the others are left as they are,
// for the check to name.
std::vector<Triangle> outward_boundary(const TetMesh& mesh);

// Makes another mesher's mesh ready for optimize_tet_mesh, or throws
// InputError "NAME: error: ..." naming why it cannot be: no tets, or the
// first defect that check_tet_mesh finds in it as the filling of its own
// boundary triangles, once they are turned outward (outward_boundary) and
// the tets' faces used once that they lack are appended (marker 0 when it
// has markers: Gmsh writes only the surfaces in physical groups). Listed
// faces between regions (listed_interfaces) are allowed; a listed face of
// two tets of one region is not (no move could be kept from it). Returns
// how many were appended (all of them for a mesh without triangles).
// `overlap`: run the check's overlap tests (its costliest part).
int prepare_to_optimize(TetMesh& mesh, const std::string& name, bool overlap = true);

}  // namespace tetfront::optimize
