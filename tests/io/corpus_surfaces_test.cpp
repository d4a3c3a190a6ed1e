// The shared corpus (../shared/data): every bad and dirty file is rejected
// naming its defect, every surfaces/ and nasty/ file validates.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "io/read_surface.h"
#include "test_paths.h"
#include "corpus_expectations.h"
#include "test_support.h"
#include "tetfront/tetfront.h"

using namespace tetfront_test;

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;


std::string error_of(const fs::path& path, bool orient = false) {
  try {
    tetfront::read_surface(path.string(), orient);
  } catch (const tetfront::InputError& e) {
    return e.what();
  }
  return "";
}

void check_rejected(const fs::path& file) {
  const auto expected = kExpectedDefect.find(file.stem().string());
  INFO(file.string());
  REQUIRE(expected != kExpectedDefect.end());
  const std::string message = error_of(file);
  INFO(message);
  CHECK_THAT(message, Contains(expected->second));
  CHECK_THAT(message, Contains(file.string() + ":") && Contains(": error: "));
  CHECK(message.find('\n') == std::string::npos);
}

double seconds_to_read(const fs::path& file, tetfront::SurfaceMesh& surface) {
  const auto start = std::chrono::steady_clock::now();
  surface = tetfront::read_surface(file.string());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("corpus: bad and dirty files are rejected naming the defect", "[io][corpus]") {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  for (const char* dir : {"bad", "dirty", "dirty/orig"})
    for (const fs::path& file : files_in(fs::path(data) / dir)) check_rejected(file);
}

TEST_CASE("corpus: casting_inward is accepted with orient", "[io][corpus]") {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  const fs::path file = fs::path(data) / "dirty" / "casting_inward.off";
  const tetfront::SurfaceMesh oriented = tetfront::read_surface(file.string(), true);
  const tetfront::io::Soup soup = tetfront::io::read_soup(file.string());
  CHECK(oriented.points == soup.points);
  REQUIRE(oriented.triangles.size() == soup.faces.size());
  std::size_t reversed = 0;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& v = soup.faces[f].vertices;
    const tetfront::Triangle& t = oriented.triangles[f];
    const bool flipped = t == tetfront::Triangle{int(v[0]), int(v[2]), int(v[1])};
    CHECK((flipped || t == tetfront::Triangle{int(v[0]), int(v[1]), int(v[2])}));
    reversed += flipped;
  }
  CHECK(reversed == soup.faces.size());  // one shell, all of it inward
  CHECK_NOTHROW(tetfront::validate_surface(oriented, "oriented casting"));
}

TEST_CASE("corpus: every surfaces/ and nasty/ file validates", "[io][corpus]") {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  for (const char* dir : {"surfaces", "surfaces/orig", "nasty"})
    for (const fs::path& file : files_in(fs::path(data) / dir)) {
      INFO(file.string() << ": " << error_of(file));
      tetfront::SurfaceMesh surface;
      double seconds = 0;
      REQUIRE_NOTHROW(seconds = seconds_to_read(file, surface));
      std::cout << "validated " << file.filename().string() << ": " << surface.triangles.size()
                << " triangles in " << seconds << " s\n";
      CHECK(seconds < 10);
    }
}

// The conversion may number STL vertices otherwise: compare the corners.
TEST_CASE("corpus: the originals read as their OFF conversions, bit-exact", "[io][corpus]") {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  for (const char* dir : {"surfaces", "dirty"})
    for (const fs::path& original : files_in(fs::path(data) / dir / "orig")) {
      const fs::path off = fs::path(data) / dir / (original.stem().string() + ".off");
      INFO(original.string());
      const tetfront::io::Soup a = tetfront::io::read_soup(original.string());
      const tetfront::io::Soup b = tetfront::io::read_soup(off.string());
      CHECK(a.points.size() == b.points.size());
      REQUIRE(a.faces.size() == b.faces.size());
      std::size_t different = 0;
      for (std::size_t f = 0; f < a.faces.size(); ++f) {
        const auto& u = a.faces[f].vertices;
        const auto& v = b.faces[f].vertices;
        bool same = u.size() == v.size();
        for (std::size_t k = 0; same && k < u.size(); ++k) same = a.points[u[k]] == b.points[v[k]];
        different += !same;
      }
      CHECK(different == 0);
    }
}
