// The tetfront command-line program, run as a child process.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "elements/solid_regions.h"
#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "test_paths.h"
#include "test_support.h"
#include "tetfront/tetfront.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

using namespace tetfront_test;

namespace {

// The text of the JSON object that is the value of "key" (from its '{' to
// the matching '}'), or "" when there is none. Enough for the flat report.
std::string object_of(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return "";
  const std::size_t open = json.find_first_not_of(" \n\t", at + key.size() + 3);
  if (open == std::string::npos || json[open] != '{') return "";
  int depth = 0;
  for (std::size_t i = open; i < json.size(); ++i) {
    if (json[i] == '{') ++depth;
    if (json[i] == '}' && --depth == 0) return json.substr(open, i - open + 1);
  }
  return "";
}

bool has_key(const std::string& json, const std::string& key) {
  return json.find("\"" + key + "\":") != std::string::npos;
}

// The text of the scalar value of "key" (up to ',', '}' or a newline).
std::string value_of(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return "";
  std::size_t begin = json.find_first_not_of(" \t", at + key.size() + 3);
  std::size_t end = json.find_first_of(",}\n", begin);
  std::string v = json.substr(begin, end - begin);
  while (!v.empty() && v.back() == ' ') v.pop_back();
  return v;
}

bool same_bits(const std::vector<tetfront::Point3>& a, const std::vector<tetfront::Point3>& b,
               std::size_t count) {
  return a.size() >= count && b.size() >= count &&
         std::memcmp(a.data(), b.data(), count * sizeof(tetfront::Point3)) == 0;
}

const std::string kCube = tetfront_test::data_path("cube_h5.off");

}  // namespace

TEST_CASE("cli: usage errors exit 2", "[cli]") {
  TempDir scratch, out;
  const std::string mesh = out.file("x.mesh");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, "no command given"},
      {{"frobnicate"}, "unknown command frobnicate"},
      {{"mesh", kCube, "-o", mesh, "--frobnicate"}, "unknown option --frobnicate"},
      {{"mesh", kCube}, "no output given"},
      {{"mesh", kCube, "-o"}, "-o needs a value"},
      {{"mesh", "-o", mesh}, "no SURFACE given"},
      {{"mesh", kCube, "-o", mesh, "-s", "-1"}, "-s needs a positive number"},
      {{"mesh", kCube, "-o", out.file("x.txt")}, "use .mesh, .msh, .vtu, .vtk, .node, .ele or .inp"},
      {{"mesh", kCube, "-o", mesh, "--optimize-passes", "two"}, "--optimize-passes needs a whole"},
      {{"mesh", kCube, "-o", mesh, "--optimize-passes", "-1"}, "--optimize-passes needs a whole"},
      {{"mesh", kCube, "-o", mesh, "--optimize-passes"}, "--optimize-passes needs a value"},
      {{"mesh", kCube, "-o", mesh, "--optimize-min-gain", "-0.1"},
       "--optimize-min-gain needs a number in [0, 1]"},
      {{"mesh", kCube, "-o", mesh, "--optimize-min-gain", "1.5"},
       "--optimize-min-gain needs a number in [0, 1]"},
      {{"mesh", kCube, "-o", mesh, "--time-limit", "0"}, "--time-limit needs a positive number"},
      {{"quality"}, "no MESH given"},
      {{"quality", mesh, "--frobnicate"}, "unknown option --frobnicate"},
  };
  for (const Case& c : cases) {
    std::string line;
    for (const auto& a : c.args) line += a + " ";
    INFO("tetfront " << line);
    const Run r = run_cli(c.args, scratch);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, StartsWith("tetfront: ") && Contains(c.message) && Contains("usage:"));
    CHECK(r.out.empty());
  }
  CHECK(out.entries().empty());
}

