// Both picture kinds for every bundled example of data/, through the CLI:
// each SVG renders with rsvg-convert to a PNG of the size it declares.
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <regex>
#include <string>

#include "plot/picture_size.h"
#include "test_support.h"

using namespace tetfront_test;

TEST_CASE("example pictures: every bundled surface gets both pictures, and they render",
          "[plot][cli]") {
  TempDir out("examples"), scratch("scratch");
  int examples = 0;
  for (const auto& surface : files_in(TETFRONT_DATA_DIR)) {
    if (surface.extension() != ".off") continue;
    ++examples;
    const std::string stem = surface.stem().string();
    INFO(stem);
    // z = 0.5 crosses the cubes; z = 0.05 the sphere and the torus (centred at 0).
    const std::string plane = stem.rfind("cube", 0) == 0 ? "z=0.5" : "z=0.05";
    const Run r = run_cli({"mesh", surface.string(), "-o", out.file(stem + ".mesh"), "--quiet",
                           "--no-certify", "--plot", out.file(stem + "_quality.svg"), "--slice",
                           plane, out.file(stem + "_slice.svg")},
                          scratch);
    REQUIRE(r.exit_code == 0);
    for (const std::string kind : {"_quality", "_slice"}) {
      const std::string svg = out.file(stem + kind + ".svg"), png = out.file(stem + kind + ".png");
      const std::string command = "rsvg-convert -o " + shell_quoted(png) + " " + shell_quoted(svg);
      REQUIRE(std::system(command.c_str()) == 0);
      CHECK(png_size(read_text(png)) == svg_size(read_text(svg)));
    }
    CHECK_THAT(read_text(out.file(stem + "_slice.svg")), !Catch::Contains("cuts no tet"));
  }
  CHECK(examples >= 5);
}
