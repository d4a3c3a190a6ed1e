// The Abaqus / CalculiX writer: nodes bit-exact, tets as C3D4 or C3D10, and
// per boundary marker a node set and an element-face surface whose faces,
// by Abaqus's numbering, are the boundary triangles. With CalculiX (ccx)
// installed, a pressure on one marker's surface pushes it inward.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/tet_mesh_io.h"
#include "test_support.h"
#include "tetfront/tetfront.h"

namespace io = tetfront::io;
using tetfront::TetMesh;
using namespace tetfront_test;

namespace {

TetMesh marked_cube() {
  TetMesh m;
  for (int v = 0; v < 8; ++v)
    m.points.push_back({double(v & 1), double((v >> 1) & 1) + 0.1, double(v >> 2) / 3.0});
  m.tets = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  m.boundary = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  m.boundary_markers = {3, 3, 3, 3, 8, 8, 8, 8, 8, 8, 8, 8};
  return m;
}

// The .inp's keyword blocks: keyword line -> its data lines, split at commas.
std::map<std::string, std::vector<std::vector<std::string>>> blocks(const std::string& text) {
  std::map<std::string, std::vector<std::vector<std::string>>> out;
  std::istringstream in(text);
  std::string line, keyword;
  while (std::getline(in, line)) {
    if (line.rfind("*", 0) == 0) {
      keyword = line;
      out[keyword];
      continue;
    }
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f.substr(f.find_first_not_of(' ')));
    out[keyword].push_back(fields);
  }
  return out;
}

// Abaqus's C3D4 faces, 1-based element nodes (Abaqus Analysis User's Guide).
const int kAbaqusFaces[4][3] = {{1, 2, 3}, {1, 4, 2}, {2, 4, 3}, {3, 4, 1}};

}  // namespace

TEST_CASE("the .inp has the nodes bit-exact, the tets, and a set and surface per marker",
          "[io][abaqus]") {
  TempDir dir;
  const TetMesh m = marked_cube();
  io::write_tet_mesh(m, dir.file("c.inp"));
  const auto b = blocks(read_text(dir.file("c.inp")));
  const auto& nodes = b.at("*NODE");
  REQUIRE(nodes.size() == m.points.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    CHECK(std::stoll(nodes[i][0]) == (long long)i + 1);
    for (int k = 0; k < 3; ++k) CHECK(std::stod(nodes[i][1 + k]) == m.points[i][k]);
  }
  const auto& tets = b.at("*ELEMENT, TYPE=C3D4, ELSET=domain");
  REQUIRE(tets.size() == m.tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) CHECK(std::stoi(tets[t][1 + k]) == m.tets[t][k] + 1);
  for (const auto& [marker, name] : {std::pair(3, "boundary_3"), std::pair(8, "boundary_8")}) {
    CAPTURE(name);
    std::multiset<std::array<int, 3>> expected, surface;
    std::set<int> expected_nodes, node_set;
    for (std::size_t i = 0; i < m.boundary.size(); ++i) {
      if (m.boundary_markers[i] != marker) continue;
      std::array<int, 3> f = m.boundary[i];
      std::sort(f.begin(), f.end());
      expected.insert(f);
      for (int v : f) expected_nodes.insert(v + 1);
    }
    for (const auto& row : b.at(std::string("*SURFACE, NAME=") + name + ", TYPE=ELEMENT")) {
      const int t = std::stoi(row[0]) - 1, face = std::stoi(row[1].substr(1));
      REQUIRE((face >= 1 && face <= 4));
      std::array<int, 3> f{};
      for (int k = 0; k < 3; ++k) f[k] = m.tets[t][kAbaqusFaces[face - 1][k] - 1];
      std::sort(f.begin(), f.end());
      surface.insert(f);
    }
    CHECK(surface == expected);
    for (const auto& row : b.at(std::string("*NSET, NSET=") + name))
      for (const std::string& id : row) node_set.insert(std::stoi(id));
    CHECK(node_set == expected_nodes);
  }
}

