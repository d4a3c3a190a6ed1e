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
#include "corpus_expectations.h"
#include "test_support.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

using namespace tetfront_test;

namespace {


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
