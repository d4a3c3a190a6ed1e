// Second-order (10-node) meshes: make_second_order, the writers and readers
// of every format that has them, and the checks of their edge nodes.
#include "elements/second_order.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "test_support.h"
#include "tetfront/check.h"
#include "tetfront/tetfront.h"

namespace io = tetfront::io;
using tetfront::InputError;
using tetfront::TetMesh;
using namespace tetfront_test;

namespace {

// The unit cube as six positively oriented tets around the diagonal 0-7,
// with its twelve outward boundary triangles.
TetMesh cube_six_tets() {
  TetMesh m;
  for (int v = 0; v < 8; ++v)
    m.points.push_back({double(v & 1), double((v >> 1) & 1), double(v >> 2)});
  m.tets = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  m.boundary = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  m.boundary_markers = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6};
  return m;
}

// Edges of the mesh as sorted corner pairs.
std::set<std::pair<int, int>> edges_of(const TetMesh& m) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : m.tets)
    for (const auto& e : tetfront::kTetEdges)
      edges.emplace(std::min(t[e[0]], t[e[1]]), std::max(t[e[0]], t[e[1]]));
  return edges;
}

bool same_bits(const std::vector<tetfront::Point3>& a, const std::vector<tetfront::Point3>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0);
}

}  // namespace

TEST_CASE("make_second_order puts one node at the midpoint of each edge", "[second_order]") {
  const TetMesh linear = cube_six_tets();
  const TetMesh p2 = tetfront::make_second_order(linear);
  const std::size_t edges = edges_of(linear).size();
  CHECK(edges == 19);  // 12 cube edges, 6 face diagonals, the main diagonal
  REQUIRE(p2.points.size() == linear.points.size() + edges);
  CHECK(std::memcmp(p2.points.data(), linear.points.data(),
                    linear.points.size() * sizeof linear.points[0]) == 0);
  CHECK(p2.tets == linear.tets);
  CHECK(p2.boundary == linear.boundary);
  CHECK(p2.boundary_markers == linear.boundary_markers);
  REQUIRE(p2.tet_edge_nodes.size() == linear.tets.size());
  REQUIRE(p2.boundary_edge_nodes.size() == linear.boundary.size());
  for (std::size_t t = 0; t < p2.tets.size(); ++t)
    for (int e = 0; e < 6; ++e) {
      const auto& a = p2.points[p2.tets[t][tetfront::kTetEdges[e][0]]];
      const auto& b = p2.points[p2.tets[t][tetfront::kTetEdges[e][1]]];
      const auto& m = p2.points[p2.tet_edge_nodes[t][e]];
      for (int k = 0; k < 3; ++k) CHECK(m[k] == 0.5 * (a[k] + b[k]));
      CHECK(p2.tet_edge_nodes[t][e] >= int(linear.points.size()));
    }
  // Every edge node is shared: the first tet's edge 01 (0, 1) is the
  // boundary triangle {0, 3, 1}'s edge 20 (1, 0).
  CHECK(p2.boundary_edge_nodes[1][2] == p2.tet_edge_nodes[0][0]);
  CHECK(tetfront::check_tet_mesh(p2, nullptr).valid());
  CHECK_THROWS_AS(tetfront::make_second_order(p2), std::invalid_argument);
  // Deterministic: the same nodes in the same order.
  const TetMesh again = tetfront::make_second_order(linear);
  CHECK(same_bits(again.points, p2.points));
  CHECK(again.tet_edge_nodes == p2.tet_edge_nodes);
}

TEST_CASE("edge nodes of huge coordinates are their midpoints, without overflow",
          "[second_order]") {
  TetMesh m;
  m.points = {{0, 0, 0}, {1.5e308, 0, 0}, {0, 1.5e308, 0}, {-1.5e308, -1.5e308, 1.5e308}};
  m.tets = {{0, 1, 2, 3}};
  const TetMesh p2 = tetfront::make_second_order(m);
  for (const auto& p : p2.points)
    for (double x : p) CHECK(std::isfinite(x));
  CHECK(p2.points[p2.tet_edge_nodes[0][3]][0] == 0.75e308);  // edge 12
  const tetfront::CheckReport report = tetfront::check_tet_mesh(p2, nullptr);
  const tetfront::Figure* offset = report.find_figure("edge_node_max_offset");
  REQUIRE(offset != nullptr);
  CHECK(offset->value == 0.0);
}