TEST_CASE("cli: --help and --version exit 0", "[cli]") {
  TempDir scratch;
  const Run help = run_cli({"--help"}, scratch);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Contains("usage:") && Contains("exit codes"));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"mesh", "--help"}, {"check", "-h"}, {"quality", "x.mesh", "-h"}}) {
    const Run r = run_cli(args, scratch);
    INFO(args.front() << " " << args.back());
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("usage:") && Contains("tetfront mesh SURFACE"));
    CHECK(r.err.empty());
  }
  const Run version = run_cli({"--version"}, scratch);
  CHECK(version.exit_code == 0);
  CHECK_THAT(version.out, StartsWith("tetfront "));
}

TEST_CASE("cli: mesh writes the mesh and the report", "[cli]") {
  TempDir scratch, out;
  const std::string mesh = out.file("x.mesh"), report = out.file("r.json");
  const Run r = run_cli({"mesh", kCube, "-o", mesh, "--report", report, "--quiet"}, scratch);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::is_regular_file(mesh));
  REQUIRE(fs::is_regular_file(report));
  CHECK(out.entries() == std::vector<std::string>{"r.json", "x.mesh"});  // no temporary left
  CHECK_THAT(r.out, Contains("certified"));
  CHECK_THAT(r.out, Contains("input: " + kCube));

  const std::string json = read_text(report);
  INFO(json);
  for (const char* key : {"converged", "vertices", "tets", "stage1_tets", "stage2_tets", "seconds"})
    CHECK(has_key(json, key));
  CHECK(value_of(json, "converged") == "true");
  CHECK(value_of(json, "certified") == "true");
  const long tets = std::atol(value_of(json, "tets").c_str());
  CHECK(tets > 0);
  // The stages' counts are of the generated mesh; the optimisation's flips
  // then change the count, and its "after" summary is of the final mesh.
  CHECK(std::atol(value_of(json, "stage1_tets").c_str()) +
            std::atol(value_of(json, "stage2_tets").c_str()) ==
        std::atol(value_of(json, "generated_tets").c_str()));
  const std::string optimization = object_of(json, "optimization");
  INFO("optimization: " << optimization);
  CHECK(value_of(optimization, "ran") == "true");
  CHECK(std::atol(value_of(object_of(optimization, "after"), "tets").c_str()) == tets);
  CHECK(std::atol(value_of(object_of(optimization, "before"), "tets").c_str()) ==
        std::atol(value_of(json, "generated_tets").c_str()));
  CHECK(std::atol(value_of(json, "vertices").c_str()) >= 218);
  const std::string seconds = object_of(json, "seconds");
  INFO("seconds: " << seconds);
  for (const char* key : {"stage1", "stage2", "total"}) CHECK(has_key(seconds, key));
  CHECK(std::atof(value_of(seconds, "total").c_str()) > 0);
  for (const char* measure : {"edge_length", "volume", "sigma_min", "rho", "eta", "dihedral"}) {
    const std::string stats = object_of(json, measure);
    INFO(measure << ": " << stats);
    CHECK(!stats.empty());
    for (const char* key : {"min", "mean", "max", "std", "frac_above_half"}) CHECK(has_key(stats, key));
  }
  CHECK(std::atof(value_of(object_of(json, "volume"), "min").c_str()) > 0);

  // The mesh reads back: the input vertices first, bit-exact, in order.
  const tetfront::SurfaceMesh surface = tetfront::read_surface(kCube);
  const tetfront::TetMesh m = tetfront::io::read_tet_mesh(mesh);
  CHECK(long(m.tets.size()) == tets);
  REQUIRE(m.points.size() >= surface.points.size());
  CHECK(same_bits(m.points, surface.points, surface.points.size()));
  CHECK(m.boundary.size() == surface.triangles.size());
  // One tet on each boundary triangle, no better than the triangle allows.
  const std::string boundary = object_of(json, "boundary_faces");
  INFO("boundary_faces: " << boundary);
  const std::string triangles = std::to_string(surface.triangles.size());
  CHECK(value_of(boundary, "triangles") == triangles);
  CHECK(value_of(boundary, "tets") == triangles);
  CHECK(std::atof(value_of(boundary, "eta_mean").c_str()) > 0.5);
  CHECK(std::atof(value_of(boundary, "eta_mean").c_str()) <=
        std::atof(value_of(boundary, "eta_bound_mean").c_str()));
  CHECK_THAT(r.out, Contains("boundary: " + triangles + " tets on its " + triangles));

  SECTION("quality reads it") {
    const Run q = run_cli({"quality", mesh}, scratch);
    INFO(q.err);
    CHECK(q.exit_code == 0);
    CHECK_THAT(q.out, Contains("tets " + std::to_string(tets)));
    CHECK_THAT(q.out, Contains("boundary: " + triangles + " tets on its " + triangles +
                               " triangles, η mean "));
    const Run qj = run_cli({"quality", mesh, "--json"}, scratch);
    INFO(qj.err);
    CHECK(qj.exit_code == 0);
    CHECK_THAT(qj.out, StartsWith("{") && Contains("\"eta\":"));
    CHECK(value_of(qj.out, "tets") == std::to_string(tets));
  }
}

