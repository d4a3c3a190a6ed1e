// VTK legacy, TetGen, binary Gmsh and binary VTU readers: valid files, and
// truncated or garbage variants of each checked format rejected with
// FILE:LINE (FILE:byte N in binary Gmsh data), never a crash. The binary
// seeds are made by tests/fuzz/make_seeds.py (Gmsh, meshio).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "test_support.h"
#include "tetfront/check.h"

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

TEST_CASE("VTK legacy cell data: the triangles' boundary_marker or gmsh:physical") {
  const std::string head =
      "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
      "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 5 21\n4 0 1 2 3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
      "CELL_TYPES 5\n10\n5\n5\n5\n5\n";
  SECTION("SCALARS boundary_marker, as tetfront writes it") {
    const TetMesh m = io::parse_vtk_legacy(
        head + "CELL_DATA 5\nSCALARS boundary_marker int 1\nLOOKUP_TABLE default\n0\n7\n7\n9\n9\n",
        "m.vtk");
    CHECK(m.boundary_markers == std::vector<int>{7, 7, 9, 9});
  }
  SECTION("meshio's FIELD arrays of a Gmsh file: gmsh:physical; point data after is ignored") {
    const TetMesh m = io::parse_vtk_legacy(
        head + "CELL_DATA 5\nFIELD FieldData 2\ngmsh:geometrical 1 5 int\n1 2 3 4 5\n"
               "gmsh:physical 1 5 int\n2 7 7 9 9\nPOINT_DATA 4\nSCALARS p float\n"
               "LOOKUP_TABLE default\n0 0 0 0\n",
        "f.vtk");
    CHECK(m.boundary_markers == std::vector<int>{7, 7, 9, 9});
  }
  SECTION("a 3-component array before the markers is read past") {
    const TetMesh m = io::parse_vtk_legacy(
        head + "CELL_DATA 5\nSCALARS v float 3\nLOOKUP_TABLE default\n"
               "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"
               "SCALARS boundary_marker int\nLOOKUP_TABLE default\n0 4 4 5 5\n",
        "v.vtk");
    CHECK(m.boundary_markers == std::vector<int>{4, 4, 5, 5});
  }
  SECTION("no markers without such an array; a fractional marker names its line") {
    CHECK(io::parse_vtk_legacy(head + "CELL_DATA 5\nSCALARS q double 1\nLOOKUP_TABLE default\n"
                                      "0 1 2 3 4\n",
                               "q.vtk")
              .boundary_markers.empty());
    CHECK_THROWS_WITH(io::parse_vtk_legacy(head + "CELL_DATA 5\nSCALARS boundary_marker float\n"
                                                  "LOOKUP_TABLE default\n0 1 2.5 3 4\n",
                                           "b.vtk"),
                      "b.vtk:22: error: boundary_marker of cell 2 is not an integer marker");
    CHECK_THROWS_WITH(io::parse_vtk_legacy(head + "CELL_DATA 4\n", "c.vtk"),
                      Catch::Contains("CELL_DATA's count is not the number of cells, 5"));
  }
}

TEST_CASE("VTK 5.1 legacy (OFFSETS and CONNECTIVITY) reads as the older layout") {
  // meshio's 5.1 writes of the Gmsh cube of the .msh seeds.
  const TetMesh msh = io::parse_gmsh(seed("gmsh/tiny41_binary.msh"), "c.msh");
  for (const char* file : {"vtk/tiny_v51_ascii.vtk", "vtk/tiny_v51_binary.vtk"}) {
    CAPTURE(file);
    const TetMesh vtk = io::parse_vtk_legacy(seed(file), "c.vtk");
    CHECK(vtk.points == msh.points);
    CHECK(vtk.tets == msh.tets);
    CHECK(vtk.boundary == msh.boundary);
  }
  const std::string v51 =
      "# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
      "0 0 0 1 0 0 0 1 0 0 0 1\nMETADATA\nINFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\n"
      "DATA 2 0 1\n\nCELLS 3 7\nOFFSETS vtktypeint64\n0 4 7\nCONNECTIVITY vtktypeint64\n"
      "0 1 2 3 0 2 1\nCELL_TYPES 2\n10\n5\n";
  const TetMesh t = io::parse_vtk_legacy(v51, "t.vtk");
  CHECK(t.tets == std::vector<Tet>{{0, 1, 2, 3}});
  CHECK(t.boundary == std::vector<Triangle>{{0, 2, 1}});
  std::string bad = v51;
  bad.replace(bad.find("0 4 7"), 5, "0 5 7");  // a tet of 5 and a triangle of 2 points
  CHECK_THROWS_WITH(io::parse_vtk_legacy(bad, "b.vtk"), Catch::StartsWith("b.vtk:") &&
                                                           Catch::Contains("is not supported"));
  bad = v51;
  bad.replace(bad.find("0 4 7"), 5, "0 4 6");
  CHECK_THROWS_WITH(io::parse_vtk_legacy(bad, "b.vtk"),
                    "b.vtk:14: error: OFFSETS must run from 0 to the CONNECTIVITY's size 7");
  bad = v51;
  bad.replace(bad.find("vtktypeint64\n0 4"), 12, "vtktypefloat");
  CHECK_THROWS_WITH(io::parse_vtk_legacy(bad, "b.vtk"),
                    Catch::Contains("OFFSETS type vtktypefloat is not supported"));
}