TEST_CASE("a second-order mesh round-trips through .msh, .vtu, .vtk and TetGen's files",
          "[second_order][io]") {
  TempDir dir;
  const TetMesh p2 = tetfront::make_second_order(cube_six_tets());
  for (const char* name : {"m.msh", "m.vtu", "m.vtk", "m.ele"}) {
    CAPTURE(name);
    io::write_tet_mesh(p2, dir.file(name));
    const TetMesh back = io::read_checkable_mesh(dir.file(name));
    CHECK(same_bits(back.points, p2.points));
    CHECK(back.tets == p2.tets);
    CHECK(back.tet_edge_nodes == p2.tet_edge_nodes);
    CHECK(back.boundary_edge_nodes.size() == back.boundary.size());
    if (std::string(name) != "m.vtu") {  // .vtu has no triangles: its boundary is rebuilt
      CHECK(back.boundary == p2.boundary);
      CHECK(back.boundary_edge_nodes == p2.boundary_edge_nodes);
    }
    const tetfront::CheckReport report = tetfront::check_tet_mesh(back, nullptr);
    CHECK(report.valid());
  }
  // The element types and node counts each format names.
  CHECK(read_text(dir.file("m.msh")).find("\n3 1 11 6\n") != std::string::npos);
  CHECK(read_text(dir.file("m.msh")).find("\n2 1 9 2\n") != std::string::npos);
  CHECK(read_text(dir.file("m.vtk")).find("CELLS 18 150\n") != std::string::npos);  // 6*11 + 12*7
  CHECK(read_text(dir.file("m.ele")).rfind("6 10 0\n", 0) == 0);
  // TetGen's order: corners, then edges 23, 03, 01, 12, 13, 02 (1-based).
  const auto& t = p2.tets[0];
  const auto& e = p2.tet_edge_nodes[0];
  const std::string first_tet = "1 " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) +
                                " " + std::to_string(t[2] + 1) + " " + std::to_string(t[3] + 1) +
                                " " + std::to_string(e[5] + 1) + " " + std::to_string(e[2] + 1) +
                                " " + std::to_string(e[0] + 1) + " " + std::to_string(e[3] + 1) +
                                " " + std::to_string(e[4] + 1) + " " + std::to_string(e[1] + 1) + "\n";
  CHECK(read_text(dir.file("m.ele")).find("\n" + first_tet) != std::string::npos);
  // VTK's order: edges 01, 12, 02, 03, 13, 23 (0-based).
  std::string vtk_tet = "10";
  for (int v : {t[0], t[1], t[2], t[3], e[0], e[3], e[1], e[2], e[4], e[5]})
    vtk_tet += " " + std::to_string(v);
  CHECK(read_text(dir.file("m.vtk")).find("\n" + vtk_tet + "\n") != std::string::npos);
  CHECK(read_text(dir.file("m.vtu")).find("\n" + vtk_tet.substr(3) + "\n") != std::string::npos);
  // Gmsh's: edges 01, 12, 02, 03, 23, 13 (1-based, after the element tag).
  std::string gmsh_tet = "13";  // 12 triangles come first
  for (int v : {t[0], t[1], t[2], t[3], e[0], e[3], e[1], e[2], e[5], e[4]})
    gmsh_tet += " " + std::to_string(v + 1);
  CHECK(read_text(dir.file("m.msh")).find("\n" + gmsh_tet + "\n") != std::string::npos);
  // Medit refuses it, and leaves no file.
  CHECK_THROWS_WITH(io::write_tet_mesh(p2, dir.file("m.mesh")),
                    Catch::Contains("no agreed node order for 10-node tets"));
  CHECK_FALSE(fs::exists(dir.file("m.mesh")));
}

TEST_CASE("Gmsh's own second-order .msh (ASCII 4.1) is read", "[second_order][io][gmsh]") {
  // A tet of gmsh -order 2, its nodes in Gmsh's order: edges 01, 12, 02, 03, 23, 13.
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 10 1 10\n3 1 0 10\n"
      "1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n"
      "0 0 0\n2 0 0\n0 2 0\n0 0 2\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n0 1 1\n1 0 1\n$EndNodes\n"
      "$Elements\n1 1 1 1\n3 1 11 1\n1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n";
  const TetMesh m = io::parse_gmsh(text, "p2.msh");
  REQUIRE(m.tets.size() == 1);
  REQUIRE(m.tet_edge_nodes.size() == 1);
  // kTetEdges order 01, 02, 03, 12, 13, 23 -> nodes 5, 7, 8, 6, 10, 9 (0-based 4, 6, 7, 5, 9, 8).
  CHECK(m.tet_edge_nodes[0] == std::array<int, 6>{4, 6, 7, 5, 9, 8});
  CHECK(m.boundary.size() == 4);  // rebuilt, with the edge nodes of the tet
  REQUIRE(m.boundary_edge_nodes.size() == 4);
  const tetfront::CheckReport report = tetfront::check_tet_mesh(m, nullptr);
  CHECK(report.valid());
}

