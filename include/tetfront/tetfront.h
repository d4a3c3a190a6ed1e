// tetfront: tetrahedral meshing of a closed triangle surface by the two-stage
// advancing-front method of Batista, Ribeiro & Santiago (CILAMCE 2014).
#pragma once
#include <string>

#include "tetfront/mesh.h"
#include "tetfront/options.h"
#include "tetfront/result.h"

namespace tetfront {

// Reads a surface (.off, .obj, .stl ascii/binary, .ply, or the triangles of a
// .mesh, .msh, .vtu or .vtk) and validates it: triangles only, no degenerate
// triangle, closed, edge- and vertex-manifold, consistently oriented, no
// duplicate faces, no unused or coincident vertices, outward (or reoriented
// when `orient`), free of self-intersections (exact). Throws InputError
// naming the first defect and where it is. The triangles keep the file's
// order, and their markers (SurfaceMesh::triangle_markers) the file's groups.
SurfaceMesh read_surface(const std::string& path, bool orient = false);

// Validates an in-memory surface as read_surface does; `name` prefixes the
// messages. Returns the surface, reoriented if `orient` and it was
// inconsistently oriented or inward. Its triangle_markers must be empty or
// one per triangle.
SurfaceMesh validate_surface(const SurfaceMesh& surface, const std::string& name,
                             bool orient = false);

// Fills a valid closed surface with tetrahedra. The surface must have passed
// validate_surface. result.status is ok, not_converged or certificate_failed.
// result.mesh.boundary is surface.triangles, with its triangle_markers.
MeshResult mesh_surface(const SurfaceMesh& surface, const Options& options = {});

}  // namespace tetfront
