// The Abaqus / CalculiX .inp reader: what write_abaqus writes, Gmsh's
// exports (seeds made by tests/fuzz/make_seeds.py), and malformed files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "test_support.h"
#include "tetfront/check.h"
#include "tetfront/tetfront.h"

namespace io = tetfront::io;
using tetfront::Tet;
using tetfront::TetMesh;
using tetfront::Triangle;
using namespace tetfront_test;

namespace {

std::string seed(const std::string& file) {
  return read_text(std::string(TETFRONT_DATA_DIR) + "/../tests/fuzz/seeds/" + file);
}

std::string seed_path(const std::string& file) {
  return std::string(TETFRONT_DATA_DIR) + "/../tests/fuzz/seeds/" + file;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_error_of(const std::string& path) {
  try {
    io::read_checkable_mesh(path);
  } catch (const tetfront::InputError& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::string& text) {
  try {
    io::parse_abaqus(text, "e.inp");
  } catch (const tetfront::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("what tetfront writes reads back: nodes bit-exact, tets, edge nodes", "[io][abaqus]") {
  TempDir dir, scratch("s");
  REQUIRE(run_cli({"mesh", data_path("cube_h5.off"), "-o", dir.file("c.msh"), "-q"}, scratch)
              .exit_code == 0);
  const TetMesh linear = io::read_tet_mesh(dir.file("c.msh"));
  for (const TetMesh& m : {linear, tetfront::make_second_order(linear)}) {
    io::write_tet_mesh(m, dir.file("c.inp"));
    const TetMesh back = io::read_checkable_mesh(dir.file("c.inp"));
    REQUIRE(back.points.size() == m.points.size());
    CHECK(std::memcmp(back.points.data(), m.points.data(), m.points.size() * sizeof m.points[0]) == 0);
    CHECK(back.tets == m.tets);
    CHECK(back.tet_edge_nodes == m.tet_edge_nodes);
    CHECK(back.boundary.size() == m.boundary.size());  // rebuilt: the .inp has surfaces, no triangles
    CHECK(tetfront::check_tet_mesh(back, nullptr).valid());
  }
}

TEST_CASE("Gmsh's .inp, linear and second-order, reads as its .msh", "[io][abaqus][gmsh]") {
  const TetMesh msh = io::parse_gmsh(seed("gmsh/tiny41_binary.msh"), "t.msh");
  const TetMesh inp = io::parse_abaqus(seed("inp/tiny.inp"), "t.inp");
  CHECK(inp.tets == msh.tets);  // Gmsh numbers nodes 1..N in both
  CHECK(inp.boundary.size() == msh.boundary.size());  // its CPS3 triangles; lines skipped
  REQUIRE(inp.points.size() == msh.points.size());
  for (std::size_t i = 0; i < inp.points.size(); ++i)
    for (int k = 0; k < 3; ++k) CHECK(inp.points[i][k] == Approx(msh.points[i][k]).margin(1e-15));
  const TetMesh p2 = io::parse_abaqus(seed("inp/tiny_p2.inp"), "p.inp");
  CHECK(p2.tets.size() == msh.tets.size());
  CHECK(p2.tet_edge_nodes.size() == p2.tets.size());
  const tetfront::CheckReport report = tetfront::check_tet_mesh(p2, nullptr);
  CHECK(report.valid());
  const tetfront::Figure* offset = report.find_figure("edge_node_max_offset");
  REQUIRE(offset != nullptr);
  CHECK(offset->value < 1e-12);  // C3D10's order read right
}

TEST_CASE("keywords in any case, comments, sparse ids, continued lines, skipped blocks",
          "[io][abaqus]") {
  const std::string text =
      "** a comment\n*Heading\n title line\n*node, nset=all\n10, 0, 0, 0\n20, 1., 0, 0\n"
      "30, 0, 1, 0\n40, 0, 0, +1e0\n*Element, Type=T3D2, Elset=edges\n1, 10, 20\n"
      "*ELEMENT, TYPE=C3D4H, ELSET=v\n7, 10, 20,\n 30, 40\n*element, type=S3\n1, 10, 30, 20\n"
      "*NSET, NSET=n\n10, 20\n*Material, name=M\n*Elastic\n1., 0.3\n";
  const TetMesh m = io::parse_abaqus(text, "s.inp");
  CHECK(m.points.size() == 4);
  CHECK(m.points[3][2] == 1.0);
  CHECK(m.tets == std::vector<Tet>{{0, 1, 2, 3}});
  CHECK(m.boundary == std::vector<Triangle>{{0, 2, 1}});
}

TEST_CASE("malformed .inp files name the line", "[io][abaqus][errors]") {
  const std::string nodes = "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n";
  CHECK(error_of(nodes + "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 9\n") == "e.inp:7: error: unknown node 9");
  CHECK(error_of(nodes + "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3\n") ==
        "e.inp:7: error: an element of 4 nodes has 3");
  CHECK(error_of(nodes + "*ELEMENT\n1, 1, 2, 3, 4\n") == "e.inp:6: error: *ELEMENT without TYPE=");
  CHECK(error_of("*INCLUDE, INPUT=mesh.inp\n") ==
        "e.inp:1: error: *INCLUDE is not read from text in memory: read the .inp from its file");
  CHECK(error_of("*INCLUDE, INP=mesh.inp\n") == "e.inp:1: error: *INCLUDE without INPUT=");
  CHECK(error_of("*NODE\n1, 0, 0, 0\n1, 1, 0, 0\n") == "e.inp:3: error: node 1 is defined twice");
  CHECK(error_of("1, 0, 0, 0\n") == "e.inp:1: error: data outside a keyword block");
  CHECK(error_of("*NODE\n1, 0, x, 0\n") ==
        "e.inp:2: error: expected a coordinate (a number), found 'x'");
  CHECK(error_of(nodes + "*ELEMENT, TYPE=C3D4\n1, 1, 2,\n") ==
        "e.inp:7: error: a data line ends with a comma and nothing follows");
  CHECK(error_of("*HEADING\nx\n") == "e.inp:2: error: no *NODE block");
  CHECK(error_of(nodes + "*ELEMENT, TYPE=C3D10\n1, 1, 2, 3, 4, 1, 2, 3, 4, 1, 2\n"
                         "*ELEMENT, TYPE=C3D4\n2, 1, 2, 3, 4\n") ==
        "e.inp:9: error: a 4-node tet after 10-node ones");
}

TEST_CASE("*INCLUDE inserts its file's lines, nested, data of a block included",
          "[io][abaqus][include]") {
  TempDir dir;
  std::filesystem::create_directory(dir.file("sub"));
  // *NODE's data lines and a whole *ELEMENT block come from included files;
  // elems.inp includes its tets beside itself, in sub/.
  write_file(dir.file("main.inp"),
             "*HEADING\n*NODE\n*INCLUDE, INPUT=sub/nodes.inp\n"
             "*include,input=\"sub/elems.inp\"\n*ELSET, ELSET=Surface4\n2\n");
  write_file(dir.file("sub/nodes.inp"), "1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n");
  write_file(dir.file("sub/elems.inp"), "*ELEMENT, TYPE=C3D4\n*INCLUDE, INPUT=tet.dat\n"
                                        "*ELEMENT, TYPE=S3\n2, 1, 3, 2\n");
  write_file(dir.file("sub/tet.dat"), "** the tet\n1, 1, 2, 3, 4\n");
  const TetMesh m = io::read_checkable_mesh(dir.file("main.inp"));
  CHECK(m.points.size() == 4);
  CHECK(m.points[3][2] == 1.0);
  CHECK(m.tets == std::vector<Tet>{{0, 1, 2, 3}});
  CHECK(m.boundary == std::vector<Triangle>{{0, 2, 1}});
  CHECK(m.boundary_markers == std::vector<int>{4});  // from main.inp's set of an included element

  SECTION("an error in an included file names it and the line that included it") {
    write_file(dir.file("sub/tet.dat"), "1, 1, 2, 3, 9\n");
    CHECK(read_error_of(dir.file("main.inp")) ==
          dir.file("sub/tet.dat") + ":1: error: unknown node 9 (included at " +
              dir.file("sub/elems.inp") + ":2)");
  }
  SECTION("a missing file names the *INCLUDE line") {
    std::filesystem::remove(dir.file("sub/tet.dat"));
    CHECK(read_error_of(dir.file("main.inp")) ==
          dir.file("sub/elems.inp") + ":2: error: *INCLUDE, INPUT=tet.dat: " + dir.file("sub/tet.dat") +
              ": cannot open: No such file or directory (included at " + dir.file("main.inp") + ":4)");
  }
  SECTION("a file that includes itself, directly or not, is refused") {
    write_file(dir.file("sub/tet.dat"), "*INCLUDE, INPUT=elems.inp\n");
    CHECK(read_error_of(dir.file("main.inp")) ==
          dir.file("sub/tet.dat") + ":1: error: *INCLUDE of " + dir.file("sub/elems.inp") +
              " inside itself (included at " + dir.file("sub/elems.inp") + ":2)");
  }
  SECTION("includes nest at most 32 deep") {
    for (int i = 0; i < 40; ++i)
      write_file(dir.file("sub/d" + std::to_string(i) + ".inp"),
                 "*INCLUDE, INPUT=d" + std::to_string(i + 1) + ".inp\n");
    write_file(dir.file("sub/tet.dat"), "*INCLUDE, INPUT=d0.inp\n");
    CHECK(read_error_of(dir.file("main.inp")) ==
          dir.file("sub/d29.inp") + ":1: error: *INCLUDE files nest deeper than 32 (included at " +
              dir.file("sub/d28.inp") + ":1)");
  }
}

TEST_CASE("boundary markers: tetfront's surfaces, Gmsh's entity and physical sets",
          "[io][abaqus][markers]") {
  SECTION("what tetfront writes: a *SURFACE per marker, the triangles rebuilt from the tets") {
    TempDir dir, scratch("s");
    REQUIRE(run_cli({"mesh", seed_path("surface_msh/box_physicals_41.msh"), "-o", dir.file("b.msh"),
                     "-q"},
                    scratch)
                .exit_code == 0);
    TetMesh m = io::read_tet_mesh(dir.file("b.msh"));
    REQUIRE(m.boundary_markers.size() == m.boundary.size());
    m.boundary_markers[0] = -2;  // written as boundary_minus_2
    io::write_tet_mesh(m, dir.file("b.inp"));
    const TetMesh back = io::read_checkable_mesh(dir.file("b.inp"));
    REQUIRE(back.boundary_markers.size() == back.boundary.size());
    std::map<std::array<int, 3>, int> marker_of;
    for (std::size_t i = 0; i < m.boundary.size(); ++i) {
      std::array<int, 3> key = m.boundary[i];
      std::sort(key.begin(), key.end());
      marker_of[key] = m.boundary_markers[i];
    }
    for (std::size_t i = 0; i < back.boundary.size(); ++i) {
      std::array<int, 3> key = back.boundary[i];
      std::sort(key.begin(), key.end());
      CHECK(back.boundary_markers[i] == marker_of.at(key));
    }
  }
  // One tet, its four faces as triangles in two entities, one physical group.
  const std::string head =
      "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n"
      "*ELEMENT, type=C3D4, ELSET=Volume1\n1, 1, 2, 3, 4\n"
      "*ELEMENT, type=T3D2, ELSET=Line1\n9, 1, 2\n"
      "*ELEMENT, type=CPS3, ELSET=Surface1\n2, 1, 3, 2\n3, 1, 2, 4\n"
      "*ELEMENT, type=CPS3, ELSET=Surface2\n4, 2, 3, 4\n5, 1, 4, 3\n";
  SECTION("entity sets alone give the entities' numbers") {
    CHECK(io::parse_abaqus(head, "e.inp").boundary_markers == std::vector<int>{1, 1, 2, 2});
  }
  SECTION("a later set wins; a set named without a number comes after the largest") {
    const TetMesh m = io::parse_abaqus(head + "*ELSET,ELSET=PhysicalSurface7\n2, 3, \n"
                                              "*ELSET, ELSET=walls, GENERATE\n4, 5, 1\n"
                                              "*ELSET, ELSET=PhysicalLine4\n9,\n",
                                       "p.inp");
    CHECK(m.boundary_markers == std::vector<int>{7, 7, 8, 8});
  }
  SECTION("a *SURFACE of an element set's faces, and sets naming sets") {
    const TetMesh m = io::parse_abaqus(head + "*ELSET, ELSET=T\n1\n*ELSET, ELSET=U\nT\n"
                                              "*SURFACE, NAME=load_3, TYPE=ELEMENT\nU, S1\n"
                                              "*SURFACE, NAME=nodes_5, TYPE=NODE\n1, 1.0\n",
                                       "s.inp");
    CHECK(m.boundary_markers == std::vector<int>{3, 1, 2, 2});  // S1: nodes 1, 2, 3
  }
  SECTION("a long chain of sets naming sets") {
    std::string chain = head + "*ELSET, ELSET=S0\n4, 5\n";
    for (int i = 1; i <= 20000; ++i)
      chain += "*ELSET, ELSET=S" + std::to_string(i) + "\nS" + std::to_string(i - 1) + "\n";
    CHECK(io::parse_abaqus(chain, "c.inp").boundary_markers == std::vector<int>{1, 1, 20000, 20000});
  }
  SECTION("a set or surface naming what is not there names its line") {
    CHECK(error_of(head + "*ELSET, ELSET=A\n2, 77\n") == "e.inp:17: error: unknown element 77 in set A");
    CHECK(error_of(head + "*ELSET, ELSET=A\nB\n") == "e.inp:17: error: unknown element set B");
    CHECK(error_of(head + "*ELSET\n2\n") == "e.inp:16: error: *ELSET without ELSET=");
    CHECK(error_of(head + "*SURFACE, NAME=s\n1, S5\n") ==
          "e.inp:17: error: a *SURFACE line needs an element (or element set) and a face S1-S4");
    CHECK(error_of(head + "*SURFACE, NAME=s\n2, S1\n") ==
          "e.inp:17: error: a face of *SURFACE S is not on a tet");
    CHECK(error_of(head + "*ELSET, ELSET=A, GENERATE\n2, 5000000000\n") ==
          "e.inp:17: error: *ELSET, GENERATE range of set A is longer than the elements defined");
    CHECK(error_of(head + "*ELSET, ELSET=A, GENERATE\n5, 2\n") ==
          "e.inp:17: error: bad *ELSET, GENERATE range");
    // Two elements with one id (Abaqus forbids it) matter where a set names the id.
    CHECK(error_of(head + "*ELEMENT, type=T3D2\n2, 1, 2\n").empty());
    CHECK(error_of(head + "*ELEMENT, type=T3D2\n2, 1, 2\n*ELSET, ELSET=A\n2\n") ==
          "e.inp:19: error: element 2 of set A is defined twice");
  }
}