TEST_CASE("mixed or conflicting edge nodes are refused or reported", "[second_order][errors]") {
  const std::string head =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n10\n1 0 0 0\n2 2 0 0\n3 0 2 0\n4 0 0 2\n"
      "5 1 0 0\n6 1 1 0\n7 0 1 0\n8 0 0 1\n9 0 1 1\n10 1 0 1\n$EndNodes\n$Elements\n";
  SECTION("a 4-node tet after a 10-node one names its line") {
    const std::string text = head + "2\n1 11 0 1 2 3 4 5 6 7 8 9 10\n2 4 0 1 2 3 4\n$EndElements\n";
    try {
      io::parse_gmsh(text, "mixed.msh");
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()) == "mixed.msh:20: error: a 4-node tet after 10-node ones");
    }
  }
  SECTION("6-node triangles with 4-node tets") {
    const std::string text =
        head + "2\n1 9 0 1 2 3 5 6 7\n2 4 0 1 2 3 4\n$EndElements\n";
    CHECK_THROWS_WITH(io::parse_gmsh(text, "t6.msh"),
                      "t6.msh: error: 6-node triangles with 4-node tets");
  }
  SECTION("two tets that name different nodes for their shared edge") {
    TetMesh p2 = tetfront::make_second_order(cube_six_tets());
    // Tets 0 {0,1,3,7} and 1 {0,3,2,7} share edge (0, 3): tet 1's edge 01.
    const int other = p2.tet_edge_nodes[0][2];  // tet 0's edge (0, 7)
    p2.tet_edge_nodes[1][0] = other;
    const tetfront::CheckReport report = tetfront::check_tet_mesh(p2, nullptr);
    const tetfront::DefectClass* shared = report.find("edge_nodes_not_shared");
    REQUIRE(shared != nullptr);
    CHECK(shared->count == 1);
    REQUIRE(shared->first.size() == 1);
    CHECK(shared->first[0].text.find("edge (0, 3)") != std::string::npos);
    CHECK_FALSE(report.valid());
  }
  SECTION("an edge node that is a tet corner") {
    TetMesh p2 = tetfront::make_second_order(cube_six_tets());
    const int node = p2.tet_edge_nodes[0][0];  // edge (0, 1)'s, made corner 7 everywhere
    for (auto& nodes : p2.tet_edge_nodes)
      for (int& v : nodes)
        if (v == node) v = 7;
    for (auto& nodes : p2.boundary_edge_nodes)
      for (int& v : nodes)
        if (v == node) v = 7;
    const tetfront::CheckReport report = tetfront::check_tet_mesh(p2, nullptr);
    REQUIRE(report.find("edge_nodes_at_corners") != nullptr);
    CHECK(report.find("edge_nodes_at_corners")->count == 1);
    CHECK(report.find("unused_vertices")->count == 1);  // the node no element names now
  }
}

TEST_CASE("tetfront mesh --order 2 writes a certified 10-node mesh", "[second_order][cli]") {
  TempDir dir, scratch("s");
  const std::string cube = data_path("cube_h5.off");
  const Run run = run_cli({"mesh", cube, "-o", dir.file("c.msh"), "--order", "2", "-q"}, scratch);
  REQUIRE(run.exit_code == 0);
  CHECK(run.out.find("(second order: ") != std::string::npos);
  CHECK(run.out.find("certified") != std::string::npos);
  const TetMesh m = io::read_checkable_mesh(dir.file("c.msh"));
  CHECK(tetfront::is_second_order(m));
  const Run check = run_cli({"check", dir.file("c.msh"), "--surface", cube}, scratch);
  CHECK(check.exit_code == 0);
  CHECK(check.out.find("verdict: valid") != std::string::npos);
  CHECK(check.out.find("edge_node_max_offset: 0\n") != std::string::npos);
  // The same linear mesh as without --order: its corners and tets.
  REQUIRE(run_cli({"mesh", cube, "-o", dir.file("l.msh"), "-q"}, scratch).exit_code == 0);
  const TetMesh linear = io::read_checkable_mesh(dir.file("l.msh"));
  CHECK(linear.tets == m.tets);
  CHECK(m.points.size() == linear.points.size() + edges_of(linear).size());
  CHECK(std::memcmp(linear.points.data(), m.points.data(),
                    linear.points.size() * sizeof linear.points[0]) == 0);
  // Usage errors: .mesh cannot hold it; only 1 or 2.
  const Run medit = run_cli({"mesh", cube, "-o", dir.file("c.mesh"), "--order", "2"}, scratch);
  CHECK(medit.exit_code == 2);
  CHECK(medit.err.find("no agreed node order for 10-node tets") != std::string::npos);
  CHECK(run_cli({"mesh", cube, "-o", dir.file("c.msh"), "--order", "3"}, scratch).exit_code == 2);
  // optimize refuses a second-order input with one line, exit 3, no file.
  const Run opt = run_cli({"optimize", dir.file("c.msh"), "-o", dir.file("o.msh")}, scratch);
  CHECK(opt.exit_code == 3);
  CHECK(opt.err.find("a second-order mesh") != std::string::npos);
  CHECK(std::count(opt.err.begin(), opt.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(dir.file("o.msh")));
}