TEST_CASE("Gmsh's second-order cube reads the same from every format") {
  // Gmsh's -order 2 of the linear seeds' cube; meshio wrote the .vtu, and
  // make_seeds.py the TetGen files in tetgen -o2's layout.
  const TetMesh linear = io::parse_gmsh(seed("gmsh/tiny41_binary.msh"), "l.msh");
  const std::string tetgen = seed("tetgen/tiny_p2_with_face");
  const std::size_t a = tetgen.find('\0'), b = tetgen.find('\0', a + 1);
  const std::vector<TetMesh> meshes = {
      io::parse_gmsh(seed("gmsh/tiny41_p2_binary.msh"), "a.msh"),
      io::parse_gmsh(seed("gmsh/tiny22_p2_binary.msh"), "b.msh"),
      io::parse_gmsh(seed("gmsh/tiny41_p2.msh"), "c.msh"),
      io::parse_vtk_legacy(seed("vtk/tiny_p2.vtk"), "d.vtk"),
      io::parse_vtu(seed("vtu/tiny_p2.vtu"), "e.vtu"),
      io::parse_tetgen(tetgen.substr(0, a), "f.node", tetgen.substr(a + 1, b - a - 1), "f.ele",
                       tetgen.substr(b + 1), "f.face")};
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    CAPTURE(i);
    const TetMesh& m = meshes[i];
    CHECK(m.tets.size() == linear.tets.size());  // Gmsh renumbered the nodes
    CHECK(m.tets == meshes[0].tets);
    CHECK(m.tet_edge_nodes == meshes[0].tet_edge_nodes);
    CHECK(m.boundary_edge_nodes.size() == m.boundary.size());
    const tetfront::CheckReport report = tetfront::check_tet_mesh(m, nullptr);
    CHECK(report.valid());
    const tetfront::Figure* nodes = report.find_figure("edge_nodes");
    const tetfront::Figure* offset = report.find_figure("edge_node_max_offset");
    REQUIRE(nodes != nullptr);
    REQUIRE(offset != nullptr);
    CHECK(nodes->value == 158);
    CHECK(offset->value < 1e-11);  // ASCII's 16 digits
  }
}

namespace {

const std::pair<const char*, const char*> kSeeds[] = {
    {"vtk", "vtk/tiny_ascii.vtk"},          {"vtk", "vtk/tiny_binary.vtk"},
    {"mesh", "medit/tiny.mesh"},            {"msh", "gmsh/tiny41.msh"},
    {"msh", "gmsh/tiny22.msh"},             {"msh", "gmsh/tiny41_binary.msh"},
    {"msh", "gmsh/tiny22_binary.msh"},      {"vtu", "vtu/tiny.vtu"},
    {"vtu", "vtu/tiny_base64.vtu"},         {"vtu", "vtu/tiny_appended_raw.vtu"},
    {"vtu", "vtu/tiny_appended_base64.vtu"}, {"msh", "gmsh/tiny41_p2.msh"},
    {"msh", "gmsh/tiny22_p2_binary.msh"},   {"vtk", "vtk/tiny_p2.vtk"},
    {"vtu", "vtu/tiny_p2.vtu"},             {"vtk", "vtk/tiny_v51_ascii.vtk"},
    {"vtk", "vtk/tiny_v51_binary.vtk"}};

// Parses `bytes` as `format`; an InputError must name the file and say error.
void parse_or_reject(const std::string& format, const std::string& bytes) {
  try {
    if (format == "vtk") io::parse_vtk_legacy(bytes, "x.vtk");
    else if (format == "mesh") io::parse_medit(bytes, "x.mesh");
    else if (format == "vtu") io::parse_vtu(bytes, "x.vtu");
    else io::parse_gmsh(bytes, "x.msh");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).rfind("x.", 0) == 0);
    CHECK(std::string(e.what()).find("error:") != std::string::npos);
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("every truncation of each format is rejected with FILE:LINE or read") {
  for (const auto& [format, file] : kSeeds) {
    const std::string text = seed(file);
    for (std::size_t cut = 0; cut < text.size(); cut += 7) {
      INFO(file << " cut at " << cut);
      parse_or_reject(format, text.substr(0, cut));
    }
  }
}

TEST_CASE("every overwritten byte of each format is rejected or read") {
  for (const auto& [format, file] : kSeeds) {
    const std::string text = seed(file);
    for (std::size_t at = 0; at < text.size(); at += 5)
      for (const char garbage : {'\xff', '\0', '9', '<'}) {
        std::string changed = text;
        changed[at] = garbage;
        INFO(file << " byte " << at << " set to " << int(garbage));
        parse_or_reject(format, changed);
      }
  }
}

namespace {

bool near(const Point3& a, const Point3& b) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k] - b[k]) > 1e-15 * std::max(1.0, std::abs(a[k]))) return false;
  return true;
}

}  // namespace

