// check_surface's hole test (TetGen .poly / .smesh volume holes): a hole
// inside the volume or on the surface is a defect, decided exactly; outside,
// one ulp off a face, it is not; on a surface that is not a closed manifold
// it is not decided. The CLI passes a .poly's holes, with their lines.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"
#include "tetfront/check.h"

using tetfront::CheckReport;
using tetfront::SurfaceSoup;
using Catch::Matchers::Contains;
using tetfront_test::Run;
using tetfront_test::TempDir;
using tetfront_test::run_cli;

namespace {

// The cube [0, 1]^3, outward.
SurfaceSoup unit_cube() {
  SurfaceSoup s;
  for (int i = 0; i < 8; ++i)
    s.points.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  const std::vector<std::array<long long, 3>> t{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                                {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                                {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : t) s.faces.push_back({f[0], f[1], f[2]});
  return s;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const tetfront::DefectClass* holes_class(const CheckReport& r) { return r.find("holes_inside"); }

}  // namespace

TEST_CASE("check_surface: hole points inside, on and outside the volume", "[check][surface]") {
  SurfaceSoup cube = unit_cube();
  REQUIRE(tetfront::check_surface(cube).valid());
  CHECK(holes_class(tetfront::check_surface(cube)) == nullptr);  // no holes: no class

  SECTION("outside, one ulp off a face, is fine") {
    cube.holes.push_back({{std::nextafter(0.0, -1.0), 0.5, 0.5}, 1, 12});
    const CheckReport r = tetfront::check_surface(cube);
    REQUIRE(holes_class(r) != nullptr);
    CHECK(holes_class(r)->count == 0);
    CHECK(r.valid());
  }
  SECTION("inside and on a face are counted, each named with its line") {
    cube.holes.push_back({{0.25, 0.5, 0.5}, 3, 40});
    cube.holes.push_back({{0.0, 0.5, 0.5}, 4, 41});
    cube.holes.push_back({{2.0, 0.5, 0.5}, 5, 42});
    const CheckReport r = tetfront::check_surface(cube);
    REQUIRE(holes_class(r) != nullptr);
    CHECK(holes_class(r)->count == 2);
    CHECK_FALSE(r.valid());
    REQUIRE(holes_class(r)->first.size() == 2);
    CHECK(holes_class(r)->first[0].text ==
          "hole 3 at (0.25, 0.5, 0.5) (line 40) lies inside the volume");
    CHECK(holes_class(r)->first[1].text == "hole 4 at (0, 0.5, 0.5) (line 41) lies on the surface");
  }
  SECTION("an open surface leaves the holes undecided, not counted") {
    cube.faces.pop_back();
    cube.holes.push_back({{0.5, 0.5, 0.5}, 1, 0});
    const CheckReport r = tetfront::check_surface(cube);
    REQUIRE(holes_class(r) != nullptr);
    CHECK(holes_class(r)->count == 0);
    REQUIRE(r.find_figure("holes") != nullptr);
    CHECK(r.find_figure("holes")->text == "not decided (as outward)");
    CHECK_FALSE(r.valid());  // for the open boundary
  }
}

TEST_CASE("check_surface: region points must lie inside the volume, exactly", "[check][surface]") {
  SurfaceSoup cube = unit_cube();
  cube.region_points = {{{0.5, 0.5, 0.5}, 1, 50}, {{1.5, 0.5, 0.5}, 2, 51}, {{1, 0.5, 0.5}, 3, 0}};
  const CheckReport r = tetfront::check_surface(cube);
  const tetfront::DefectClass* c = r.find("regions_outside");
  REQUIRE(c != nullptr);
  CHECK(c->count == 2);
  REQUIRE(c->first.size() == 2);
  CHECK(c->first[0].text == "region 2 at (1.5, 0.5, 0.5) (line 51) lies outside the volume");
  CHECK(c->first[1].text == "region 3 at (1, 0.5, 0.5) lies on the surface");
  cube.region_points.resize(1);
  CHECK(tetfront::check_surface(cube).valid());
}

TEST_CASE("check_surface names each shell that faces the wrong way", "[check][surface]") {
  // The cube [0, 4]^3 with cavities [1, 2]^3 and [2.5, 3.5]^3 (faces 12-23, 24-35).
  SurfaceSoup s;
  for (const double scale : {4.0, 1.0, 1.0}) {
    const SurfaceSoup cube = unit_cube();
    const double shift = s.points.empty() ? 0.0 : (s.points.size() == 8 ? 1.0 : 2.5);
    const long long base = static_cast<long long>(s.points.size());
    for (const auto& p : cube.points)
      s.points.push_back({p[0] * scale + shift, p[1] * scale + shift, p[2] * scale + shift});
    for (const auto& f : cube.faces) s.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  const auto wrong_shells = [&](const SurfaceSoup& soup) {
    const CheckReport r = tetfront::check_surface(soup);
    const tetfront::DefectClass* c = r.find("not_outward");
    REQUIRE(c != nullptr);
    return *c;
  };
  SECTION("cavities facing outward: one defect each, by first face") {
    const tetfront::DefectClass c = wrong_shells(s);
    CHECK(c.count == 2);
    REQUIRE(c.first.size() == 2);
    CHECK(c.first[0].indices == std::vector<long long>{12});
    CHECK(c.first[1].indices == std::vector<long long>{24});
    CHECK(c.first[1].text == "the shell of face 24 (12 faces; 3 shells in all) faces the wrong way: "
                             "its normals point into the volume");
  }
  SECTION("one cavity turned into the cavity: the other is the one named") {
    for (std::size_t f = 12; f < 24; ++f) std::swap(s.faces[f][1], s.faces[f][2]);
    const tetfront::DefectClass c = wrong_shells(s);
    CHECK(c.count == 1);
    REQUIRE(c.first.size() == 1);
    CHECK(c.first[0].indices == std::vector<long long>{24});
  }
  SECTION("both turned: valid") {
    for (std::size_t f = 12; f < 36; ++f) std::swap(s.faces[f][1], s.faces[f][2]);
    CHECK(wrong_shells(s).count == 0);
    CHECK(tetfront::check_surface(s).valid());
  }
}

TEST_CASE("tetfront check SURFACE.poly tests its holes", "[check][surface][cli]") {
  const TempDir dir;
  const SurfaceSoup cube = unit_cube();
  std::ostringstream o;
  o << "8 3 0 0\n";
  for (std::size_t i = 0; i < cube.points.size(); ++i)
    o << i << " " << cube.points[i][0] << " " << cube.points[i][1] << " " << cube.points[i][2]
      << "\n";
  o << "12 0\n";
  for (const auto& f : cube.faces) o << "1\n3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  const std::string faces = o.str();  // 34 lines: the hole count is line 35, the hole 36
  const std::string inside = dir.file("in.poly"), outside = dir.file("out.poly");
  write_text(inside, faces + "1\n1 0.5 0.5 0.5\n");
  write_text(outside, faces + "1\n1 0.5 0.5 1.5\n");
  const Run bad = run_cli({"check", inside}, dir);
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.out, Contains("FAIL        1  hole points inside the volume or on the surface"));
  CHECK_THAT(bad.out, Contains("hole 1 at (0.5, 0.5, 0.5) (line 36) lies inside the volume"));
  const Run good = run_cli({"check", outside}, dir);
  CHECK(good.exit_code == 0);
  CHECK_THAT(good.out, Contains("verdict: valid"));
}
