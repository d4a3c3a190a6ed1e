#include "io/tet_mesh_io.h"

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/read_tet_formats.h"
#include "quality/tet_metrics.h"
#include "test_support.h"

namespace fs = std::filesystem;
namespace io = tetfront::io;
using tetfront::InputError;
using tetfront::Tet;
using tetfront::TetMesh;

using namespace tetfront_test;

namespace {

// Coordinates that a careless writer would not read back exactly.
TetMesh tricky_mesh() {
  TetMesh m;
  m.points = {{0.1, 1.0 / 3.0, 1e-300},
              {-0.0, 1e7 + 0.1, -2.0 / 3.0},
              {5e-324, 1.7976931348623157e308, -1e-310},
              {123456789.123456789, -0.1, 0.30000000000000004},
              {1.0, 2.0, 3.0},
              {-4.5, 6.02214076e23, 2.220446049250313e-16}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}};
  m.boundary = {{0, 2, 1}, {0, 1, 3}, {5, 4, 3}};
  m.tet_stage = {1, 2, 1};
  return m;
}

TetMesh cube_six_tets() {
  TetMesh m;
  for (int v = 0; v < 8; ++v) m.points.push_back({double(v & 1), double((v >> 1) & 1), double(v >> 2)});
  m.tets = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  return m;
}

tetfront::Point point(const TetMesh& m, int v) {
  return tetfront::Point(m.points[v][0], m.points[v][1], m.points[v][2]);
}

