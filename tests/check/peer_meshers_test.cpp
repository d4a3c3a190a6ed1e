// Acceptance 1: check --surface on meshes that TetGen, Gmsh and Netgen make from the
// cube, sphere and torus of data/; and TetGen's reading of a .poly and .smesh
// against tetfront's. Skips (and says so) where a mesher is not installed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/read_tet_formats.h"
#include "test_support.h"
#include "tetfront/tetfront.h"

using namespace tetfront_test;

namespace {

bool installed(const std::string& probe) {
  return std::system((probe + " > /dev/null 2>&1").c_str()) == 0;
}

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* const kSurfaces[] = {"cube_h5", "sphere", "torus"};

// The sphere of data/ as TetGen input: a .poly (nodes from 1, inline, a hole
// outside) or a .smesh (nodes from 0, in the .node beside); facet markers 1-5.
void write_plc(const tetfront::SurfaceMesh& s, const std::string& stem, bool poly) {
  const int first = poly ? 1 : 0;
  std::ostringstream nodes;
  nodes.precision(17);
  nodes << s.points.size() << " 3 0 0\n";
  for (std::size_t i = 0; i < s.points.size(); ++i)
    nodes << first + int(i) << " " << s.points[i][0] << " " << s.points[i][1] << " " << s.points[i][2] << "\n";
  std::ofstream out(stem + (poly ? ".poly" : ".smesh"));
  if (poly) out << nodes.str();
  else out << "0 3 0 0\n", std::ofstream(stem + ".node") << nodes.str();
  out << s.triangles.size() << " 1\n";
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const auto& t = s.triangles[i];
    const std::string corners = "3 " + std::to_string(t[0] + first) + " " + std::to_string(t[1] + first) +
                                " " + std::to_string(t[2] + first);
    if (poly) out << "1 0 " << 1 + i % 5 << "\n" << corners << "\n";
    else out << corners << " " << 1 + i % 5 << "\n";
  }
  out << (poly ? "1\n1 5 5 5\n" : "0\n") << "0\n";
}

// Boundary triangles (as vertex sets) and their markers.
std::map<std::array<int, 3>, int> marked(const std::vector<tetfront::Triangle>& triangles,
                                         const std::vector<int>& markers) {
  std::map<std::array<int, 3>, int> out;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    std::array<int, 3> key = triangles[i];
    std::sort(key.begin(), key.end());
    out[key] = markers.at(i);
  }
  return out;
}

}  // namespace

TEST_CASE("TetGen meshes: -pYq keeps the surface, -pq loses input triangles") {
  if (!installed("command -v tetgen")) {
    WARN("SKIPPED: tetgen is not installed");
    return;
  }
  TempDir dir("peer_tetgen");
  for (const char* name : kSurfaces) {
    INFO(name);
    const std::string off = dir.file(std::string(name) + ".off");
    fs::copy_file(data_path(std::string(name) + ".off"), off);
    REQUIRE(run_shell("cd " + shell_quoted(dir.path.string()) + " && tetgen -pYq " + shell_quoted(off) + " > /dev/null") == 0);
    const Run kept = run_cli({"check", dir.file(std::string(name) + ".1.ele"), "--surface", off}, dir);
    CHECK(kept.exit_code == 0);
    CHECK(kept.out.find("verdict: valid") != std::string::npos);
  }
  // Without -Y TetGen retriangulates the cube's flat sides.
  const std::string off = dir.file("cube_pq.off");
  fs::copy_file(data_path("cube_h5.off"), off);
  REQUIRE(run_shell("cd " + shell_quoted(dir.path.string()) + " && tetgen -pq " + shell_quoted(off) + " > /dev/null") == 0);
  const Run lost = run_cli({"check", dir.file("cube_pq.1.ele"), "--surface", off}, dir);
  CHECK(lost.exit_code == 1);
  CHECK(lost.out.find("FAIL") != std::string::npos);
  CHECK(lost.out.find("surface triangles that are not boundary faces") != std::string::npos);
  CHECK(lost.out.find("verdict: valid") == std::string::npos);
}

