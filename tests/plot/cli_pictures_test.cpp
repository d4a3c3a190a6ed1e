// The CLI's picture options: --plot and --slice on `mesh` and `quality`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "test_support.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using namespace tetfront_test;

namespace {

const std::string kCube = data_path("cube_h5.off");

bool is_svg(const std::string& path) {
  const std::string text = read_text(path);
  return text.rfind("<?xml", 0) == 0 && text.find("</svg>\n") == text.size() - 7;
}

}  // namespace

TEST_CASE("cli pictures: mesh --plot and --slice write both SVGs", "[cli][plot]") {
  TempDir out("pictures"), scratch("scratch");
  const Run r = run_cli({"mesh", kCube, "-o", out.file("cube.mesh"), "--quiet", "--plot",
                         out.file("q.svg"), "--slice", "z=0.5", out.file("z.svg"), "--slice",
                         "x=0.25", out.file("x.svg"), "--slice-measure", "rho"},
                        scratch);
  REQUIRE(r.exit_code == 0);
  CHECK(out.entries() == std::vector<std::string>{"cube.mesh", "q.svg", "x.svg", "z.svg"});
  CHECK(is_svg(out.file("q.svg")));
  CHECK(is_svg(out.file("z.svg")));
  CHECK_THAT(read_text(out.file("z.svg")), Contains("section z=0.5") && Contains("coloured by ρ"));
  CHECK_THAT(read_text(out.file("x.svg")), Contains("section x=0.25"));

  // quality draws the same pictures from the written mesh file.
  const Run q = run_cli({"quality", out.file("cube.mesh"), "--plot", out.file("q2.svg"),
                         "--slice", "z=0.5", out.file("z2.svg"), "--slice-measure", "rho"},
                        scratch);
  REQUIRE(q.exit_code == 0);
  CHECK_THAT(q.out, Contains("σ_min"));
  // Same mesh, same pictures, but the title names the file drawn from.
  CHECK(read_text(out.file("z2.svg")).size() > 1000);
  CHECK_THAT(read_text(out.file("q2.svg")), Contains("cube.mesh: quality of"));
}

TEST_CASE("cli pictures: bad picture options exit 2 and write nothing", "[cli][plot]") {
  TempDir out("pictures"), scratch("scratch");
  const std::vector<std::vector<std::string>> bad = {
      {"--plot", out.file("q.png")},
      {"--plot"},
      {"--slice", "w=0.5", out.file("s.svg")},
      {"--slice", "z=0.5"},
      {"--slice", "z=half", out.file("s.svg")},
      {"--slice-measure", "volume"},
  };
  for (const auto& options : bad) {
    std::vector<std::string> args = {"mesh", kCube, "-o", out.file("cube.mesh")};
    args.insert(args.end(), options.begin(), options.end());
    INFO(args.back());
    const Run r = run_cli(args, scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, StartsWith("tetfront: ") && Contains("usage:"));
    CHECK(out.entries().empty());
  }
}

TEST_CASE("cli pictures: an unwritable picture exits 6", "[cli][plot]") {
  TempDir out("pictures"), scratch("scratch");
  const Run m = run_cli({"mesh", kCube, "-o", out.file("cube.mesh"), "--quiet", "--plot",
                         out.file("no/such/dir/q.svg")},
                        scratch);
  CHECK(m.exit_code == 6);
  CHECK_THAT(m.err, Contains("cannot write") && Contains("q.svg"));
  const Run q = run_cli({"quality", out.file("cube.mesh"), "--slice", "z=0.5",
                         out.file("no/such/dir/z.svg")},
                        scratch);
  CHECK(q.exit_code == 6);
  CHECK_THAT(q.err, Contains("cannot write") && Contains("z.svg"));
}