TEST_CASE("cli: --no-optimize and --optimize-passes", "[cli]") {
  TempDir scratch, out;
  const Run off = run_cli({"mesh", kCube, "-o", out.file("a.mesh"), "--no-optimize", "--quiet",
                           "--report", out.file("a.json")},
                          scratch);
  INFO(off.out << off.err);
  REQUIRE(off.exit_code == 0);
  CHECK_THAT(off.out, Contains("optimisation: off") && Contains("certified"));
  CHECK(value_of(object_of(read_text(out.file("a.json")), "optimization"), "ran") == "false");
  const Run one = run_cli({"mesh", kCube, "-o", out.file("b.mesh"), "--optimize-passes", "1",
                           "--quiet"},
                          scratch);
  INFO(one.out << one.err);
  REQUIRE(one.exit_code == 0);
  CHECK_THAT(one.out, Contains("optimisation: 1 sweeps") && Contains("certified"));
  CHECK(read_text(out.file("a.mesh")) != read_text(out.file("b.mesh")));
}

TEST_CASE("cli: .msh, .vtu, .vtk and TetGen outputs", "[cli]") {
  TempDir scratch, out;
  const tetfront::SurfaceMesh surface = tetfront::read_surface(kCube);
  for (const char* name : {"x.msh", "x.vtu", "x.vtk", "y.ele"}) {
    INFO(name);
    const std::string path = out.file(name);
    const Run r = run_cli({"mesh", kCube, "-o", path, "--quiet"}, scratch);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    REQUIRE(fs::is_regular_file(path));
    const tetfront::TetMesh m = tetfront::io::read_checkable_mesh(path);
    CHECK(!m.tets.empty());
    CHECK(same_bits(m.points, surface.points, surface.points.size()));
    CHECK(m.boundary.size() == surface.triangles.size());
    const Run q = run_cli({"quality", path, "--json"}, scratch);
    CHECK(q.exit_code == 0);
    CHECK_THAT(q.out, Contains("\"eta\":"));
    const Run c = run_cli({"check", path, "--surface", kCube}, scratch);
    CHECK(c.exit_code == 0);
    CHECK_THAT(c.out, Contains("verdict: valid"));
  }
  CHECK(out.entries() == std::vector<std::string>{"x.msh", "x.vtk", "x.vtu", "y.ele", "y.face",
                                                  "y.node"});
}

