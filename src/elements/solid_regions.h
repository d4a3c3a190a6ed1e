// The solids of a tet mesh: its tets grouped by the faces they share. Two
// tets are in one solid when a path of tets, each sharing a face with the
// next, joins them; a boundary triangle is a face of one tet only, so the
// surface separates solids. A solid with cavities is one region; a solid
// inside another's cavity is a region of its own.
#pragma once
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::elements {

// Per tet, its solid's label: 1, 2, ... in the order of the lowest-index
// boundary triangle that bounds each solid (a solid with no boundary
// triangle, which a mesh_surface result never has, comes after them, by its
// lowest tet). Empty when the mesh has one solid, TetMesh::tet_regions'
// "all 1".
std::vector<int> solid_regions(const TetMesh& mesh);

// Per boundary triangle, the TetMesh::tet_regions label of the tet it is a
// face of (1 without labels, or for a triangle that is no tet's face).
std::vector<int> triangle_regions(const TetMesh& mesh);

// The faces that two tets of different TetMesh::tet_regions labels share (an
// internal interface between materials, as a Gmsh mesh of several volumes
// has), in the order of their sorted corners; empty without labels.
std::vector<Triangle> region_interfaces(const TetMesh& mesh);

// Per tet, the label of TetGen's region list (SurfaceMesh::region_seeds):
// the solid (by `solids`, solid_regions' labels, or empty for one solid) of
// the tet a seed lies in takes its label; the other solids max(0, the seeds'
// largest label) + 1, + 2, ... in the order of their solid label, as `tetgen
// -A` numbers the regions its list leaves out. The tet is found by the exact
// point-in-tet test. Empty when a seed lies in no tet (a mesh that does not
// fill the surface).
std::vector<int> seeded_regions(const TetMesh& mesh, const std::vector<int>& solids,
                                const std::vector<RegionSeed>& seeds);

}  // namespace tetfront::elements