TEST_CASE("TetGen reads a .poly and a .smesh as tetfront does: nodes, facets, markers") {
  if (!installed("command -v tetgen")) {
    WARN("SKIPPED: tetgen is not installed");
    return;
  }
  TempDir dir("peer_tetgen_plc");
  const tetfront::SurfaceMesh sphere = tetfront::read_surface(data_path("sphere.off"));
  for (const bool poly : {true, false}) {
    const std::string stem = dir.file(poly ? "s_poly" : "s_smesh");
    INFO(stem);
    write_plc(sphere, stem, poly);
    const std::string input = stem + (poly ? ".poly" : ".smesh");
    const tetfront::SurfaceMesh ours = tetfront::read_surface(input);
    CHECK(ours.points == sphere.points);
    CHECK(ours.triangles == sphere.triangles);
    // -Y: TetGen keeps the facets, so its boundary is the surface we read.
    REQUIRE(run_shell("cd " + shell_quoted(dir.path.string()) + " && tetgen -pYQ " + shell_quoted(input) + " > /dev/null") == 0);
    const Run kept = run_cli({"check", stem + ".1.ele", "--surface", input}, dir);
    CHECK(kept.exit_code == 0);
    const tetfront::TetMesh theirs = tetfront::io::read_checkable_mesh(stem + ".1.ele");
    REQUIRE(theirs.boundary_markers.size() == theirs.boundary.size());
    CHECK(marked(theirs.boundary, theirs.boundary_markers) ==
          marked(ours.triangles, ours.triangle_markers));
  }
}

