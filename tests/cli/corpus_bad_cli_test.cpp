// The CLI on the shared corpus's invalid files (../shared/data/bad, dirty and
// dirty/orig): exit 3, one line on stderr naming the file and its defect, and
// nothing written.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "test_paths.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// The words the error for each rejected file must contain, by file stem (as
// in tests/io/corpus_surfaces_test.cpp).
const std::map<std::string, std::string> kExpectedDefect = {
    {"binary_garbage", "binary"},
    {"degenerate_repeated_index", "degenerate triangle (repeated vertex"},
    {"degenerate_zero_area_triangle", "degenerate triangle (zero area"},
    {"duplicated_vertices_soup", "due to duplicated vertices"},
    {"empty", "empty file"},
    {"header_too_many_faces", "unexpected end of file (truncated)"},
    {"header_too_many_vertices", "header count mismatch"},
    {"inconsistent_orientation", "inconsistent orientation"},
    {"index_negative", "negative vertex index -1 at face 3"},
    {"index_out_of_range", "vertex index 8 out of range [0, 8) at face 5"},
    {"inf_coordinate", "inf"},
    {"inward_cube", "inward orientation"},
    {"missing_header_keyword", "missing OFF header keyword"},
    {"nan_coordinate", "NaN coordinate at vertex 6"},
    {"nonmanifold_edge_three_triangles", "non-manifold edge (3 faces)"},
    {"nonmanifold_edge_two_cubes", "non-manifold edge (4 faces)"},
    {"nonmanifold_vertex_two_cubes", "non-manifold vertex"},
    {"open_cube_missing_face", "open boundary (4 boundary edges)"},
    {"quad_faces_cube", "non-triangular face (4 vertices)"},
    {"self_intersecting_two_cubes", "self-intersection between faces"},
    {"truncated", "unexpected end of file (truncated)"},
    {"two_cubes_touching_face", "self-intersection between faces"},
    {"zero_volume_double_triangle", "duplicate faces"},
    // dirty/ (and the OBJ originals in dirty/orig/)
    {"abc_00000002_nonmanifold", "non-manifold edge"},
    {"casting_inward", "inward orientation"},
    {"cow_nonmanifold_vertex", "non-manifold vertex"},
    {"lion_open", "open boundary (36 boundary edges)"},
    {"pinion_self_intersecting", "self-intersection between faces"},
    {"squirrel_nonmanifold_edges", "non-manifold edge"},
    {"truck_multi_defect", "non-manifold edge"},
    {"wingnut_self_intersecting", "self-intersection between faces"},
};

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    path = fs::temp_directory_path() /
           ("tetfront_corpus_cli_" + tag + "_" + std::to_string(getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() != ".md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string quoted(const std::string& arg) {
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Run {
  int exit_code = -1;
  std::string out, err;
};

Run run_cli(const std::vector<std::string>& args, const TempDir& scratch) {
  const std::string out = scratch.file("stdout"), err = scratch.file("stderr");
  std::string command = quoted(tetfront_test::cli_path());
  for (const std::string& a : args) command += " " + quoted(a);
  command += " > " + quoted(out) + " 2> " + quoted(err) + " < /dev/null";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

}  // namespace

TEST_CASE("corpus cli: bad and dirty files exit 3 naming the defect, writing nothing",
          "[cli][corpus]") {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  TempDir scratch("scratch"), out("out");
  int files = 0;
  for (const char* dir : {"bad", "dirty", "dirty/orig"})
    for (const fs::path& file : files_in(fs::path(data) / dir)) {
      ++files;
      INFO(file.string());
      const auto expected = kExpectedDefect.find(file.stem().string());
      REQUIRE(expected != kExpectedDefect.end());
      for (const char* extension : {".mesh", ".vtu"}) {
        const Run r = run_cli({"mesh", file.string(), "-o", out.file(std::string("x") + extension),
                               "--report", out.file("r.json"), "--quiet"},
                              scratch);
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 3);
        // Exactly one line, "tetfront: FILE...: error: ... DEFECT ...".
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK((!r.err.empty() && r.err.back() == '\n'));
        CHECK_THAT(r.err, StartsWith("tetfront: " + file.string() + ":"));
        CHECK_THAT(r.err, Contains(file.filename().string()) && Contains(expected->second) &&
                              Contains(": error: "));
        CHECK(r.out.empty());
        // Nothing in the output directory: no mesh, no report, no temporary.
        const std::vector<std::string> left = out.entries();
        CHECK(left.empty());
        for (const std::string& name : left) fs::remove(out.path / name);
      }
    }
  CHECK(files == 23 + 8 + 3);
}

// casting_inward is accepted with --orient (it is only inward), but meshing
// it takes minutes (about 300 s, not converged at the time of writing), far
// over this test's budget, and even -s 1 takes over a minute. The library
// test "corpus: casting_inward is accepted with orient"
// (tests/io/corpus_surfaces_test.cpp) checks that read_surface(..., orient)
// accepts and reorients it, which is what the CLI calls before meshing.