TEST_CASE("cli: the groups of an OBJ surface become the output's boundary markers", "[cli]") {
  TempDir scratch, out;
  const tetfront::SurfaceMesh cube = tetfront::read_surface(kCube);
  auto number = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return std::string(text);
  };
  std::string obj;
  for (const tetfront::Point3& p : cube.points)
    obj += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
  // The triangles on z = 0 in group "bottom", the others in "rest":
  // numbered 1 and 2 in the order their first triangles come.
  std::vector<int> expected;
  int bottom_marker = 0, rest_marker = 0;
  for (const tetfront::Triangle& t : cube.triangles) {
    const bool bottom = cube.points[t[0]][2] == 0 && cube.points[t[1]][2] == 0 &&
                        cube.points[t[2]][2] == 0;
    int& marker = bottom ? bottom_marker : rest_marker;
    if (marker == 0) marker = bottom_marker + rest_marker == 0 ? 1 : 2;
    expected.push_back(marker);
    obj += std::string(bottom ? "g bottom" : "g rest") + "\nf " + std::to_string(t[0] + 1) + " " +
           std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  }
  REQUIRE(bottom_marker * rest_marker == 2);  // both groups have triangles
  const std::string input = scratch.file("groups.obj");
  std::ofstream(input) << obj;
  for (const char* name : {"g.mesh", "g.msh"}) {
    INFO(name);
    const Run r = run_cli({"mesh", input, "-o", out.file(name), "--quiet"}, scratch);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("(218 vertices, 432 triangles, 2 boundary markers (1, 2))"));
    const tetfront::TetMesh m = tetfront::io::read_tet_mesh(out.file(name));
    REQUIRE(m.boundary_markers.size() == expected.size());
    // .msh groups the triangles by marker: compare each triangle's marker.
    std::map<tetfront::Triangle, int> marker_of;
    for (std::size_t i = 0; i < m.boundary.size(); ++i)
      marker_of[m.boundary[i]] = m.boundary_markers[i];
    for (std::size_t i = 0; i < cube.triangles.size(); ++i)
      CHECK(marker_of[cube.triangles[i]] == expected[i]);
  }
}

namespace {

// Two copies of `cube`, the first at x + 3, as an OFF file or as a .poly
// (nodes from 0, a facet per triangle) ending with `poly_tail`.
std::string two_cubes(const tetfront::SurfaceMesh& cube, bool poly, const std::string& poly_tail = "") {
  std::ostringstream o;
  o.precision(17);
  const std::size_t n = cube.points.size();
  if (poly) o << 2 * n << " 3 0 0\n";
  else o << "OFF\n" << 2 * n << " " << 2 * cube.triangles.size() << " 0\n";
  int node = 0;
  for (double dx : {3.0, 0.0})
    for (const tetfront::Point3& p : cube.points)
      o << (poly ? std::to_string(node++) + " " : "") << p[0] + dx << " " << p[1] << " " << p[2] << "\n";
  if (poly) o << 2 * cube.triangles.size() << " 0\n";
  for (std::size_t copy = 0; copy < 2; ++copy)
    for (const tetfront::Triangle& t : cube.triangles)
      o << (poly ? "1\n3 " : "3 ") << t[0] + copy * n << " " << t[1] + copy * n << " "
        << t[2] + copy * n << "\n";
  return o.str() + poly_tail;
}

}  // namespace

TEST_CASE("cli: two solids are regions 1 and 2 in the mesh, and optimize keeps them", "[cli]") {
  TempDir scratch, out;
  const tetfront::SurfaceMesh cube = tetfront::read_surface(kCube);
  const std::string input = scratch.file("two.off");  // the first cube is region 1
  std::ofstream(input) << two_cubes(cube, false);
  const Run r = run_cli({"mesh", input, "-o", out.file("two.mesh")}, scratch);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("  regions 2\n"));
  const auto check_regions = [](const tetfront::TetMesh& m) {
    REQUIRE(m.tet_regions.size() == m.tets.size());
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      CHECK(m.tet_regions[t] == (m.points[m.tets[t][0]][0] >= 2.0 ? 1 : 2));
  };
  check_regions(tetfront::io::read_tet_mesh(out.file("two.mesh")));
  const Run o = run_cli({"optimize", out.file("two.mesh"), "-o", out.file("o.msh")}, scratch);
  INFO(o.out << o.err);
  REQUIRE(o.exit_code == 0);
  check_regions(tetfront::io::read_tet_mesh(out.file("o.msh")));
}

