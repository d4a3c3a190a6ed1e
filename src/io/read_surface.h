// Surface file readers: OFF, OBJ, STL (ASCII and binary), PLY (ASCII,
// binary little and big endian) and TetGen's .poly and .smesh (triangular
// facets), chosen by the file extension (any case).
//
// They read a polygon soup and check only the file itself (syntax, header
// counts, truncation); whether the soup is a valid surface is decided by
// validate_soup (validate_surface.h). Every error is an InputError whose
// what() is one line, "FILE:LINE: error: ..." or "FILE: error: ..." when the
// line is unknown (binary files).
//
// Exactness: coordinates are parsed from their text with std::from_chars,
// so they are the doubles the text denotes, bit-exact. Binary float32 values
// (STL, PLY float) are widened to double, which is exact. ASCII PLY values
// are parsed as written, whatever type the header declares.
//
// STL has no vertex list: corners are merged into one vertex when their
// coordinates are equal as doubles (bit-identical, except that -0 and +0
// are the same value), numbered in order of first appearance.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::io {

// One face as the file gives it: any number of 0-based vertex indices, not
// yet range-checked (OBJ relative indices are already resolved).
struct SoupFace {
  std::vector<long long> vertices;
  int line = 0;  // 1-based line in the file, 0 when unknown
};

// A point that a TetGen .poly or .smesh names as a hole: it must lie
// outside the volume (validate_soup checks it, exactly).
struct SoupHole {
  Point3 point;
  int number = 0;  // as the file numbers it
  int line = 0;
};

// A TetGen region ("number x y z attribute [max volume]"): its point must
// lie inside the volume, and no other region's in the same solid may carry
// another attribute (validate_soup checks both, exactly).
struct SoupRegion {
  Point3 point;
  int number = 0;  // as the file numbers it
  int label = 0;   // the attribute, an integer
  int line = 0;
};

// What a surface file holds, before any validity check; file order.
struct Soup {
  std::vector<Point3> points;
  std::vector<int> point_lines;  // 1-based line of each point, 0 when unknown
  std::string point_file;        // the file of point_lines when not the soup's own (a .node)
  std::vector<SoupFace> faces;
  std::vector<int> face_markers;  // per face (SurfaceMesh::triangle_markers), or empty
  std::vector<SoupHole> holes;
  std::vector<SoupRegion> regions;
};

// Reads the file at `path`; the format is chosen by its extension.
Soup read_soup(const std::string& path);

// Parses `bytes` as a file of `format` ("off", "obj", "stl", "ply", "poly",
// "smesh", or a mesh format read for its triangles: "mesh", "msh", "vtu",
// "vtk", "inp"); `name` prefixes the messages. Other files are not read
// here: an .inp's *INCLUDEs and a .poly's separate .node are refused.
Soup parse_soup(std::string_view bytes, const std::string& format,
                const std::string& name);

// Throws InputError "NAME:LINE: error: WHAT" ("NAME: error: WHAT" when
// line <= 0).
[[noreturn]] void throw_input_error(const std::string& name, int line,
                                    const std::string& what);

}  // namespace tetfront::io
