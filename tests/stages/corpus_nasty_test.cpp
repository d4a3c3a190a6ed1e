// Regression set on ../shared/data/nasty (label `corpus`): every file meshes
// with the default options, converged and certified, and the tets fill the
// enclosed volume exactly. Each file is one test case, so `ctest -L corpus`
// names the file that regressed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "stages/mesh_result_checks.h"
#include "test_paths.h"
#include "tetfront/tetfront.h"

namespace {

namespace fs = std::filesystem;

struct NastyFile {
  double volume;  // nominal enclosed volume, from the corpus README
  bool rerun;     // also check determinism (the quick files only)
};

// The corpus README gives the volumes to 6 significant digits.
const std::map<std::string, NastyFile> kNasty = {
    {"01a_schonhardt", {0.866025, true}},      {"01b_schonhardt_refined", {0.866025, true}},
    {"02_thin_slab", {0.01, true}},            {"03_cube_with_cavity", {0.936, true}},
    {"04_cube_deep_slot", {0.982, false}},     {"05_graded_cube", {1, false}},
    {"06_needles_caps_cube", {1, true}},       {"07a_two_cubes_gap_1e-6", {2, true}},
    {"07b_hairpin_slit_1e-6", {0.999999, true}}, {"08a_offset_cube_1e7", {1, true}},
    {"08b_offset_sphere_1e7", {4.15274, true}}, {"08c_tiny_cube_1e-6", {1e-18, true}},
    {"09a_comb", {0.04, true}},                {"09b_spiky_star", {4.80558, false}},
    {"10_chazelle", {0.808, true}},            {"11_format_quirks", {1, true}},
};

void check_nasty(const std::string& stem) {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  const fs::path file = fs::path(data) / "nasty" / (stem + ".off");
  REQUIRE(fs::exists(file));
  const NastyFile& expected = kNasty.at(stem);
  const tetfront::SurfaceMesh surface = tetfront::read_surface(file.string());
  tetfront_test::check_mesh_of(stem, surface, tetfront::Options(), expected.volume,
                               5e-6 * expected.volume, expected.rerun);
}

}  // namespace

TEST_CASE("corpus nasty: the table lists every file of nasty/", "[stages][corpus]") {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(data) / "nasty")) {
    if (entry.path().extension() != ".off") continue;
    ++files;
    INFO(entry.path().string());
    CHECK(kNasty.count(entry.path().stem().string()) == 1);
  }
  CHECK(files == int(kNasty.size()));
}

// One case per file, so that a failure names it and the others still run.
#define NASTY_CASE(stem) \
  TEST_CASE("corpus nasty: " stem, "[stages][corpus]") { check_nasty(stem); }
NASTY_CASE("01a_schonhardt")
NASTY_CASE("01b_schonhardt_refined")
NASTY_CASE("02_thin_slab")
NASTY_CASE("03_cube_with_cavity")
NASTY_CASE("04_cube_deep_slot")
NASTY_CASE("05_graded_cube")
NASTY_CASE("06_needles_caps_cube")
NASTY_CASE("07a_two_cubes_gap_1e-6")
NASTY_CASE("07b_hairpin_slit_1e-6")
NASTY_CASE("08a_offset_cube_1e7")
NASTY_CASE("08b_offset_sphere_1e7")
NASTY_CASE("08c_tiny_cube_1e-6")
NASTY_CASE("09a_comb")
NASTY_CASE("09b_spiky_star")
NASTY_CASE("10_chazelle")
NASTY_CASE("11_format_quirks")