TEST_CASE("cli: a .poly region list labels its solids, as tetgen -A does", "[cli][regions]") {
  TempDir scratch, out;
  const tetfront::SurfaceMesh cube = tetfront::read_surface(kCube);
  // A region point in the second cube (at the origin), attribute -2.
  const std::string poly = two_cubes(cube, true, "0\n1\n1 0.5 0.5 0.5 -2 0\n");
  const std::string input = scratch.file("two.poly");
  std::ofstream(input) << poly;
  const Run r = run_cli({"mesh", input, "-o", out.file("two.node")}, scratch);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("  regions 2\n"));
  const std::string ele = read_text(out.file("two.ele"));
  CHECK_THAT(ele.substr(0, ele.find('\n') + 1), Contains(" 4 1\n"));  // one attribute
  const tetfront::TetMesh m = tetfront::io::read_checkable_mesh(out.file("two.ele"));
  REQUIRE(m.tet_regions.size() == m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    CHECK(m.tet_regions[t] == (m.points[m.tets[t][0]][0] >= 2.0 ? 1 : -2));
  // A point outside both: exit 3, no output.
  std::string outside = poly;
  outside.replace(outside.rfind("0.5 0.5 0.5"), 11, "1.5 0.5 0.5");
  std::ofstream(scratch.file("out.poly")) << outside;
  const Run bad = run_cli({"mesh", scratch.file("out.poly"), "-o", out.file("bad.node")}, scratch);
  CHECK(bad.exit_code == 3);
  CHECK_THAT(bad.err, Contains("lies outside the volume"));
  CHECK_FALSE(std::filesystem::exists(out.file("bad.node")));
}

TEST_CASE("cli: optimize keeps the listed faces between two volumes, as Gmsh saves them",
          "[cli][optimize][regions]") {
  TempDir scratch, out;
  tetfront::Options generate_only;
  generate_only.optimize = false;
  tetfront::TetMesh m = tetfront::mesh_surface(tetfront::read_surface(kCube), generate_only).mesh;
  for (const tetfront::Tet& t : m.tets) {
    double x = 0;
    for (int v : t) x += m.points[v][0] / 4;
    m.tet_regions.push_back(x < 0.5 ? 1 : 2);
  }
  const std::size_t outer = m.boundary.size();
  for (const tetfront::Triangle& f : tetfront::elements::region_interfaces(m)) m.boundary.push_back(f);
  REQUIRE(m.boundary.size() > outer + 10);
  tetfront::io::write_tet_mesh(m, scratch.file("two.msh"));
  const Run o = run_cli({"optimize", scratch.file("two.msh"), "-o", out.file("o.msh")}, scratch);
  INFO(o.out << o.err);
  REQUIRE(o.exit_code == 0);
  CHECK_THAT(o.out, Contains("certified"));
  const tetfront::TetMesh r = tetfront::io::read_tet_mesh(out.file("o.msh"));
  CHECK(r.boundary.size() == m.boundary.size());
  REQUIRE(r.tet_regions.size() == r.tets.size());
  CHECK(std::set<int>(r.tet_regions.begin(), r.tet_regions.end()) == std::set<int>{1, 2});
}

