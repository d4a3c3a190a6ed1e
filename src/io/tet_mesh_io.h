// Tetrahedral mesh files: Medit .mesh, Gmsh .msh (4.1; 2.2 read too) and VTK
// .vtu, all ASCII. Coordinates are written with "%.17g" and so read back
// bit-exact; vertex order and element order are preserved.
#pragma once
#include <string>
#include <string_view>

#include "tetfront/mesh.h"
#include "tetfront/result.h"

namespace tetfront::io {

// True for .mesh, .msh and .vtu, in any letter case (read and written).
bool is_tet_mesh_extension(const std::string& path);
// True for what write_tet_mesh writes: those, .vtk, and .node or .ele.
bool is_written_mesh_extension(const std::string& path);
// `path` with extension `lower`, or `upper` when path's extension ends in a
// capital letter (MESH.ELE -> MESH.NODE): TetGen's sibling files.
std::string sibling_path(const std::string& path, const char* lower, const char* upper);

// Writers. A write is atomic: the text goes to "<path>.tmp<pid>", which is
// renamed onto `path` once complete; on any failure (invalid mesh, unknown
// extension, I/O error) the temporary file is removed and std::runtime_error
// naming the path is thrown, so no partial file is ever left.
// - .mesh: Vertices (ref 0), Triangles = boundary (ref 1), Tetrahedra (ref 1).
// - .msh: $PhysicalNames, $Entities (surface 1 = boundary, physical 1
//   "boundary"; volume 1, physical 2 "domain"), $Nodes, $Elements
//   (type 2 triangles, then type 4 tets).
// - .vtu: the tets only, with CellData sigma_min, rho, eta, min_dihedral
//   (degrees) and stage (TetMesh::tet_stage, 0 when empty).
// - .vtk: VTK legacy 4.2 ASCII, the tets then the boundary triangles, no
//   cell data.
// - .node or .ele: TetGen's PATH.node, PATH.ele and PATH.face (boundary
//   marker 1), numbered from 1; the three appear together or not at all.
void write_tet_mesh(const TetMesh& mesh, const std::string& path);  // by extension
void write_medit(const TetMesh& mesh, const std::string& path);
void write_gmsh(const TetMesh& mesh, const std::string& path);
void write_vtu(const TetMesh& mesh, const std::string& path);
void write_vtk_legacy(const TetMesh& mesh, const std::string& path);
void write_tetgen(const TetMesh& mesh, const std::string& path);  // PATH.node/.ele/.face

// Readers. Malformed input throws InputError "FILE:LINE: error: ..." (one
// line). Tets are taken as they are (not reoriented). When the file has no
// triangles (always for .vtu written here) the boundary is rebuilt as the
// tet faces used once, oriented outward for positively oriented tets.
// tet_stage comes from a .vtu "stage" array and is empty otherwise, or when
// every stage is 0.
// - .mesh: Vertices, Tetrahedra, Triangles (optional); keywords in any case;
//   '#' comments; other common sections are skipped.
// - .msh: 4.1 or 2.x, ASCII or binary (either byte order; messages in binary
//   data name the byte offset, "FILE:byte N: error: ..."); points and lines
//   are skipped, triangles are the boundary, other elements are an error.
// - .vtu: UnstructuredGrid with one Piece; DataArrays ascii, binary (base64,
//   uncompressed, UInt32 or UInt64 headers) or appended (raw or base64);
//   VTK_TETRA cells, VTK_TRIANGLE cells as the boundary, vertices and lines
//   skipped.
TetMesh read_tet_mesh(const std::string& path);  // by extension
TetMesh read_medit(const std::string& path);
TetMesh read_gmsh(const std::string& path);
TetMesh read_vtu(const std::string& path);

// The readers' parsers, on text in memory; `name` stands for the file name in
// the messages.
TetMesh parse_medit(std::string_view text, const std::string& name);
TetMesh parse_gmsh(std::string_view text, const std::string& name);
TetMesh parse_vtu(std::string_view text, const std::string& name);

}  // namespace tetfront::io