bool same_bits(const std::vector<tetfront::Point3>& a, const std::vector<tetfront::Point3>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The message of the InputError that `parse` throws on `text`, or "" if none.
template <class Parse>
std::string error_of(Parse parse, const std::string& text, const std::string& name) {
  try {
    parse(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void check_error(const std::string& message, const std::string& prefix) {
  CAPTURE(message);
  CHECK(message.rfind(prefix, 0) == 0);
  CHECK(message.find('\n') == std::string::npos);
}

const char* const kExtensions[] = {".mesh", ".msh", ".vtu"};

}  // namespace

TEST_CASE("every format round-trips coordinates bit-exact and indices unchanged", "[io]") {
  TempDir dir;
  const TetMesh m = tricky_mesh();
  for (const char* ext : kExtensions) {
    CAPTURE(ext);
    const std::string path = dir.file(std::string("mesh") + ext);
    io::write_tet_mesh(m, path);
    const TetMesh back = io::read_tet_mesh(path);
    CHECK(same_bits(back.points, m.points));
    CHECK(std::signbit(back.points[1][0]));  // -0.0 stays negative
    CHECK(back.tets == m.tets);
    if (std::string(ext) == ".vtu") {
      CHECK(back.tet_stage == m.tet_stage);
      CHECK(back.boundary.size() == 8);  // rebuilt: 12 tet faces, 2 shared
    } else {
      CHECK(back.boundary == m.boundary);
      CHECK(back.tet_stage.empty());
    }
  }
  CHECK(dir.entries() == std::vector<std::string>{"mesh.mesh", "mesh.msh", "mesh.vtu"});
}

TEST_CASE("the .vtk and TetGen writers round-trip through the readers of check", "[io]") {
  TempDir dir;
  const TetMesh m = tricky_mesh();
  for (const char* name : {"m.vtk", "t.ele", "u.NODE"}) {
    CAPTURE(name);
    const std::string path = dir.file(name);
    io::write_tet_mesh(m, path);
    const TetMesh back = io::read_checkable_mesh(path);
    CHECK(same_bits(back.points, m.points));
    CHECK(std::signbit(back.points[1][0]));
    CHECK(back.tets == m.tets);
    CHECK(back.boundary == m.boundary);  // the .vtk's triangles, the .face
  }
  // TetGen's three files, named after the one asked for, in its letter case.
  CHECK(dir.entries() ==
        std::vector<std::string>{"m.vtk", "t.ele", "t.face", "t.node", "u.ELE", "u.FACE", "u.NODE"});
  CHECK(slurp(dir.file("t.node")).rfind("6 3 0 0\n1 0.10000000000000001 ", 0) == 0);
  CHECK(slurp(dir.file("t.face")).rfind("3 1\n1 1 3 2 1\n", 0) == 0);
}

TEST_CASE("a UTF-8 byte order mark before any text format is skipped", "[io]") {
  TempDir dir;
  const TetMesh m = tricky_mesh();
  for (const char* name : {"m.mesh", "m.msh", "m.vtu", "m.vtk", "t.ele"}) {
    CAPTURE(name);
    const std::string path = dir.file(name);
    io::write_tet_mesh(m, path);
    for (const std::string& file : {path, dir.file("t.node"), dir.file("t.face")}) {
      if (std::string(name) != "t.ele" && file != path) continue;
      spit(file, "\xEF\xBB\xBF" + slurp(file));
    }
    const TetMesh back = io::read_checkable_mesh(path);
    CHECK(same_bits(back.points, m.points));
    CHECK(back.tets == m.tets);
    if (std::string(name) != "m.vtu") CHECK(back.boundary == m.boundary);  // .vtu: tets only
  }
}

TEST_CASE("TetGen's files appear all three or none", "[io]") {
  TempDir dir;
  CHECK_THROWS_AS(io::write_tet_mesh(tricky_mesh(), dir.file("missing/t.ele")), std::runtime_error);
  CHECK(dir.entries().empty());
  // t.ele cannot be replaced (a directory that is not empty): t.node, renamed
  // first, is taken back, and no temporary file stays.
  fs::create_directories(dir.file("t.ele/inside"));
  CHECK_THROWS_AS(io::write_tet_mesh(tricky_mesh(), dir.file("t.node")), std::runtime_error);
  CHECK(dir.entries() == std::vector<std::string>{"t.ele"});
}

TEST_CASE("writing twice gives the same bytes; rewriting replaces the file", "[io]") {
  TempDir dir;
  for (const char* ext : kExtensions) {
    const std::string a = dir.file(std::string("a") + ext), b = dir.file(std::string("b") + ext);
    io::write_tet_mesh(tricky_mesh(), a);
    io::write_tet_mesh(cube_six_tets(), b);
    io::write_tet_mesh(tricky_mesh(), b);
    CHECK(slurp(a) == slurp(b));
  }
}

TEST_CASE("a mesh without triangles gets its outward boundary rebuilt", "[io]") {
  TempDir dir;
  const TetMesh cube = cube_six_tets();
  for (const Tet& t : cube.tets)
    REQUIRE(tetfront::quality::signed_volume(point(cube, t[0]), point(cube, t[1]),
                                             point(cube, t[2]), point(cube, t[3])) > 0);
  for (const char* ext : kExtensions) {
    CAPTURE(ext);
    const std::string path = dir.file(std::string("cube") + ext);
    io::write_tet_mesh(cube, path);
    const TetMesh back = io::read_tet_mesh(path);
    CHECK(back.tets == cube.tets);
    CHECK(back.tet_stage.empty());  // all stages 0 in the .vtu
    REQUIRE(back.boundary.size() == 12);
    const tetfront::Point center(0.5, 0.5, 0.5);
    for (const auto& f : back.boundary)
      CHECK(CGAL::orientation(point(back, f[0]), point(back, f[1]), point(back, f[2]), center) ==
            CGAL::NEGATIVE);
  }
}

TEST_CASE("an empty mesh round-trips", "[io]") {
  TempDir dir;
  for (const char* ext : kExtensions) {
    const std::string path = dir.file(std::string("empty") + ext);
    io::write_tet_mesh(TetMesh{}, path);
    const TetMesh back = io::read_tet_mesh(path);
    CHECK(back.points.empty());
    CHECK(back.tets.empty());
    CHECK(back.boundary.empty());
  }
}

TEST_CASE("the files have the layout their formats require", "[io]") {
  TempDir dir;
  const TetMesh m = tricky_mesh();
  io::write_medit(m, dir.file("m.mesh"));
  io::write_gmsh(m, dir.file("m.msh"));
  io::write_vtu(m, dir.file("m.vtu"));
  const std::string medit = slurp(dir.file("m.mesh"));
  CHECK(medit.rfind("MeshVersionFormatted 2\nDimension 3\nVertices\n6\n0.10000000000000001 "
                    "0.33333333333333331 1e-300 0\n", 0) == 0);
  CHECK(medit.find("Triangles\n3\n1 3 2 1\n") != std::string::npos);   // 1-based, ref 1
  CHECK(medit.find("Tetrahedra\n3\n1 2 3 4 1\n") != std::string::npos);
  CHECK(medit.substr(medit.size() - 4) == "End\n");
  const std::string gmsh = slurp(dir.file("m.msh"));
  CHECK(gmsh.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0) == 0);
  CHECK(gmsh.find("$Nodes\n1 6 1 6\n3 1 0 6\n1\n2\n") != std::string::npos);
  CHECK(gmsh.find("$Elements\n2 6 1 6\n2 1 2 3\n1 1 3 2\n") != std::string::npos);
  CHECK(gmsh.find("3 1 4 3\n4 1 2 3 4\n") != std::string::npos);
  const std::string vtu = slurp(dir.file("m.vtu"));
  CHECK(vtu.find("<Piece NumberOfPoints=\"6\" NumberOfCells=\"3\">") != std::string::npos);
  CHECK(vtu.find("Name=\"connectivity\" format=\"ascii\">\n0 1 2 3\n") != std::string::npos);
  CHECK(vtu.find("Name=\"offsets\" format=\"ascii\">\n4\n8\n12\n") != std::string::npos);
  for (const char* name : {"sigma_min", "rho", "eta", "min_dihedral"})
    CHECK(vtu.find(std::string("type=\"Float64\" Name=\"") + name + "\"") != std::string::npos);
  CHECK(vtu.find("type=\"Int32\" Name=\"stage\" format=\"ascii\">\n1\n2\n1\n") != std::string::npos);
}

TEST_CASE("the .vtu cell data are the tets' quality", "[io]") {
  TempDir dir;
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  io::write_vtu(m, dir.file("corner.vtu"));
  const std::string vtu = slurp(dir.file("corner.vtu"));
  auto value_of = [&](const std::string& name) {
    const std::size_t at = vtu.find("Name=\"" + name + "\"");
    REQUIRE(at != std::string::npos);
    return std::stod(vtu.substr(vtu.find('>', at) + 1));
  };
  CHECK(value_of("rho") == Approx(std::sqrt(3.0) - 1));
  CHECK(value_of("eta") == Approx(0.8399473666));
  CHECK(value_of("min_dihedral") == Approx(54.7356103));
  CHECK(value_of("stage") == 0);
}

TEST_CASE("Medit: keywords in any case, comments, skipped sections", "[io][medit]") {
  const std::string text =
      "# a comment line\n"
      "meshversionformatted 1 # trailing comment\n"
      "DIMENSION\n3\n"
      "vertices\n4\n"
      "0 0 0 7\n1 0 0 7\n0 1 0 7\n+0 0 1e0 7\n"
      "Edges\n1\n1 2 0\n"
      "Corners 1 1\n"
      "TETRAHEDRA\n1\n1 2 3 4 0\n"
      "end\n"
      "anything after End is ignored\n";
  const TetMesh m = io::parse_medit(text, "x.mesh");
  CHECK(m.points.size() == 4);
  CHECK(m.points[3][2] == 1.0);
  CHECK(m.tets == std::vector<tetfront::Tet>{{0, 1, 2, 3}});
  CHECK(m.boundary.size() == 4);
}

TEST_CASE("Gmsh 2.2 and 4.1 with sparse tags, points and lines", "[io][gmsh]") {
  const std::string v2 =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n1\n3 1 \"a b\"\n$EndPhysicalNames\n"
      "$Nodes\n4\n10 0 0 0\n20 1 0 0\n30 0 1 0\n40 0 0 1\n$EndNodes\n"
      "$Elements\n4\n"
      "1 15 2 0 1 10\n"
      "2 1 2 0 1 10 20\n"
      "3 2 2 0 1 10 30 20\n"
      "4 4 2 1 1 10 20 30 40\n"
      "$EndElements\n";
  TetMesh m = io::parse_gmsh(v2, "v2.msh");
  CHECK(m.points.size() == 4);
  CHECK(m.tets == std::vector<tetfront::Tet>{{0, 1, 2, 3}});
  CHECK(m.boundary == std::vector<tetfront::Triangle>{{0, 2, 1}});

  const std::string v41 =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Entities\n1 0 0 1\n1 0 0 0 0\n1 0 0 0 1 1 1 0 0\n$EndEntities\n"
      "$Nodes\n2 4 5 8\n"
      "0 1 0 1\n5\n0 0 0\n"
      "2 1 1 3\n6\n7\n8\n1 0 0 0.5 0.5\n0 1 0 0.5 0.5\n0 0 1 0.5 0.5\n"
      "$EndNodes\n"
      "$Elements\n2 2 1 2\n"
      "0 1 15 1\n1 5\n"
      "3 1 4 1\n2 5 6 7 8\n"
      "$EndElements\n"
      "$NodeData\n1\n\"x\"\n$EndNodeData\n";
  m = io::parse_gmsh(v41, "v41.msh");
  CHECK(m.points.size() == 4);
  CHECK(m.points[1] == tetfront::Point3{1, 0, 0});
  CHECK(m.tets == std::vector<tetfront::Tet>{{0, 1, 2, 3}});
  CHECK(m.boundary.size() == 4);
}

TEST_CASE("malformed Medit files name the line", "[io][medit][errors]") {
  const std::string head = "MeshVersionFormatted 2\nDimension 3\n";
  const std::string four = "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";  // lines 3-8
  auto parse = io::parse_medit;
  check_error(error_of(parse, head + "Vertices\n2\n0 0 0 0\n1 x 0 0\n", "b.mesh"), "b.mesh:6: error:");
  check_error(error_of(parse, head + four + "Tetrahedra\n1\n1 2 3 9 1\n", "b.mesh"), "b.mesh:11: error:");
  check_error(error_of(parse, head + four + "Tetrahedra\n1\n0 2 3 4 1\n", "b.mesh"), "b.mesh:11: error:");
  check_error(error_of(parse, head + four + "Tetrahedra\n2\n1 2 3 4 1\n", "b.mesh"), "b.mesh:11: error:");
  check_error(error_of(parse, head + "Vertices\n5\n0 0 0 0\n", "b.mesh"), "b.mesh:5: error:");
  check_error(error_of(parse, "Foo\n", "b.mesh"), "b.mesh:1: error:");
  check_error(error_of(parse, "\n\nDimension 2\n", "b.mesh"), "b.mesh:3: error:");
  check_error(error_of(parse, head + "Vertices\n1\nnan 0 0 0\n", "b.mesh"), "b.mesh:5: error:");
  check_error(error_of(parse, head + "Vertices\n1\n1e999 0 0 0\n", "b.mesh"), "b.mesh:5: error:");
  check_error(error_of(parse, head + "Vertices\n-1\n", "b.mesh"), "b.mesh:4: error:");
  check_error(error_of(parse, head + "Hexahedra\n0\n", "b.mesh"), "b.mesh:3: error:");
  check_error(error_of(parse, head + four + four, "b.mesh"), "b.mesh:9: error:");
  // A huge claimed count reserves nothing and fails at the end of the file.
  check_error(error_of(parse, head + "Vertices\n2000000000\n0 0 0 0\n", "b.mesh"), "b.mesh:5: error:");
  check_error(error_of(parse, head + "Vertices\n99999999999999999999\n", "b.mesh"), "b.mesh:4: error:");
}

TEST_CASE("malformed Gmsh files name the line", "[io][gmsh][errors]") {
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string nodes = "$Nodes\n1 2 1 2\n3 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n";  // 4-11
  auto parse = io::parse_gmsh;
  check_error(error_of(parse, "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "b.msh"), "b.msh:2: error:");
  check_error(error_of(parse, "$MeshFormat\n4.1 1 8\n", "b.msh"), "b.msh:2: error:");
  check_error(error_of(parse, "hello\n", "b.msh"), "b.msh:1: error:");
  check_error(error_of(parse, head + "$Elements\n0 0 0 0\n$EndElements\n", "b.msh"), "b.msh:4: error:");
  check_error(error_of(parse, head + nodes + "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n",
                       "b.msh"), "b.msh:15: error:");  // unknown node tag 3
  check_error(error_of(parse, head + nodes + "$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 1 2 1 2 1 2\n",
                       "b.msh"), "b.msh:15: error:");  // hexahedra are not read
  check_error(error_of(parse, head + "$Nodes\n1 2 1 2\n3 1 0 2\n1\n1\n0 0 0\n1 0 0\n$EndNodes\n"
                       "$Elements\n0 0 0 0\n$EndElements\n", "b.msh"), "b.msh:4: error:");  // duplicate tag
  check_error(error_of(parse, head + "$Nodes\n1 2 1 2\n3 1 0 2\n1\n2\n0 0 0\n1 0 0\n", "b.msh"),
              "b.msh:10: error:");
  check_error(error_of(parse, head + "$Nodes\n1 3 1 2\n3 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n",
                       "b.msh"), "b.msh:10: error:");  // declared 3 nodes, has 2
  check_error(error_of(parse, head + "$Comments\nno end\n", "b.msh"), "b.msh:4: error:");
}

TEST_CASE("malformed .vtu files name the line", "[io][vtu][errors]") {
  auto vtu = [](const std::string& connectivity, const std::string& types,
                const std::string& format = "ascii") {
    return "<?xml version=\"1.0\"?>\n"                                             // 1
           "<VTKFile type=\"UnstructuredGrid\">\n"                                 // 2
           "<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"  // 3-4
           "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"" +  // 5-6
           format + "\">\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n</DataArray>\n</Points>\n"  // 7-12
           "<Cells>\n"                                                             // 13
           "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" +   // 14
           connectivity + "\n</DataArray>\n"                                       // 15-16
           "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n4\n</DataArray>\n"  // 17-19
           "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n" + types +  // 20-21
           "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  };
  auto parse = io::parse_vtu;
  REQUIRE(io::parse_vtu(vtu("0 1 2 3", "10"), "ok.vtu").tets.size() == 1);
  check_error(error_of(parse, vtu("0 1 2 3", "10", "binary"), "b.vtu"), "b.vtu:6: error:");
  check_error(error_of(parse, vtu("0 1 2 4", "10"), "b.vtu"), "b.vtu:15: error:");
  check_error(error_of(parse, vtu("0 1 2 x", "10"), "b.vtu"), "b.vtu:15: error:");
  check_error(error_of(parse, vtu("0 1 2 3", "12"), "b.vtu"), "b.vtu:17: error:");
  check_error(error_of(parse, vtu("0 1 2", "10"), "b.vtu"), "b.vtu:17: error:");
  check_error(error_of(parse, "<VTKFile type=\"PolyData\">\n</VTKFile>\n", "b.vtu"), "b.vtu:1: error:");
  check_error(error_of(parse, "not xml at all\n", "b.vtu"), "b.vtu:1: error:");
  check_error(error_of(parse, "<VTKFile type=\"UnstructuredGrid\">\n<Piece\n", "b.vtu"), "b.vtu:2: error:");
}

TEST_CASE("garbage and truncated files throw InputError, never crash", "[io][errors]") {
  TempDir dir;
  TetMesh m = tricky_mesh();
  std::mt19937 random(12345);
  for (const char* ext : kExtensions) {
    CAPTURE(ext);
    const std::string path = dir.file(std::string("t") + ext);
    io::write_tet_mesh(m, path);
    const std::string good = slurp(path);
    const std::string name = std::string("g") + ext;
    auto parse = [&](const std::string& text) {
      const std::string e = std::string(ext);
      if (e == ".mesh") return io::parse_medit(text, name);
      if (e == ".msh") return io::parse_gmsh(text, name);
      return io::parse_vtu(text, name);
    };
    int errors = 0;
    for (std::size_t cut = 0; cut < good.size(); cut += 7) {
      try {
        parse(good.substr(0, cut));
      } catch (const InputError& e) {
        ++errors;
        CHECK(std::string(e.what()).rfind(name + ":", 0) == 0);
      }
    }
    CHECK(errors > 0);
    for (int trial = 0; trial < 300; ++trial) {
      std::string text = good;
      for (int k = 0; k < 3; ++k) text[random() % text.size()] = static_cast<char>(random() % 256);
      // Parsing or an InputError are both fine; anything else fails the test.
      try {
        parse(text);
      } catch (const InputError&) {
      }
    }
    std::string noise(4096, '\0');
    for (char& c : noise) c = static_cast<char>(random() % 256);
    CHECK_THROWS_AS(parse(noise), InputError);
  }
}

TEST_CASE("a failed write leaves no file", "[io][atomic]") {
  TempDir dir;
  const std::string missing = dir.file("no/such/dir/out.mesh");
  try {
    io::write_tet_mesh(tricky_mesh(), missing);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(missing) != std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir.path / "no"));
  CHECK(dir.entries().empty());

  // An invalid mesh is refused before anything is written; the old file stays.
  const std::string existing = dir.file("keep.msh");
  io::write_tet_mesh(tricky_mesh(), existing);
  const std::string before = slurp(existing);
  TetMesh bad = tricky_mesh();
  bad.tets.push_back({0, 1, 2, 6});
  CHECK_THROWS_AS(io::write_tet_mesh(bad, existing), std::runtime_error);
  bad = tricky_mesh();
  bad.points[0][0] = NAN;
  CHECK_THROWS_AS(io::write_tet_mesh(bad, existing), std::runtime_error);
  bad = tricky_mesh();
  bad.tet_stage.pop_back();
  CHECK_THROWS_AS(io::write_tet_mesh(bad, existing), std::runtime_error);
  CHECK(slurp(existing) == before);

  // The rename onto a directory fails: the temporary file is removed.
  fs::create_directory(dir.path / "taken.vtu");
  fs::create_directory(dir.path / "taken.vtu" / "inside");
  CHECK_THROWS_AS(io::write_tet_mesh(tricky_mesh(), dir.file("taken.vtu")), std::runtime_error);
  CHECK(dir.entries() == std::vector<std::string>{"keep.msh", "taken.vtu"});

  CHECK_THROWS_AS(io::write_tet_mesh(tricky_mesh(), dir.file("x.off")), std::runtime_error);
  CHECK(dir.entries() == std::vector<std::string>{"keep.msh", "taken.vtu"});
}

TEST_CASE("reading: dispatch by extension and unreadable paths", "[io]") {
  TempDir dir;
  CHECK(io::is_tet_mesh_extension("a.mesh"));
  CHECK(io::is_tet_mesh_extension("dir.v1/a.MSH"));
  CHECK(io::is_tet_mesh_extension("a.Vtu"));
  CHECK_FALSE(io::is_tet_mesh_extension("a.off"));
  CHECK_FALSE(io::is_tet_mesh_extension("mesh"));
  CHECK_FALSE(io::is_tet_mesh_extension("a.mesh.gz"));

  io::write_tet_mesh(cube_six_tets(), dir.file("upper.MESH"));
  CHECK(io::read_tet_mesh(dir.file("upper.MESH")).tets.size() == 6);
  check_error(error_of([](const std::string&, const std::string& p) { return io::read_tet_mesh(p); },
                       "", dir.file("absent.mesh")),
              dir.file("absent.mesh") + ": error:");
  fs::create_directory(dir.path / "folder.msh");
  CHECK_THROWS_AS(io::read_tet_mesh(dir.file("folder.msh")), InputError);
  spit(dir.file("a.stl"), "solid");
  CHECK_THROWS_AS(io::read_tet_mesh(dir.file("a.stl")), InputError);
}

TEST_CASE("boundary markers are written and read back in every format that has them",
          "[io][markers]") {
  TempDir dir;
  io::write_tet_mesh(cube_six_tets(), dir.file("cube.mesh"));
  TetMesh m = io::read_tet_mesh(dir.file("cube.mesh"));  // its boundary rebuilt
  std::filesystem::remove(dir.file("cube.mesh"));
  REQUIRE(m.boundary.size() == 12);
  REQUIRE(m.boundary_markers.empty());
  for (std::size_t i = 0; i < m.boundary.size(); ++i)
    m.boundary_markers.push_back(i % 3 == 0 ? 4 : int(i % 3));  // 4 1 2 4 1 2 ...
  // (sorted triangle, marker) pairs: .msh groups the triangles by marker.
  auto marked = [](const TetMesh& mesh) {
    std::vector<std::pair<tetfront::Triangle, int>> out;
    for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
      tetfront::Triangle t = mesh.boundary[i];
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());  // keeps orientation
      out.push_back({t, mesh.boundary_markers.empty() ? 1 : mesh.boundary_markers[i]});
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  SECTION("Medit: the triangles' references, in order") {
    io::write_tet_mesh(m, dir.file("m.mesh"));
    const TetMesh back = io::read_tet_mesh(dir.file("m.mesh"));
    CHECK(back.boundary == m.boundary);
    CHECK(back.boundary_markers == m.boundary_markers);
  }
  SECTION("Gmsh 4.1: a surface entity per marker, the marker its physical tag") {
    io::write_tet_mesh(m, dir.file("m.msh"));
    const std::string text = slurp(dir.file("m.msh"));
    CHECK(text.find("2 1 \"boundary_1\"\n2 2 \"boundary_2\"\n2 4 \"boundary_4\"\n3 2 \"domain\"") !=
          std::string::npos);
    const TetMesh back = io::read_tet_mesh(dir.file("m.msh"));
    CHECK(marked(back) == marked(m));
    CHECK(back.tets == m.tets);
  }
  SECTION("a marker of 0 or below has no physical group in .msh, and reads back as its entity") {
    m.boundary_markers.assign(12, 0);
    m.boundary_markers[0] = 3;
    io::write_tet_mesh(m, dir.file("z.msh"));
    const TetMesh back = io::read_tet_mesh(dir.file("z.msh"));
    std::vector<int> markers = back.boundary_markers;
    std::sort(markers.begin(), markers.end());
    // Entity 1 holds marker 0 (no physical: its tag), entity 2 marker 3.
    CHECK(markers == std::vector<int>{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 3});
  }
  SECTION("TetGen .face and VTK legacy cell data") {
    io::write_tet_mesh(m, dir.file("t.node"));
    CHECK(slurp(dir.file("t.face")).rfind("12 1\n1 ", 0) == 0);
    std::istringstream face(slurp(dir.file("t.face")));
    std::string header;
    std::getline(face, header);
    for (std::size_t i = 0; i < 12; ++i) {
      long long index, a, b, c, marker;
      face >> index >> a >> b >> c >> marker;
      CHECK(marker == m.boundary_markers[i]);
    }
    CHECK(io::read_checkable_mesh(dir.file("t.node")).boundary_markers == m.boundary_markers);
    io::write_tet_mesh(m, dir.file("v.vtk"));
    const std::string vtk = slurp(dir.file("v.vtk"));
    CHECK(vtk.find("CELL_DATA 18\nSCALARS boundary_marker int 1\nLOOKUP_TABLE default\n"
                   "0\n0\n0\n0\n0\n0\n4\n1\n2\n4\n") != std::string::npos);
    const TetMesh back = io::read_checkable_mesh(dir.file("v.vtk"));
    CHECK(back.boundary == m.boundary);
    CHECK(back.boundary_markers == m.boundary_markers);  // the triangles' cell data
  }
  SECTION("without markers the files are as before: marker 1, one boundary entity") {
    m.boundary_markers.clear();
    io::write_tet_mesh(m, dir.file("p.mesh"));
    io::write_tet_mesh(m, dir.file("p.msh"));
    io::write_tet_mesh(m, dir.file("p.vtk"));
    const tetfront::Triangle& first = m.boundary[0];
    CHECK(slurp(dir.file("p.mesh")).find("Triangles\n12\n" + std::to_string(first[0] + 1) + " " +
                                         std::to_string(first[1] + 1) + " " +
                                         std::to_string(first[2] + 1) + " 1\n") !=
          std::string::npos);
    CHECK(slurp(dir.file("p.msh")).find("$PhysicalNames\n2\n2 1 \"boundary\"\n3 2 \"domain\"\n") !=
          std::string::npos);
    CHECK(slurp(dir.file("p.vtk")).find("CELL_DATA") == std::string::npos);
  }
  SECTION("a marker list of the wrong length is not written") {
    m.boundary_markers.pop_back();
    CHECK_THROWS_WITH(io::write_tet_mesh(m, dir.file("w.mesh")),
                      Catch::Matchers::Contains("boundary_markers has 11 entries for 12"));
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("compressed .vtu (vtkZLibDataCompressor) reads as the uncompressed", "[io][vtu]") {
  // make_seeds.py's compressed_vtu_seeds: meshio's default write, and
  // inline / appended raw / appended base64 arrays in blocks of 500 bytes
  // (stored, fixed and dynamic deflate blocks), UInt32 and UInt64 headers.
  const auto seed = [](const std::string& file) {
    return read_text(std::string(TETFRONT_DATA_DIR) + "/../tests/fuzz/seeds/vtu/" + file);
  };
  const TetMesh plain = io::parse_vtu(seed("tiny_base64.vtu"), "plain.vtu");
  REQUIRE(plain.tets.size() == 83);
  for (const char* file : {"tiny_zlib_meshio.vtu", "tiny_zlib_inline.vtu", "tiny_zlib_raw.vtu",
                           "tiny_zlib_base64.vtu"}) {
    CAPTURE(file);
    const TetMesh m = io::parse_vtu(seed(file), file);
    CHECK(std::memcmp(m.points.data(), plain.points.data(), plain.points.size() * sizeof plain.points[0]) == 0);
    CHECK(m.points.size() == plain.points.size());
    CHECK(m.tets == plain.tets);
  }
  // A damaged block names the array's line and the block.
  std::string bad = seed("tiny_zlib_inline.vtu");
  const std::size_t data = bad.find("format=\"binary\">") + 16;
  const std::size_t header = bad.find("==", data) + 2;  // the header's base64 ends in padding
  bad[header + 20] = bad[header + 20] == 'A' ? 'B' : 'A';
  check_error(error_of(io::parse_vtu, bad, "z.vtu"), "z.vtu:6: error: compressed block 0: ");
  // Another compressor is refused on the VTKFile line.
  std::string lz4 = seed("tiny_zlib_meshio.vtu");
  lz4.replace(lz4.find("vtkZLibDataCompressor"), 21, "vtkLZ4DataCompressor");
  CHECK_THROWS_WITH(io::parse_vtu(lz4, "l.vtu"),
                    "l.vtu:2: error: compressor 'vtkLZ4DataCompressor' is not supported "
                    "(vtkZLibDataCompressor is)");
  // A header that claims a block far larger than deflate can make of it.
  std::string bomb = seed("tiny_zlib_raw.vtu");
  const std::size_t underscore = bomb.find('_', bomb.find("<AppendedData")) + 1;
  bomb[underscore + 8 + 6] = '\x7f';  // block size, UInt64, little-endian: byte 6
  check_error(error_of(io::parse_vtu, bomb, "bomb.vtu"), "bomb.vtu:6: error: compressed block 0 claims ");
}

namespace {

// Two unit cubes of six tets, the second at x + 2, labelled 7 and -3.
TetMesh two_labelled_cubes(const std::string& scratch) {
  io::write_tet_mesh(cube_six_tets(), scratch);
  const TetMesh cube = io::read_tet_mesh(scratch);  // with its boundary
  std::filesystem::remove(scratch);
  TetMesh m = cube;
  const int n = int(cube.points.size());
  for (tetfront::Point3 p : cube.points) m.points.push_back({p[0] + 2.0, p[1], p[2]});
  for (Tet t : cube.tets) m.tets.push_back({t[0] + n, t[1] + n, t[2] + n, t[3] + n});
  for (tetfront::Triangle f : cube.boundary) m.boundary.push_back({f[0] + n, f[1] + n, f[2] + n});
  m.tet_regions.assign(6, 7);
  m.tet_regions.resize(12, -3);
  return m;
}

// (tet, label) pairs, sorted: .msh groups the tets by region.
std::vector<std::pair<Tet, int>> labelled(const TetMesh& mesh) {
  std::vector<std::pair<Tet, int>> out;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    out.push_back({mesh.tets[t], mesh.tet_regions.empty() ? 1 : mesh.tet_regions[t]});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("tet regions are written and read back in every format", "[io][regions]") {
  TempDir dir;
  const TetMesh m = two_labelled_cubes(dir.file("scratch.mesh"));
  SECTION("Medit's tet references, .vtu's region array, TetGen's attribute: in order") {
    for (const char* name : {"m.mesh", "m.vtu"}) {
      io::write_tet_mesh(m, dir.file(name));
      CHECK(io::read_tet_mesh(dir.file(name)).tet_regions == m.tet_regions);
    }
    io::write_tet_mesh(m, dir.file("t.node"));
    CHECK(slurp(dir.file("t.ele")).rfind("12 4 1\n", 0) == 0);
    CHECK(io::read_checkable_mesh(dir.file("t.node")).tet_regions == m.tet_regions);
  }
  SECTION("VTK legacy: the region array, 0 on the triangles") {
    io::write_tet_mesh(m, dir.file("v.vtk"));
    CHECK(slurp(dir.file("v.vtk")).find("SCALARS region int 1\nLOOKUP_TABLE default\n"
                                        "7\n7\n7\n7\n7\n7\n-3\n") != std::string::npos);
    CHECK(io::read_checkable_mesh(dir.file("v.vtk")).tet_regions == m.tet_regions);
  }
  SECTION("Gmsh 4.1: a volume entity per label, bounded by the surface of its triangles") {
    io::write_tet_mesh(m, dir.file("g.msh"));
    const std::string text = slurp(dir.file("g.msh"));
    // Label -3 has no physical group; label 7 is physical 7.
    CHECK(text.find("$PhysicalNames\n2\n2 1 \"boundary\"\n3 7 \"region_7\"\n") !=
          std::string::npos);
    // Volumes 1 (label -3: no physical) and 2 (physical 7), each bounded by surface 1.
    CHECK(text.find("$Entities\n0 0 1 2\n") != std::string::npos);
    CHECK(text.find(" 0 1 1\n2 ") != std::string::npos);
    CHECK(text.find(" 1 7 1 1\n$EndEntities") != std::string::npos);
    const TetMesh back = io::read_tet_mesh(dir.file("g.msh"));
    // Without a physical group, a volume reads back as its entity tag (1).
    std::vector<std::pair<Tet, int>> expected = labelled(m);
    for (auto& [tet, label] : expected)
      if (label == -3) label = 1;
    std::sort(expected.begin(), expected.end());
    CHECK(labelled(back) == expected);
  }
  SECTION("Abaqus: an element set per label beside the set domain") {
    io::write_tet_mesh(m, dir.file("a.inp"));
    const std::string text = slurp(dir.file("a.inp"));
    CHECK(text.find("*ELSET, ELSET=region_minus_3\n7, 8, 9, 10, 11, 12\n") != std::string::npos);
    CHECK(text.find("*ELSET, ELSET=region_7\n1, 2, 3, 4, 5, 6\n") != std::string::npos);
    CHECK(io::read_checkable_mesh(dir.file("a.inp")).tet_regions == m.tet_regions);
  }
  SECTION("one label on every tet reads back as that label, but label 1 as none; no regions, "
          "no region array") {
    TetMesh one = m;
    for (const int label : {5, 0, -2, 1})
      for (const std::string name : {"o.mesh", "o.vtu", "o.vtk", "o.msh", "o.ele", "o.inp"}) {
        // Gmsh's physical tags are positive: a label at or below 0 reads
        // back as the volume's entity tag (see above).
        if (name == "o.msh" && label <= 0) continue;
        one.tet_regions.assign(12, label);
        io::write_tet_mesh(one, dir.file(name));
        INFO(name << " with label " << label);
        if (label == 1) one.tet_regions.clear();
        CHECK(io::read_checkable_mesh(dir.file(name)).tet_regions == one.tet_regions);
      }
    one.tet_regions.clear();
    io::write_tet_mesh(one, dir.file("p.vtu"));
    CHECK(slurp(dir.file("p.vtu")).find("\"region\"") == std::string::npos);
  }
  SECTION("a region list of the wrong length is not written") {
    TetMesh wrong = m;
    wrong.tet_regions.pop_back();
    CHECK_THROWS_WITH(io::write_tet_mesh(wrong, dir.file("w.mesh")),
                      Catch::Matchers::Contains("tet_regions has 11 entries for 12"));
    CHECK(!std::filesystem::exists(dir.file("w.mesh")));
  }
}