TEST_CASE("cli: optimize improves another mesher's file, its boundary kept", "[cli][optimize]") {
  TempDir scratch, out;
  const tetfront::SurfaceMesh cube = tetfront::read_surface(kCube);
  tetfront::Options generate_only;
  generate_only.optimize = false;
  tetfront::TetMesh generated = tetfront::mesh_surface(cube, generate_only).mesh;
  for (std::size_t i = 0; i < generated.boundary.size(); ++i)
    generated.boundary_markers.push_back(1 + int(i % 3));
  SECTION("TetGen files with the faces inward, as TetGen writes them") {
    tetfront::io::write_tet_mesh(generated, scratch.file("t.node"));
    std::istringstream face(read_text(scratch.file("t.face")));
    std::string line, inward;
    std::getline(face, line);
    inward = line + "\n";
    long long i, a, b, c, marker;
    while (face >> i >> a >> b >> c >> marker)
      inward += std::to_string(i) + " " + std::to_string(a) + " " + std::to_string(c) + " " +
                std::to_string(b) + " " + std::to_string(marker) + "\n";
    std::ofstream(scratch.file("t.face")) << inward;
    const Run r = run_cli({"optimize", scratch.file("t.node"), "-o", out.file("o.mesh"), "--quiet",
                           "--report", out.file("o.json")}, scratch);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("boundary triangles, 3 boundary markers (1, 2, 3))"));
    CHECK_THAT(r.out, Contains("certified"));
    const std::string json = read_text(out.file("o.json"));
    CHECK(value_of(json, "certified") == "true");
    CHECK(has_key(object_of(json, "optimization"), "after"));
    // The result fills the cube: its surface, bit-exact, as the boundary.
    const Run checked = run_cli({"check", out.file("o.mesh"), "--surface", kCube}, scratch);
    CHECK(checked.exit_code == 0);
    CHECK_THAT(checked.out, Contains("verdict: valid"));
    const tetfront::TetMesh m = tetfront::io::read_tet_mesh(out.file("o.mesh"));
    CHECK(m.boundary == cube.triangles);  // outward again, in the file's order
    CHECK(m.boundary_markers == generated.boundary_markers);
    CHECK(same_bits(m.points, cube.points, cube.points.size()));
    // As good as the mesher's own optimisation of the same mesh.
    const tetfront::MeshResult meshed = tetfront::mesh_surface(cube);
    CHECK(m.tets == meshed.mesh.tets);
  }
  SECTION("triangles for part of the boundary: the rest added, marker 0") {
    tetfront::TetMesh part = generated;
    part.boundary.resize(100);
    part.boundary_markers.resize(100);
    tetfront::io::write_tet_mesh(part, scratch.file("part.mesh"));
    const Run r = run_cli({"optimize", scratch.file("part.mesh"), "-o", out.file("p.mesh"),
                           "--quiet"}, scratch);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("\nboundary: 332 faces of one tet that the file's triangles lack "
                               "were added (marker 0)\n"));
    const tetfront::TetMesh m = tetfront::io::read_tet_mesh(out.file("p.mesh"));
    REQUIRE(m.boundary.size() == 432);
    CHECK(std::vector<int>(m.boundary_markers.begin(), m.boundary_markers.begin() + 100) ==
          part.boundary_markers);
    CHECK(std::count(m.boundary_markers.begin(), m.boundary_markers.end(), 0) == 332);
    CHECK(run_cli({"check", out.file("p.mesh"), "--surface", kCube}, scratch).exit_code == 0);
  }
  SECTION("an invalid mesh, one without tets, or a bad output: exit 3 or 2, no file") {
    tetfront::TetMesh inverted = generated;
    std::swap(inverted.tets[5][0], inverted.tets[5][1]);
    tetfront::io::write_tet_mesh(inverted, scratch.file("bad.mesh"));
    Run r = run_cli({"optimize", scratch.file("bad.mesh"), "-o", out.file("o.mesh")}, scratch);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, StartsWith("tetfront: " + scratch.file("bad.mesh") +
                                 ": error: not a valid tet mesh to optimise: "));
    CHECK_THAT(r.err, Contains("tet 5"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    tetfront::TetMesh empty;
    empty.points = cube.points;
    empty.boundary = cube.triangles;
    tetfront::io::write_tet_mesh(empty, scratch.file("surface.mesh"));
    r = run_cli({"optimize", scratch.file("surface.mesh"), "-o", out.file("o.mesh")}, scratch);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Contains("no tets to optimise"));
    tetfront::io::write_tet_mesh(generated, scratch.file("good.mesh"));
    r = run_cli({"optimize", scratch.file("good.mesh"), "-o", out.file("o.stl")}, scratch);
    CHECK(r.exit_code == 2);
    r = run_cli({"optimize", scratch.file("good.mesh")}, scratch);
    CHECK(r.exit_code == 2);
    CHECK(out.entries().empty());
  }
}

