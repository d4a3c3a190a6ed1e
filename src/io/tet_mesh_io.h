// Tetrahedral mesh files: Medit .mesh, Gmsh .msh (4.1; 2.2 read too) and VTK
// .vtu, all ASCII. Coordinates are written with "%.17g" and so read back
// bit-exact; vertex order and element order are preserved.
#pragma once
#include <string>
#include <string_view>

#include "tetfront/mesh.h"
#include "tetfront/result.h"

namespace tetfront::io {

// Why .mesh is not written second-order.
inline constexpr const char* kMeditSecondOrder =
    "Medit .mesh has no agreed node order for 10-node tets; write .msh, .vtu, .vtk or "
    "TetGen's .node/.ele for a second-order mesh";

// True for .mesh, .msh and .vtu, in any letter case (read and written).
bool is_tet_mesh_extension(const std::string& path);
// True for .mesh in any letter case.
bool is_medit_path(const std::string& path);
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
// A second-order mesh (TetMesh::tet_edge_nodes) is written with 10-node
// tets and 6-node boundary triangles: .msh types 11 and 9, VTK types 24 and
// 22, TetGen's -o2 layout (.ele "n 10 0", .face with the edge nodes). Medit
// refuses it (kMeditSecondOrder).
void write_tet_mesh(const TetMesh& mesh, const std::string& path);  // by extension
void write_medit(const TetMesh& mesh, const std::string& path);
void write_gmsh(const TetMesh& mesh, const std::string& path);
void write_vtu(const TetMesh& mesh, const std::string& path);
void write_vtk_legacy(const TetMesh& mesh, const std::string& path);
void write_tetgen(const TetMesh& mesh, const std::string& path);  // PATH.node/.ele/.face
// .inp (Abaqus, CalculiX; write_abaqus.cpp): *NODE, the tets as *ELEMENT
// TYPE=C3D4 (C3D10 second-order) in ELSET domain, and per boundary marker M
// an *NSET and an element-face *SURFACE, both named boundary_M ("boundary"
// when every marker is 1).
void write_abaqus(const TetMesh& mesh, const std::string& path);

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
//   Tets and triangles may be second-order (types 11 and 9: edge nodes into
//   TetMesh::tet_edge_nodes and boundary_edge_nodes), all or none of them.
// - .vtu: UnstructuredGrid with one Piece; DataArrays ascii, binary (base64,
//   uncompressed, UInt32 or UInt64 headers) or appended (raw or base64);
//   VTK_TETRA cells, VTK_TRIANGLE cells as the boundary, or their quadratic
//   forms (24 and 22), vertices and lines (also quadratic) skipped.
TetMesh read_tet_mesh(const std::string& path);  // by extension
TetMesh read_medit(const std::string& path);
TetMesh read_gmsh(const std::string& path);
TetMesh read_vtu(const std::string& path);

// For writers: refuses (std::runtime_error "PATH: cannot write: ...") a mesh
// that would make an unreadable file: non-finite coordinates, indices out of
// range, per-element lists (markers, stages, edge nodes) of the wrong length.
void check_writable(const TetMesh& mesh, const std::string& path);

// For readers: a mesh without triangles gets the tet faces used once as its
// boundary (outward for positively oriented tets), and a second-order one
// the edge nodes of its 3-node boundary triangles (elements::
// finish_second_order). Throws InputError "NAME: error: ..." for a
// second-order mesh whose elements do not fit together.
void complete_boundary(TetMesh& mesh, const std::string& name);

// The readers' parsers, on text in memory; `name` stands for the file name in
// the messages.
TetMesh parse_medit(std::string_view text, const std::string& name);
TetMesh parse_gmsh(std::string_view text, const std::string& name);
TetMesh parse_vtu(std::string_view text, const std::string& name);

}  // namespace tetfront::io
