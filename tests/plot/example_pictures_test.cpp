// Both picture kinds for every bundled example of data/, through the CLI:
// each SVG renders with rsvg-convert to a PNG of the size it declares.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <regex>
#include <string>

#include "plot/picture_size.h"
#include "test_support.h"
#include "tetfront/tetfront.h"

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
    // Just above the middle of the surface's height (off its vertices).
    double low = 1e300, high = -1e300;
    for (const auto& p : tetfront::read_surface(surface.string()).points)
      low = std::min(low, p[2]), high = std::max(high, p[2]);
    const std::string plane = "z=" + std::to_string(0.5 * (low + high) + 0.02 * (high - low));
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