TEST_CASE("a second-order mesh is C3D10, its edge nodes in Abaqus's order", "[io][abaqus]") {
  TempDir dir;
  TetMesh m = marked_cube();
  m.boundary_markers.clear();  // one set and surface, "boundary"
  const TetMesh p2 = tetfront::make_second_order(m);
  io::write_tet_mesh(p2, dir.file("q.inp"));
  const auto b = blocks(read_text(dir.file("q.inp")));
  const auto& tets = b.at("*ELEMENT, TYPE=C3D10, ELSET=domain");
  REQUIRE(tets.size() == p2.tets.size());
  // Nodes 5-10 at the midpoints of 1-2, 2-3, 3-1, 1-4, 2-4, 3-4.
  const int pairs[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  for (const auto& row : tets)
    for (int e = 0; e < 6; ++e) {
      const auto& a = p2.points[std::stoi(row[1 + pairs[e][0]]) - 1];
      const auto& c = p2.points[std::stoi(row[1 + pairs[e][1]]) - 1];
      const auto& mid = p2.points[std::stoi(row[5 + e]) - 1];
      for (int k = 0; k < 3; ++k) CHECK(mid[k] == 0.5 * (a[k] + c[k]));
    }
  CHECK(b.count("*NSET, NSET=boundary") == 1);
  // 8 corners and the nodes of 12 edges and 6 diagonals, 16 a line.
  const auto& set = b.at("*NSET, NSET=boundary");
  REQUIRE(set.size() == 2);
  CHECK(set[0].size() + set[1].size() == 26);
  CHECK(b.at("*SURFACE, NAME=boundary, TYPE=ELEMENT").size() == 12);
}

TEST_CASE("a boundary triangle that is no tet's face is not written", "[io][abaqus]") {
  TempDir dir;
  TetMesh m = marked_cube();
  m.boundary[0] = {0, 1, 2};
  CHECK_THROWS_WITH(io::write_tet_mesh(m, dir.file("x.inp")),
                    Catch::Contains("boundary triangle 0 is no tet's face"));
  CHECK(dir.entries().empty());
}

TEST_CASE("CalculiX runs the .inp: a pressure on one marker's faces pushes them inward",
          "[io][abaqus][cli]") {
  if (std::system("command -v ccx > /dev/null 2>&1") != 0) {
    WARN("SKIPPED: CalculiX (ccx) is not installed");
    return;
  }
  TempDir dir, scratch("s");
  // Gmsh's box: physical group 7 on the faces x = 0 and x = 1, 9 on the others.
  const std::string box = std::string(TETFRONT_DATA_DIR) +
                          "/../tests/fuzz/seeds/surface_msh/box_physicals_22.msh";
  for (const char* order : {"1", "2"}) {
    CAPTURE(order);
    REQUIRE(run_cli({"mesh", box, "-o", dir.file("box.inp"), "-s", "0.25", "--order", order, "-q"},
                    scratch)
                .exit_code == 0);
    std::ofstream(dir.file("run.inp"))
        << "*INCLUDE, INPUT=box.inp\n*MATERIAL, NAME=M\n*ELASTIC\n1.0, 0.3\n"
           "*SOLID SECTION, ELSET=domain, MATERIAL=M\n*STEP\n*STATIC\n*BOUNDARY\n"
           "boundary_9, 1, 3\n*DSLOAD\nboundary_7, P, 1.0\n*NODE PRINT, NSET=boundary_7\nU\n"
           "*END STEP\n";
    REQUIRE(std::system(("cd " + shell_quoted(dir.path.string()) + " && ccx -i run > ccx.log 2>&1")
                            .c_str()) == 0);
    // The nodes' x, then their x-displacements from the .dat.
    std::map<int, double> x;
    std::istringstream inp(read_text(dir.file("box.inp")));
    std::string line;
    for (bool in_nodes = false; std::getline(inp, line);) {
      if (line.rfind("*", 0) == 0) {
        in_nodes = line == "*NODE";
        continue;
      }
      if (in_nodes) x[std::stoi(line)] = std::stod(line.substr(line.find(',') + 1));
    }
    double push_at_0 = 0, push_at_1 = 0;
    int count = 0;
    std::istringstream dat(read_text(dir.file("run.dat")));
    while (std::getline(dat, line)) {
      std::istringstream row(line);
      int node = 0;
      double u1 = 0, u2 = 0, u3 = 0;
      if (!(row >> node >> u1 >> u2 >> u3) || !x.count(node)) continue;
      ++count;
      if (x[node] == 0.0) push_at_0 = std::max(push_at_0, u1);
      if (x[node] == 1.0) push_at_1 = std::min(push_at_1, u1);
    }
    CHECK(count > 0);
    CHECK(push_at_0 > 0.01);   // x = 0 moves to +x
    CHECK(push_at_1 < -0.01);  // x = 1 moves to -x
    CHECK(push_at_0 == Approx(-push_at_1).epsilon(0.2));
  }
}