TEST_CASE("TetGen's and Gmsh's second-order meshes are read and checked with their edge nodes") {
  TempDir dir("peer_order2");
  const std::string off = dir.file("cube.off");
  fs::copy_file(data_path("cube_h5.off"), off);
  if (installed("command -v tetgen")) {
    REQUIRE(run_shell("cd " + shell_quoted(dir.path.string()) + " && tetgen -pYo2Q " + shell_quoted(off)) == 0);
    const Run run = run_cli({"check", dir.file("cube.1.ele"), "--surface", off}, dir);
    CHECK(run.exit_code == 0);
    CHECK(run.out.find("verdict: valid") != std::string::npos);
    // TetGen puts its edge nodes at the midpoints, in the order the reader expects.
    CHECK(run.out.find("edge_node_max_offset: 0\n") != std::string::npos);
  } else {
    WARN("SKIPPED: tetgen is not installed");
  }
  if (installed("/usr/bin/python3 -c 'import gmsh'")) {
    const std::string script = std::string(TETFRONT_DATA_DIR) + "/../tests/check/gmsh_volume.py";
    const std::string vtk = dir.file("cube_p2.vtk");
    REQUIRE(run_shell("/usr/bin/python3 " + shell_quoted(script) + " " + shell_quoted(off) + " " +
                      shell_quoted(vtk) + " 1 1 2") == 0);
    const Run run = run_cli({"check", vtk, "--surface", off}, dir);
    CHECK(run.exit_code == 0);
    CHECK(run.out.find("verdict: valid") != std::string::npos);
    CHECK(run.out.find("edge_nodes: ") != std::string::npos);
    // Straight-sided: the edge nodes at the midpoints, to rounding.
    const std::size_t at = run.out.find("edge_node_max_offset: ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(run.out.substr(at + 22)) < 1e-12);
  } else {
    WARN("SKIPPED: python3-gmsh is not installed");
  }
}

namespace {

// The count in check's line "FAIL  N  <title>" (0 on an "ok" line), or -1
// when no line has the title.
long long defect_count(const std::string& out, const std::string& title) {
  const std::size_t at = out.find("  " + title);
  if (at == std::string::npos) return -1;
  const std::string line = out.substr(out.rfind('\n', at) + 1);
  return std::stoll(line.substr(line.find_first_of("0123456789")));
}

}  // namespace

TEST_CASE("Gmsh's curved second-order tets: check finds the folded ones Gmsh's own analysis does") {
  if (!installed("/usr/bin/python3 -c 'import gmsh'")) {
    WARN("SKIPPED: python3-gmsh is not installed");
    return;
  }
  TempDir dir("peer_curved");
  const std::string script = std::string(TETFRONT_DATA_DIR) + "/../tests/check/gmsh_curved_shell.py";
  const std::string title = "second-order tets whose Jacobian is not positive everywhere";
  // A coarse shell folds many tets, a finer one a few, the finest none.
  for (const char* size_inner : {"0.6 0.9", "0.5 0.7", "0.25 0.9"}) {
    INFO("size, inner radius: " << size_inner);
    const std::string msh = dir.file("shell.msh");
    const std::string printed = dir.file("gmsh.txt");
    REQUIRE(run_shell("/usr/bin/python3 " + shell_quoted(script) + " " + shell_quoted(msh) + " " +
                      size_inner + " > " + shell_quoted(printed)) == 0);
    const std::string gmsh_out = read_text(printed);
    const std::size_t at = gmsh_out.find("gmsh_folded ");
    REQUIRE(at != std::string::npos);
    const long long gmsh_folded = std::stoll(gmsh_out.substr(at + 12));
    // The same tets as Gmsh writes them in .msh, .inp (C3D10) and .vtk: each
    // format's node order read right for curved edges too.
    for (const char* ext : {".msh", ".inp", ".vtk"}) {
      INFO("format " << ext);
      const Run run = run_cli({"check", dir.file(std::string("shell") + ext)}, dir);
      INFO(run.out);
      CHECK(defect_count(run.out, title) == gmsh_folded);
      CHECK(run.exit_code == (gmsh_folded > 0 ? 1 : 0));
      // The corners alone are all positive: only the curved test sees the folds.
      CHECK(defect_count(run.out, "inverted tets") == 0);
    }
  }
}

TEST_CASE("Gmsh meshes (Delaunay and HXT, one thread) keep the surface") {
  if (!installed("/usr/bin/python3 -c 'import gmsh'")) {
    WARN("SKIPPED: python3-gmsh is not installed");
    return;
  }
  TempDir dir("peer_gmsh");
  const std::string script = std::string(TETFRONT_DATA_DIR) + "/../tests/check/gmsh_volume.py";
  for (const char* name : kSurfaces)
    for (const char* algorithm : {"1", "10"}) {
      INFO(name << " algorithm " << algorithm);
      const std::string vtk = dir.file(std::string(name) + algorithm + ".vtk");
      REQUIRE(run_shell("/usr/bin/python3 " + shell_quoted(script) + " " + shell_quoted(data_path(std::string(name) + ".off")) +
                        " " + shell_quoted(vtk) + " " + algorithm + " 1") == 0);
      const Run run = run_cli({"check", vtk, "--surface", data_path(std::string(name) + ".off")}, dir);
      CHECK(run.exit_code == 0);
      CHECK(run.out.find("verdict: valid") != std::string::npos);
    }
}

TEST_CASE("Netgen meshes (surface kept fixed) keep the surface, and a lost tet shows") {
  if (!installed("/usr/bin/python3 -c 'import netgen.meshing'")) {
    WARN("SKIPPED: python3-netgen is not installed");
    return;
  }
  TempDir dir("peer_netgen");
  const std::string script = std::string(TETFRONT_DATA_DIR) + "/../tests/check/netgen_volume.py";
  for (const char* name : kSurfaces) {
    INFO(name);
    const std::string off = data_path(std::string(name) + ".off");
    const std::string vtk = dir.file(std::string(name) + ".vtk");
    REQUIRE(run_shell("/usr/bin/python3 " + shell_quoted(script) + " " + shell_quoted(off) + " " + shell_quoted(vtk) +
                      " 0.3 > /dev/null") == 0);
    const Run run = run_cli({"check", vtk, "--surface", off}, dir);
    CHECK(run.exit_code == 0);
    CHECK(run.out.find("verdict: valid") != std::string::npos);
  }
  // The last tet dropped from the cube's mesh (CELLS and CELL_TYPES one
  // shorter): its faces that were interior become boundary faces that are
  // not surface triangles.
  const std::string cube = read_text(dir.file("cube_h5.vtk"));
  const std::size_t cells = cube.find("CELLS "), types = cube.find("CELL_TYPES ");
  const long tets = std::stol(cube.substr(cells + 6));
  const std::size_t last_cell = cube.rfind("\n4 ", types - 2) + 1;
  std::string dropped = cube.substr(0, cells) + "CELLS " + std::to_string(tets - 1) + " " + std::to_string(5 * (tets - 1)) +
                        cube.substr(cube.find('\n', cells), last_cell - cube.find('\n', cells)) + "CELL_TYPES " +
                        std::to_string(tets - 1) + "\n";
  for (long i = 0; i < tets - 1; ++i) dropped += "10\n";
  std::ofstream(dir.file("dropped.vtk"), std::ios::binary) << dropped;
  const Run lost = run_cli({"check", dir.file("dropped.vtk"), "--surface", data_path("cube_h5.off")}, dir);
  CHECK(lost.exit_code == 1);
  CHECK(lost.out.find("verdict: valid") == std::string::npos);
}