TEST_CASE("cli: two runs write byte-identical meshes", "[cli]") {
  TempDir scratch, out;
  const std::string a = out.file("a.mesh"), b = out.file("b.mesh");
  REQUIRE(run_cli({"mesh", kCube, "-o", a, "--quiet"}, scratch).exit_code == 0);
  REQUIRE(run_cli({"mesh", kCube, "-o", b, "--quiet"}, scratch).exit_code == 0);
  const std::string ta = read_text(a), tb = read_text(b);
  CHECK(!ta.empty());
  CHECK(ta.size() == tb.size());
  CHECK((ta == tb));
}

TEST_CASE("cli: a time limit passed in generation exits 4 and writes no mesh", "[cli]") {
  TempDir scratch, out;
  // The limit is checked before each pass: 1e-9 s has passed at the first, so no tet is
  // made and the front is cube_h5's 432 triangles.
  const Run r = run_cli({"mesh", kCube, "-o", out.file("x.mesh"), "--quiet", "--time-limit",
                         "1e-9", "--report", out.file("x.json")},
                        scratch);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 4);
  CHECK_THAT(r.err, StartsWith("tetfront: error: time limit of 1e-09 s reached with ") &&
                        Contains("no mesh written"));
  CHECK_THAT(r.out, Contains("front faces left at the time limit, in "));
  // Where it got stuck, and what keeps the tets around it, on the one line.
  CHECK_THAT(r.err, Contains("reached with 432 front faces left (restart 0) in 1 component, 432 "
                             "faces, in x [0, 1] y [0, 1] z [0, 1]; no mesh written") &&
                        Contains("--partial FILE keeps what was built"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(out.file("x.mesh")));
  const std::string json = read_text(out.file("x.json"));
  CHECK(value_of(json, "time_limit_reached") == "true");
  CHECK(value_of(json, "converged") == "false");
  CHECK(std::stoi(value_of(json, "front_components_left")) >= 1);
  CHECK_THAT(json, Contains("\"front_regions\": ["));
  // A limit it never reaches changes nothing.
  const Run roomy = run_cli({"mesh", kCube, "-o", out.file("y.mesh"), "--quiet",
                             "--time-limit", "1e6"},
                            scratch);
  const Run plain = run_cli({"mesh", kCube, "-o", out.file("z.mesh"), "--quiet"}, scratch);
  REQUIRE(roomy.exit_code == 0);
  REQUIRE(plain.exit_code == 0);
  CHECK(read_text(out.file("y.mesh")) == read_text(out.file("z.mesh")));
}