TEST_CASE("binary .msh 2.2 and 4.1 read the mesh of their ASCII twins") {
  for (const char* version : {"22", "41"}) {
    INFO("version " << version);
    const std::string stem = std::string("gmsh/tiny") + version + "_binary";
    const TetMesh binary = io::parse_gmsh(seed(stem + ".msh"), "b.msh");
    const TetMesh ascii = io::parse_gmsh(seed(stem + "_twin.msh"), "a.msh");
    CHECK(binary.tets.size() == 83);
    CHECK(binary.tets == ascii.tets);
    CHECK(binary.boundary == ascii.boundary);
    REQUIRE(binary.points.size() == ascii.points.size());
    // Gmsh's ASCII prints 16 digits: equal to an ulp or so.
    CHECK(std::equal(binary.points.begin(), binary.points.end(), ascii.points.begin(), near));
  }
  // The two binary versions hold the same doubles.
  CHECK(io::parse_gmsh(seed("gmsh/tiny22_binary.msh"), "b.msh").points ==
        io::parse_gmsh(seed("gmsh/tiny41_binary.msh"), "b.msh").points);
}

TEST_CASE("base64 and appended .vtu read the doubles of the binary .msh they were made from") {
  const TetMesh source = io::parse_gmsh(seed("gmsh/tiny41_binary.msh"), "b.msh");
  for (const char* file : {"vtu/tiny_base64.vtu", "vtu/tiny_appended_raw.vtu", "vtu/tiny_appended_base64.vtu"}) {
    INFO(file);
    const TetMesh vtu = io::parse_vtu(seed(file), "v.vtu");
    CHECK(vtu.points == source.points);
    CHECK(vtu.tets == source.tets);
  }
  const TetMesh ascii = io::parse_vtu(seed("vtu/tiny_base64_twin.vtu"), "a.vtu");
  CHECK(ascii.tets == source.tets);
}

TEST_CASE("malformed binary .msh and .vtu name the byte or line") {
  const std::string msh = seed("gmsh/tiny41_binary.msh");
  CHECK_THROWS_WITH(io::parse_gmsh(msh.substr(0, msh.find("$Nodes") + 40), "t.msh"),
                    Catch::Matches("t\\.msh:byte [0-9]+: error: .*truncated.*"));
  const std::string vtu = seed("vtu/tiny_base64.vtu");
  std::string compressed = vtu;
  compressed.replace(compressed.find("byte_order"), 0, "compressor=\"vtkZLibDataCompressor\" ");
  // Uncompressed data declared compressed: its byte count read as a block header.
  CHECK_THROWS_WITH(io::parse_vtu(compressed, "c.vtu"),
                    Catch::Matches("c\\.vtu:[0-9]+: error: compressed .*"));
  std::string bad_char = vtu;
  bad_char[bad_char.find("format=\"binary\">") + 20] = '*';
  CHECK_THROWS_WITH(io::parse_vtu(bad_char, "b.vtu"), Catch::Contains("b.vtu:7: error: bad base64 character '*'"));
}

TEST_CASE("a TetGen .face gives the boundary, and a bad one names its line") {
  const TetMesh mesh = io::parse_tetgen(kNode, "t.node", kEle, "t.ele", "1 1\n1 1 3 2 -1\n", "t.face");
  CHECK(mesh.boundary == std::vector<Triangle>{{0, 2, 1}});
  CHECK_THROWS_WITH(io::parse_tetgen(kNode, "t.node", kEle, "t.ele", "2 0\n1 1 3 2\n2 1 3 7\n", "t.face"),
                    Catch::Contains("t.face:3: error: a node number 7 is out of range"));
  CHECK_THROWS_WITH(io::parse_tetgen(kNode, "t.node", kEle, "t.ele", "2 0\n1 1 3 2\n", "t.face"),
                    Catch::Contains("t.face:3: error: unexpected end of file, expected a face number"));
}

TEST_CASE("malformed TetGen and VTK name the file and line") {
  CHECK_THROWS_WITH(io::parse_tetgen(kNode, "t.node", "1 4 0\n1 1 2 3 9\n", "t.ele"),
                    Catch::Contains("t.ele:2: error: a node number 9 is out of range"));
  CHECK_THROWS_WITH(io::parse_vtk_legacy("# vtk DataFile Version 2.0\nt\nASCII\nDATASET POLYDATA\n", "p.vtk"),
                    Catch::Contains("p.vtk:4: error: dataset POLYDATA"));
  CHECK_THROWS_WITH(io::parse_vtk_legacy("\x01\x02garbage", "g.vtk"), Catch::Contains("g.vtk:1: error: not a VTK legacy file"));
}
