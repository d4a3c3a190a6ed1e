// Regression tests of the inputs that broke the surface readers or the
// surface validation (tests/fuzz/fuzz_surface.cpp, and code review), kept
// byte for byte in tests/io/fuzz_regressions/. Each is read as the CLI reads
// it, in a child process `tetfront mesh FILE` (exit code, one-line message,
// and a time limit so that a hang fails fast), then in process. Undefined
// behaviour may go unseen in this build; the fuzz targets replay the same
// files under the sanitizers (tests/fuzz/README.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tetfront/tetfront.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

const fs::path kDir = fs::path(__FILE__).parent_path() / "fuzz_regressions";

struct Regression {
  const char* file;
  const char* defect;   // what went wrong before the fix
  int exit_code;        // of `tetfront mesh FILE`: 0 accepted, 3 rejected
  const char* message;  // words of the rejection ("" when accepted)
  std::size_t triangles;  // of the accepted surface
};

const Regression kRegressions[] = {
    // Review: a property-less element's records are empty; the binary
    // reader looped over its 1e14 records without reading anything.
    {"ply_empty_element_huge_count.ply", "hang", 3, ": error: no faces", 0},
    {"ply_cube_with_empty_element_huge_count.ply", "hang", 0, "", 12},
    // fuzz_off: a vertex line that could be a face of 2^63-1 vertices; the
    // check of its length overflowed (UBSan).
    {"off_vertex_line_huge_face_count.off", "signed overflow", 3,
     ":3: error: vertex 0 has 4 values, expected 3", 0},
};

TEST_CASE("every file in tests/io/fuzz_regressions has its expectation", "[io][fuzz]") {
  std::vector<std::string> listed;
  for (const Regression& r : kRegressions) listed.push_back(r.file);
  std::sort(listed.begin(), listed.end());
  std::vector<std::string> present;
  for (const fs::path& p : tetfront_test::files_in(kDir)) present.push_back(p.filename().string());
  CHECK(present == listed);
}

TEST_CASE("fuzz regressions: a one-line error and exit code 3, or the surface", "[io][fuzz]") {
  tetfront_test::TempDir scratch("fuzz_regressions");
  for (const Regression& r : kRegressions) {
    const std::string path = (kDir / r.file).string();
    INFO(r.file << " (was: " << r.defect << ")");
    const tetfront_test::Run run =
        tetfront_test::run_cli({"mesh", path, "-o", scratch.file("out.mesh")}, scratch, 60);
    INFO("stderr: " << run.err);
    REQUIRE(run.exit_code == r.exit_code);
    if (r.exit_code == 3) {
      CHECK_THAT(run.err, StartsWith("tetfront: " + path));
      CHECK_THAT(run.err, Contains(r.message));
      CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
      CHECK_THROWS_WITH(tetfront::read_surface(path), StartsWith(path) && Contains(r.message));
    } else {
      CHECK(tetfront::read_surface(path).triangles.size() == r.triangles);
    }
  }
}

}  // namespace
