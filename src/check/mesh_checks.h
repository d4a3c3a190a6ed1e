// The tet-mesh checks, one family per file, run in this order by
// check_tet_mesh (check_mesh.cpp). Each family reads what the earlier ones
// left in MeshState and records its defects in the log.
#pragma once
#include <array>
#include <vector>

#include "check/defect_log.h"
#include "kernel.h"
#include "tetfront/check.h"

namespace tetfront::check {

struct MeshState {
  explicit MeshState(const TetMesh& m) : mesh(m) {}
  const TetMesh& mesh;
  std::vector<Point> points;        // the file's doubles as CGAL points
  std::vector<char> finite;         // per vertex: all coordinates finite
  std::vector<int> canonical;       // per vertex: lowest index at identical coordinates
  std::vector<char> indices_ok;     // per tet: its four indices are in range
  std::vector<signed char> sign;    // per tet: exact orientation, 0 when degenerate
  int convention = 1;               // the mesh's orientation: +1 or -1
  std::vector<int> live;            // tets for the face and contact checks: indices in
                                    // range, finite, not degenerate, no earlier duplicate

  // The tet's vertices as canonical indices.
  std::array<int, 4> canonical_tet(int t) const {
    const Tet& v = mesh.tets[t];
    return {canonical[v[0]], canonical[v[1]], canonical[v[2]], canonical[v[3]]};
  }
};

// A face used by exactly one live tet, oriented out of it (geometrically:
// the tet lies on its negative side), as canonical vertex indices.
struct BoundaryFace {
  Triangle v;
  int tet;
};

// mesh_vertices.cpp: vertex indices in range, non-finite coordinates,
// identical coordinates (sets canonical), unused vertices.
void check_vertices(MeshState& state, DefectLog& log);

// mesh_edge_nodes.cpp: for a second-order mesh, edge node indices in range,
// one node per edge for every element around it (tets and boundary
// triangles), no edge node that is also a tet corner; figures: the number of
// edge nodes and their largest offset from their edge's midpoint, over the
// edge's length (0 for straight-sided elements). Nothing for a linear mesh.
void check_edge_nodes(const MeshState& state, DefectLog& log);

// mesh_orientation.cpp: degenerate (zero-volume) tets, the orientation
// convention and the tets against it, duplicate tets; sets sign, convention
// and live.
void check_orientation(MeshState& state, DefectLog& log);

// mesh_jacobian.cpp: for a second-order mesh, the tets of the convention
// whose Jacobian is not of its sign everywhere (curved edges fold them), or
// could not be proved so (numerics/p2_jacobian.h); figure: the tets that
// needed subdividing. Nothing for a linear mesh.
void check_curved_jacobians(const MeshState& state, DefectLog& log);

// mesh_conformity.cpp: faces shared by more than two tets, interior faces
// whose tets lie on the same side. Returns the boundary faces, in tet order.
std::vector<BoundaryFace> check_faces(const MeshState& state, DefectLog& log);

// mesh_overlap.cpp: box pairs of live tets, then the exact contact test:
// non-conforming contacts and overlapping interiors. When the orientation
// and face checks found nothing, only pairs with a tet that has a boundary
// face are tested (the same defects, see mesh_overlap.cpp), unless all_pairs.
void check_contacts(const MeshState& state, const std::vector<BoundaryFace>& boundary,
                    bool all_pairs, DefectLog& log);

// surface_vs_mesh.cpp: the mesh against the surface it should fill.
void check_against_surface(const MeshState& state, const std::vector<BoundaryFace>& boundary,
                           const SurfaceMesh& surface, DefectLog& log);

}  // namespace tetfront::check
