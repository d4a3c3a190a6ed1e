// The SVG pictures: histogram binning, plane sections, and that the SVG
// renders (rsvg-convert, Debian librsvg2-bin) to a PNG of the SVG's size.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/histogram_svg.h"
#include "plot/slice_svg.h"
#include "plot/picture_size.h"
#include "test_support.h"
#include "tetfront/tetfront.h"

namespace plot = tetfront::plot;
using tetfront::TetMesh;
using tetfront_test::png_size;
using tetfront_test::svg_size;
using tetfront_test::TempDir;

namespace {

// The unit corner tet (0,0,0), (1,0,0), (0,1,0), (0,0,1).
TetMesh corner_tet() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  return m;
}

const TetMesh& meshed_cube() {
  static const TetMesh mesh = [] {
    tetfront::Options options;
    options.progress = false;
    const auto result =
        tetfront::mesh_surface(tetfront::read_surface(tetfront_test::data_path("cube_h5.off")), options);
    REQUIRE(result.status == tetfront::Status::ok);
    return result.mesh;
  }();
  return mesh;
}

// Shoelace area; positive for counter-clockwise corners.
double signed_area(const plot::SectionPolygon& s) {
  double twice = 0;
  for (std::size_t i = 0; i < s.corners.size(); ++i) {
    const auto& a = s.corners[i];
    const auto& b = s.corners[(i + 1) % s.corners.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return twice / 2;
}

double total_section_area(const TetMesh& mesh, const std::string& plane) {
  double area = 0;
  for (const auto& s : plot::section_polygons(mesh, plot::parse_slice_plane(plane))) {
    const double a = signed_area(s);
    CHECK(a > 0);
    area += a;
  }
  return area;
}

// Converts the SVG with rsvg-convert and returns the PNG's size.
std::pair<int, int> render(const std::string& svg, const TempDir& dir, const std::string& name) {
  const std::string svg_path = dir.file(name + ".svg"), png_path = dir.file(name + ".png");
  std::ofstream(svg_path, std::ios::binary) << svg;
  const std::string command = "rsvg-convert -o " + tetfront_test::shell_quoted(png_path) + " " +
                              tetfront_test::shell_quoted(svg_path);
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
  return png_size(tetfront_test::read_text(png_path));
}

}  // namespace

TEST_CASE("plot: bin_values counts values into equal bins", "[plot]") {
  const auto h = plot::bin_values({0.0, 0.1, 0.49, 0.5, 0.99, 1.0, 1.0 + 1e-12, -0.5, 2.0,
                                   std::nan("")},
                                  0, 1, 4);
  CHECK(h.counts == std::vector<std::size_t>{2, 1, 1, 3});  // 1 and 1+1e-12 fall in the last bin
  CHECK(h.outside == 2);
  CHECK(h.not_finite == 1);
  CHECK_THROWS_AS(plot::bin_values({}, 1, 1, 4), std::invalid_argument);
  CHECK_THROWS_AS(plot::bin_values({}, 0, 1, 0), std::invalid_argument);
}

TEST_CASE("plot: the normalised range starts at 0 and ends on a half", "[plot]") {
  CHECK(plot::normalised_range({0.2, 1.0, 2.3}) == std::pair<double, double>(0.0, 2.5));
  CHECK(plot::normalised_range({0.9, 1.1}) == std::pair<double, double>(0.0, 1.5));
  CHECK(plot::normalised_range({-0.2, 1.0}) == std::pair<double, double>(-0.5, 1.0));
}

TEST_CASE("plot: slice planes parse as AXIS=POS", "[plot]") {
  const auto p = plot::parse_slice_plane("y=-0.25");
  CHECK(p.axis == 1);
  CHECK(p.position == -0.25);
  CHECK(plot::parse_slice_plane("Z=1e-3").axis == 2);
  CHECK(plot::slice_plane_name(plot::parse_slice_plane("x=0.5")) == "x=0.5");
  for (const char* bad : {"", "z", "z=", "w=1", "z=abc", "z=1x", "z=nan", "z=inf", "zz=1"})
    CHECK_THROWS_AS(plot::parse_slice_plane(bad), std::invalid_argument);
}

TEST_CASE("plot: the section of one tet is its exact triangle", "[plot]") {
  const auto sections = plot::section_polygons(corner_tet(), plot::parse_slice_plane("z=0.5"));
  REQUIRE(sections.size() == 1);
  CHECK(sections[0].corners.size() == 3);
  CHECK(signed_area(sections[0]) == Approx(0.125));
  // Through a vertex: the quadrilateral cut of x = 0.25.
  const auto quads = plot::section_polygons(corner_tet(), plot::parse_slice_plane("x=0.25"));
  REQUIRE(quads.size() == 1);
  CHECK(signed_area(quads[0]) == Approx(0.5 * 0.75 * 0.75));
  // Outside the tet, and touching only its apex: nothing.
  CHECK(plot::section_polygons(corner_tet(), plot::parse_slice_plane("z=1.5")).empty());
  CHECK(plot::section_polygons(corner_tet(), plot::parse_slice_plane("z=1")).empty());
  TetMesh bad = corner_tet();
  bad.tets[0][3] = 4;
  CHECK_THROWS_AS(plot::section_polygons(bad, plot::parse_slice_plane("z=0.5")),
                  std::invalid_argument);
}

TEST_CASE("plot: a face in the plane is drawn once, by the tet below it", "[plot]") {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  const auto sections = plot::section_polygons(m, plot::parse_slice_plane("z=0"));
  REQUIRE(sections.size() == 1);
  CHECK(sections[0].tet == 1);
  CHECK(signed_area(sections[0]) == Approx(0.5));
}

TEST_CASE("plot: the sections of a meshed cube tile its cross-section once", "[plot]") {
  // z = 0.37 cuts through tets; z = 0.5 and x = 0.5 run along a plane of
  // surface vertices, where faces in the plane must be drawn exactly once.
  for (const char* plane : {"z=0.37", "z=0.5", "x=0.5", "y=0.8"}) {
    INFO(plane);
    CHECK(total_section_area(meshed_cube(), plane) == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("plot: the colour map runs from viridis' dark purple to its yellow", "[plot]") {
  CHECK(plot::quality_colour(0) == "#440154");
  CHECK(plot::quality_colour(0.5) == "#21918c");
  CHECK(plot::quality_colour(1) == "#fde725");
  CHECK(plot::quality_colour(-3) == "#440154");
  CHECK(plot::quality_colour(7) == "#fde725");
}

TEST_CASE("plot: both pictures render with rsvg-convert at their declared size", "[plot]") {
  TempDir dir("plot");
  const std::string histograms = plot::quality_histograms_svg(meshed_cube(), "cube_h5");
  const std::string slice = plot::slice_svg(meshed_cube(), plot::parse_slice_plane("z=0.5"),
                                            plot::Measure::eta, "cube_h5");
  CHECK(histograms == plot::quality_histograms_svg(meshed_cube(), "cube_h5"));  // deterministic
  CHECK_THAT(histograms, Catch::Contains("σ_min") && Catch::Contains("normalised V") &&
                             Catch::Contains("tets: " + std::to_string(meshed_cube().tets.size())));
  CHECK_THAT(slice, Catch::Contains("coloured by η") && Catch::Contains("<polygon"));
  for (const auto& [name, svg] : {std::pair{"histograms", histograms}, std::pair{"slice", slice}}) {
    INFO(name);
    const auto declared = svg_size(svg);
    CHECK(declared.first > 300);
    CHECK(declared.second > 300);
    CHECK(render(svg, dir, name) == declared);
  }
}

TEST_CASE("plot: the histograms count every tet and every edge", "[plot]") {
  const plot::QualitySamples s = plot::sample_quality(meshed_cube());
  const std::size_t tets = meshed_cube().tets.size();
  CHECK(s.sigma_min.size() == tets);
  CHECK(s.volume.size() == tets);
  const auto h = plot::bin_values(s.eta, 0, 1, 20);
  CHECK(std::accumulate(h.counts.begin(), h.counts.end(), std::size_t(0)) == tets);
  // Euler for a ball: V - E + F - T = 1.
  const std::size_t vertices = meshed_cube().points.size();
  const std::size_t faces = (4 * tets + meshed_cube().boundary.size()) / 2;
  CHECK(vertices + faces == s.edge_length.size() + tets + 1);
}