TEST_CASE("cli: --threads changes no byte of the mesh", "[cli]") {
  TempDir scratch, out;
  std::vector<std::string> meshes;
  for (const char* n : {"1", "2", "0"}) {
    const std::string file = out.file(std::string("t") + n + ".mesh");
    const Run r = run_cli({"mesh", kCube, "-o", file, "--quiet", "--threads", n}, scratch);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    meshes.push_back(read_text(file));
  }
  CHECK(meshes[0] == meshes[1]);
  CHECK(meshes[0] == meshes[2]);
  for (const char* bad : {"-1", "two", "1.5"}) {
    const Run r = run_cli({"mesh", kCube, "-o", out.file("bad.mesh"), "--threads", bad}, scratch);
    INFO(bad << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--threads needs a whole number"));
  }
  CHECK_FALSE(fs::exists(out.file("bad.mesh")));
}

TEST_CASE("cli: --orient makes mixed triangles consistent and says how many it reversed",
          "[cli]") {
  TempDir scratch, out;
  const tetfront::SurfaceMesh cube = tetfront::read_surface(kCube);
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << cube.points.size() << " " << cube.triangles.size() << " 0\n";
  for (const auto& p : cube.points) off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (std::size_t f = 0; f < cube.triangles.size(); ++f) {
    const auto& t = cube.triangles[f];
    if (f % 3 == 1) off << "3 " << t[0] << " " << t[2] << " " << t[1] << "\n";  // reversed
    else off << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  const std::string mixed = out.file("mixed.off");
  std::ofstream(mixed) << off.str();
  const Run plain = run_cli({"mesh", mixed, "-o", out.file("a.mesh"), "--quiet"}, scratch);
  CHECK(plain.exit_code == 3);
  CHECK_THAT(plain.err, Contains("inconsistent orientation") && Contains("use --orient"));
  CHECK_FALSE(fs::exists(out.file("a.mesh")));
  const Run oriented =
      run_cli({"mesh", mixed, "-o", out.file("b.mesh"), "--orient", "--quiet"}, scratch);
  INFO(oriented.out << oriented.err);
  REQUIRE(oriented.exit_code == 0);
  const std::size_t reversed = (cube.triangles.size() + 1) / 3;
  CHECK_THAT(oriented.out, Contains("orient: " + std::to_string(reversed) + " of " +
                                    std::to_string(cube.triangles.size()) +
                                    " triangles reversed") &&
                               Contains("certified"));
}

TEST_CASE("cli: output into a missing directory exits 6 and writes nothing", "[cli]") {
  TempDir scratch, out;
  const fs::path missing = out.path / "no_such_dir";
  const std::string mesh = (missing / "x.mesh").string();
  const Run r = run_cli({"mesh", kCube, "-o", mesh, "--quiet"}, scratch);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 6);
  CHECK_THAT(r.err, StartsWith("tetfront: error: ") && Contains(mesh));
  CHECK_FALSE(fs::exists(missing));
  CHECK(out.entries().empty());
}

TEST_CASE("cli: an open surface exits 3 and writes nothing", "[cli]") {
  TempDir scratch, out;
  // The unit cube without its top face (the two triangles of z = 1).
  const std::string surface = scratch.file("open_cube.off");
  {
    std::ofstream f(surface);
    f << "OFF\n8 10 0\n";
    for (int v = 0; v < 8; ++v) f << (v & 1) << " " << ((v >> 1) & 1) << " " << (v >> 2) << "\n";
    f << "3 0 2 3\n3 0 3 1\n"   // z = 0
         "3 0 1 5\n3 0 5 4\n"   // y = 0
         "3 2 6 7\n3 2 7 3\n"   // y = 1
         "3 0 4 6\n3 0 6 2\n"   // x = 0
         "3 1 3 7\n3 1 7 5\n";  // x = 1
  }
  const std::string mesh = out.file("x.mesh"), report = out.file("r.json");
  const Run r = run_cli({"mesh", surface, "-o", mesh, "--report", report, "--quiet"}, scratch);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, StartsWith("tetfront: " + surface) && Contains("open boundary"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
  CHECK(out.entries().empty());

  // The same surface closed is accepted (the file above is right but for the
  // missing face).
  std::string text = read_text(surface);
  text.replace(text.find("8 10 0"), 6, "8 12 0");
  text += "3 4 5 7\n3 4 7 6\n";  // z = 1
  std::ofstream(surface, std::ios::trunc) << text;
  const Run closed = run_cli({"mesh", surface, "-o", mesh, "--quiet"}, scratch);
  INFO(closed.out << closed.err);
  CHECK(closed.exit_code == 0);
  CHECK(fs::is_regular_file(mesh));
}

TEST_CASE("cli: unreadable input exits 3", "[cli]") {
  TempDir scratch, out;
  const std::string missing = scratch.file("no_such_file.off");
  const Run r = run_cli({"mesh", missing, "-o", out.file("x.mesh"), "--quiet"}, scratch);
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, StartsWith("tetfront: ") && Contains(missing));
  CHECK(out.entries().empty());
  const Run q = run_cli({"quality", missing}, scratch);
  CHECK(q.exit_code == 3);
}
