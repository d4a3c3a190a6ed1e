// VTK legacy and TetGen readers: valid files, and truncated or garbage
// variants of each checked format rejected with FILE:LINE, never a crash.
#include <catch2/catch.hpp>

#include <algorithm>

#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "test_support.h"

using namespace tetfront;
using namespace tetfront_test;

namespace {

const char* const kVtk =
    "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
    "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 9\n4 0 1 2 3\n3 0 2 1\nCELL_TYPES 2\n10\n5\n";
const char* const kNode = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1 # comment\n";
const char* const kEle = "1 4 0\n1 1 2 3 4\n";

std::string seed(const std::string& format) {
  return read_text(std::string(TETFRONT_DATA_DIR) + "/../tests/fuzz/seeds/" + format);
}

}  // namespace

TEST_CASE("VTK legacy ASCII and TetGen read a tet") {
  const TetMesh vtk = io::parse_vtk_legacy(kVtk, "t.vtk");
  CHECK(vtk.points.size() == 4);
  CHECK(vtk.tets == std::vector<Tet>{{0, 1, 2, 3}});
  CHECK(vtk.boundary == std::vector<Triangle>{{0, 2, 1}});
  const TetMesh tetgen = io::parse_tetgen(kNode, "t.node", kEle, "t.ele");
  CHECK(tetgen.tets == std::vector<Tet>{{0, 1, 2, 3}});
  CHECK(tetgen.boundary.size() == 4);
}

TEST_CASE("VTK binary (Gmsh's) reads the same mesh as its ASCII twin") {
  const TetMesh ascii = io::parse_vtk_legacy(seed("vtk/tiny_ascii.vtk"), "a.vtk");
  const TetMesh binary = io::parse_vtk_legacy(seed("vtk/tiny_binary.vtk"), "b.vtk");
  // Gmsh's ASCII prints 10 digits: only the 8 corners (small integers) agree.
  REQUIRE(ascii.points.size() == binary.points.size());
  CHECK(std::equal(ascii.points.begin(), ascii.points.begin() + 8, binary.points.begin()));
  CHECK(ascii.tets == binary.tets);
  CHECK(!ascii.tets.empty());
}

TEST_CASE("every truncation of each format is rejected with FILE:LINE or read") {
  const std::pair<const char*, std::string> files[] = {
      {"vtk", seed("vtk/tiny_ascii.vtk")}, {"vtkb", seed("vtk/tiny_binary.vtk")},
      {"mesh", seed("medit/tiny.mesh")},   {"msh", seed("gmsh/tiny41.msh")},
      {"msh2", seed("gmsh/tiny22.msh")},   {"vtu", seed("vtu/tiny.vtu")}};
  for (const auto& [format, text] : files)
    for (std::size_t cut = 0; cut < text.size(); cut += 7) {
      const std::string part = text.substr(0, cut);
      INFO(format << " cut at " << cut);
      try {
        const std::string f = format;
        if (f == "vtk" || f == "vtkb") io::parse_vtk_legacy(part, "x.vtk");
        else if (f == "mesh") io::parse_medit(part, "x.mesh");
        else if (f == "vtu") io::parse_vtu(part, "x.vtu");
        else io::parse_gmsh(part, "x.msh");
      } catch (const InputError& e) {
        CHECK(std::string(e.what()).rfind("x.", 0) == 0);
        CHECK(std::string(e.what()).find("error:") != std::string::npos);
      }
    }
}

TEST_CASE("malformed TetGen and VTK name the file and line") {
  CHECK_THROWS_WITH(io::parse_tetgen(kNode, "t.node", "1 4 0\n1 1 2 3 9\n", "t.ele"),
                    Catch::Contains("t.ele:2: error: a node number 9 is out of range"));
  CHECK_THROWS_WITH(io::parse_vtk_legacy("# vtk DataFile Version 2.0\nt\nASCII\nDATASET POLYDATA\n", "p.vtk"),
                    Catch::Contains("p.vtk:4: error: dataset POLYDATA"));
  CHECK_THROWS_WITH(io::parse_vtk_legacy("\x01\x02garbage", "g.vtk"), Catch::Contains("g.vtk:1: error: not a VTK legacy file"));
}
