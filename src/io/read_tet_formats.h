// The tet-mesh formats that `tetfront check` reads beyond tet_mesh_io.h:
// VTK legacy .vtk (UNSTRUCTURED_GRID, ASCII and BINARY) and TetGen
// .node + .ele (+ .face). Malformed input throws InputError "FILE:LINE: error: ..."
// (one line; binary parts name the line where their data began). Like the
// readers of tet_mesh_io.h, they take tets as they are and rebuild the
// boundary as the faces used once when the file has no triangles.
#pragma once
#include <functional>
#include <string>
#include <string_view>

#include "tetfront/mesh.h"
#include "tetfront/result.h"

namespace tetfront::io {

// VTK legacy, format versions 1.0 to 4.2 (CELLS with per-cell counts) and
// 5.x (CELLS as OFFSETS and CONNECTIVITY arrays, vtktypeint64 or 32;
// METADATA blocks skipped).
// POINTS float or double; cells VTK_TETRA (10), VTK_TRIANGLE (5, taken as
// the boundary), their second-order forms (24 and 22, all or none), and
// vertices and lines (1-4 and 21, skipped). After CELL_TYPES, the cell data
// array boundary_marker (else gmsh:physical, meshio's) gives the triangles'
// boundary_markers; other cell data and the point data are ignored.
TetMesh parse_vtk_legacy(std::string_view bytes, const std::string& name);

// TetGen: `node` is the .node text and `ele` the .ele text. Indices start at
// the first node's number (0 or 1); attributes and markers are skipped;
// 10-node tets (tetgen -o2) are second-order: their edge nodes in TetGen's
// order (elements::kTetgenTetEdges), and then the .face has 6 nodes a line.
// With a `face_name`, `face` is the .face text and its triangles are the
// boundary (validated like the tets; the checks rebuild the boundary from
// the tets and do not use it).
TetMesh parse_tetgen(std::string_view node, const std::string& node_name, std::string_view ele,
                     const std::string& ele_name, std::string_view face = {},
                     const std::string& face_name = "");

// Abaqus / CalculiX .inp (read_abaqus.cpp): *NODE (ids may be sparse) and
// *ELEMENT blocks of tets, C3D4 or C3D10 in any variant (C3D4H, C3D10M,
// ...), and triangles (S3, CPS3, M3D3, STRI65, ...: 3 or 6 nodes), taken as
// the boundary; other element types and keywords are skipped with their data
// lines. An *INCLUDE, INPUT=file line is replaced by that file's lines, as
// Abaqus does (a block's data may come from it), fetched by `open_include`;
// without one, *INCLUDE is an error. Keywords in any case, "**" comments,
// data lines continued after a trailing comma. Errors in an included file
// name it and the line that included it.
// A file read beside the one given: an .inp's *INCLUDE, a .poly's .node.
struct SideFile {
  std::string name;   // for messages (and to refuse a file that includes itself)
  std::string bytes;
  std::string error;  // why it could not be read; empty when read
};
// The file at `path`, or why it could not be read ("PATH: cannot open: ...").
SideFile read_side_file(const std::string& path);
// (INPUT= as written, the name of the including file) -> the file.
using AbaqusIncludeOpener =
    std::function<SideFile(const std::string& input, const std::string& including)>;
TetMesh parse_abaqus(std::string_view text, const std::string& name,
                     const AbaqusIncludeOpener& open_include = {});

// The opener read_checkable_mesh uses: INPUT= as given when absolute, else
// beside the including file, else in the working directory (CalculiX's
// rule, where a deck is run from its own folder).
SideFile open_abaqus_include(const std::string& input, const std::string& including);

// True for the extensions `tetfront check` reads as a tet mesh: .mesh .msh
// .vtu (tet_mesh_io.h), .vtk, .node and .ele (any letter case).
bool is_checkable_mesh(const std::string& path);

// Reads a tet mesh by extension; for .node or .ele, both files of the pair
// (same stem) are read, and the .face beside them when there is one.
TetMesh read_checkable_mesh(const std::string& path);

}  // namespace tetfront::io
