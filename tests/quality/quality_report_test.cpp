#include "quality/quality_report.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/json_writer.h"
#include "quality/tet_metrics.h"

using tetfront::Point3;
using tetfront::Tet;
using tetfront::TetMesh;
namespace q = tetfront::quality;

namespace {

double signed_volume(const TetMesh& m, const Tet& t) {
  auto p = [&](int v) { return tetfront::Point(m.points[v][0], m.points[v][1], m.points[v][2]); };
  return q::signed_volume(p(t[0]), p(t[1]), p(t[2]), p(t[3]));
}

// The right-corner tet and, glued on its slanted face, the regular tet
// (1,0,0), (0,1,0), (0,0,1), (1,1,1) of volume 1/3.
TetMesh two_tets() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  return m;
}

// The unit cube split into the six tets around its diagonal 0-7; vertex
// x + 2y + 4z is at (x, y, z).
TetMesh cube_six_tets() {
  TetMesh m;
  for (int v = 0; v < 8; ++v) m.points.push_back({double(v & 1), double((v >> 1) & 1), double(v >> 2)});
  const int axis[3] = {1, 2, 4};
  int perm[3] = {0, 1, 2};
  do {
    const int a = axis[perm[0]], b = a + axis[perm[1]];
    Tet t = {0, a, b, 7};
    if (signed_volume(m, t) < 0) std::swap(t[1], t[2]);
    m.tets.push_back(t);
  } while (std::next_permutation(perm, perm + 3));
  return m;
}

const char* const kMeasures[] = {"edge_length", "volume", "sigma_min", "rho", "eta", "dihedral"};
const char* const kStatKeys[] = {"min", "mean", "max", "std", "frac_above_half",
                                 "norm_min", "norm_max", "norm_std"};

}  // namespace

TEST_CASE("two tets: counts and statistics", "[quality]") {
  const q::QualityReport r = q::measure_quality(two_tets());
  CHECK(r.vertices == 5);
  CHECK(r.tets == 2);
  CHECK(r.edges == 9);  // 6 + 6 - 3 shared
  CHECK(r.faces == 7);  // 4 + 4 - 1 shared

  // Edges: three of length 1, six of length √2.
  const double mean_l = (3 + 6 * std::sqrt(2.0)) / 9;
  CHECK(r.edge_length.count == 9);
  CHECK(r.edge_length.min == Approx(1.0));
  CHECK(r.edge_length.max == Approx(std::sqrt(2.0)));
  CHECK(r.edge_length.mean == Approx(mean_l));
  const double var_l = (3 * (1 - mean_l) * (1 - mean_l) +
                        6 * (std::sqrt(2.0) - mean_l) * (std::sqrt(2.0) - mean_l)) / 9;
  CHECK(r.edge_length.std == Approx(std::sqrt(var_l)));
  CHECK(r.edge_length.norm_min == Approx(1.0 / mean_l));
  CHECK(r.edge_length.norm_max == Approx(std::sqrt(2.0) / mean_l));
  CHECK(r.edge_length.norm_std == Approx(std::sqrt(var_l) / mean_l));
  CHECK(r.edge_length.frac_above_half == 1.0);

  // Volumes 1/6 and 1/3.
  CHECK(r.volume.min == Approx(1.0 / 6));
  CHECK(r.volume.max == Approx(1.0 / 3));
  CHECK(r.volume.mean == Approx(0.25));
  CHECK(r.volume.std == Approx(1.0 / 12));
  CHECK(r.volume.norm_min == Approx(2.0 / 3));
  CHECK(r.volume.norm_max == Approx(4.0 / 3));
  CHECK(r.volume.norm_std == Approx(1.0 / 3));

  // The second tet is regular.
  CHECK(r.sigma_min.max == Approx(1.0));
  CHECK(r.rho.max == Approx(1.0));
  CHECK(r.eta.max == Approx(1.0));
  CHECK(r.rho.min == Approx(std::sqrt(3.0) - 1));
  CHECK(r.rho.mean == Approx(std::sqrt(3.0) / 2));
  CHECK(r.eta.min == Approx(12 * std::pow(0.5, 2.0 / 3) / 9));
  CHECK(r.sigma_min.frac_above_half == 1.0);
  CHECK(r.rho.frac_above_half == 1.0);
  CHECK(r.eta.frac_above_half == 1.0);

  // Dihedrals: 3 x 90, 3 x 54.74 and 6 x 70.53 degrees.
  CHECK(r.dihedral.count == 12);
  CHECK(r.dihedral.min == Approx(54.7356103));
  CHECK(r.dihedral.max == Approx(90.0));
  CHECK(r.dihedrals_below_10_deg == 0);
}

TEST_CASE("cube in six tets: counts satisfy Euler, volumes are equal", "[quality]") {
  const TetMesh m = cube_six_tets();
  for (const Tet& t : m.tets) REQUIRE(signed_volume(m, t) == Approx(1.0 / 6));
  const q::QualityReport r = q::measure_quality(m);
  CHECK(r.vertices == 8);
  CHECK(r.tets == 6);
  CHECK(r.edges == 19);  // 12 sides, 6 face diagonals, the main diagonal
  CHECK(r.faces == 18);  // 12 boundary + 6 interior
  CHECK(long(r.vertices) - long(r.edges) + long(r.faces) - long(r.tets) == 1);
  CHECK(r.edge_length.min == Approx(1.0));
  CHECK(r.edge_length.max == Approx(std::sqrt(3.0)));
  CHECK(r.edge_length.mean == Approx((12 + 6 * std::sqrt(2.0) + std::sqrt(3.0)) / 19));
  CHECK(r.volume.mean == Approx(1.0 / 6));
  CHECK(r.volume.std == Approx(0.0).margin(1e-15));
  CHECK(r.volume.norm_std == Approx(0.0).margin(1e-14));
  CHECK(r.volume.norm_min == Approx(1.0));
  // All six tets are congruent.
  CHECK(r.sigma_min.min == Approx(r.sigma_min.max));
  CHECK(r.eta.min == Approx(r.eta.max));
  CHECK(r.dihedral.count == 36);
  CHECK(r.dihedral.min == Approx(45.0));
  CHECK(r.dihedral.max == Approx(90.0));
}

TEST_CASE("a mesh of side 2^-600 or 2^200 measures as the unit one, lengths scaled",
          "[quality]") {
  // Unscaled, its squared lengths and volumes under- or overflow.
  const TetMesh unit = cube_six_tets();
  const q::QualityReport base = q::measure_quality(unit);
  for (int k : {-600, 200}) {
    INFO("side 2^" << k);
    TetMesh m = unit;
    for (Point3& p : m.points)
      for (double& x : p) x = std::ldexp(x, k);
    const q::QualityReport r = q::measure_quality(m);
    CHECK(r.eta.mean == base.eta.mean);
    CHECK(r.eta.min == base.eta.min);
    CHECK(r.sigma_min.mean == base.sigma_min.mean);
    CHECK(r.rho.mean == base.rho.mean);
    CHECK(r.dihedral.min == base.dihedral.min);
    CHECK(r.edge_length.max == std::ldexp(base.edge_length.max, k));
    CHECK(r.edge_length.mean == std::ldexp(base.edge_length.mean, k));
    CHECK(r.volume.mean == std::ldexp(base.volume.mean, 3 * k));
    CHECK(r.volume.norm_min == base.volume.norm_min);
    CHECK(q::measure_shapes(m).eta.mean == base.eta.mean);
  }
}

TEST_CASE("shared and duplicated elements are counted once", "[quality]") {
  TetMesh m = two_tets();
  m.tets.push_back(m.tets[0]);
  const q::QualityReport r = q::measure_quality(m);
  CHECK(r.tets == 3);
  CHECK(r.edges == 9);
  CHECK(r.faces == 7);
}

TEST_CASE("a sliver shows in the dihedral count and the fractions", "[quality]") {
  TetMesh m;
  const double h = 1e-3;
  m.points = {{0, 0, 0}, {1, 1, 0}, {0, 1, h}, {1, 0, h}};
  m.tets = {{0, 1, 2, 3}};
  const q::QualityReport r = q::measure_quality(m);
  CHECK(r.dihedrals_below_10_deg == 4);
  CHECK(r.tets_with_dihedral_below_10_deg == 1);
  CHECK(r.sigma_min.frac_above_half == 0.0);
  CHECK(r.rho.frac_above_half == 0.0);
  CHECK(r.eta.frac_above_half == 0.0);
  CHECK(r.dihedral.frac_above_half == Approx(2.0 / 6));  // two angles near 180 > μ/2
}

TEST_CASE("an empty mesh gives zero counts and undefined statistics", "[quality]") {
  const q::QualityReport r = q::measure_quality(TetMesh{});
  CHECK(r.vertices == 0);
  CHECK(r.edges == 0);
  CHECK(r.tets == 0);
  CHECK(std::isnan(r.volume.mean));
  CHECK(std::isnan(r.edge_length.frac_above_half));
  const std::string json = q::to_json(r);
  CHECK(json.find("\"mean\": null") != std::string::npos);
  CHECK(json.find("nan") == std::string::npos);
  CHECK_NOTHROW(q::format_table(r));
}

TEST_CASE("a vertex index out of range is refused", "[quality]") {
  TetMesh m = two_tets();
  m.tets.push_back({0, 1, 2, 5});
  CHECK_THROWS_AS(q::measure_quality(m), std::invalid_argument);
  m.tets.back() = {0, 1, -1, 2};
  CHECK_THROWS_AS(q::measure_quality(m), std::invalid_argument);
}

TEST_CASE("measure_shapes gives measure_quality's η and dihedral figures", "[quality]") {
  TetMesh m = cube_six_tets();
  const double h = 1e-3;  // and a sliver beside it, for the below-10° counts
  const int base = int(m.points.size());
  for (const Point3& p : std::vector<Point3>{{2, 0, 0}, {3, 1, 0}, {2, 1, h}, {3, 0, h}})
    m.points.push_back(p);
  m.tets.push_back({base, base + 1, base + 2, base + 3});
  const q::QualityReport full = q::measure_quality(m);
  const q::ShapeReport shapes = q::measure_shapes(m);
  CHECK(shapes.tets == full.tets);
  for (const auto& [lean, whole] : {std::pair{shapes.eta, full.eta},
                                    std::pair{shapes.dihedral, full.dihedral}}) {
    CHECK(lean.count == whole.count);
    CHECK(lean.min == whole.min);  // the same functions: equal, not close
    CHECK(lean.mean == whole.mean);
    CHECK(lean.max == whole.max);
    CHECK(lean.std == whole.std);
    CHECK(lean.frac_above_half == whole.frac_above_half);
  }
  CHECK(shapes.dihedrals_below_10_deg == 4);
  CHECK(shapes.dihedrals_below_10_deg == full.dihedrals_below_10_deg);
  CHECK(shapes.tets_with_dihedral_below_10_deg == 1);
  m.tets.push_back({0, 1, 2, int(m.points.size())});
  CHECK_THROWS_AS(q::measure_shapes(m), std::invalid_argument);
}

TEST_CASE("the JSON has every key, in a fixed order", "[quality][json]") {
  const q::QualityReport r = q::measure_quality(cube_six_tets());
  const std::string json = q::to_json(r);
  CHECK(json == q::to_json(q::measure_quality(cube_six_tets())));
  CHECK(json.front() == '{');
  CHECK(json.back() == '}');
  CHECK(json.find("\"vertices\": 8,") != std::string::npos);
  CHECK(json.find("\"edges\": 19,") != std::string::npos);
  CHECK(json.find("\"faces\": 18,") != std::string::npos);
  CHECK(json.find("\"tets\": 6,") != std::string::npos);
  CHECK(json.find("\"dihedrals_below_10_deg\": 0,") != std::string::npos);
  std::size_t previous = 0;
  for (const char* measure : kMeasures) {
    CAPTURE(measure);
    const std::size_t at = json.find("\"" + std::string(measure) + "\": {");
    REQUIRE(at != std::string::npos);
    CHECK(at > previous);
    previous = at;
    const std::size_t end = json.find('}', at);
    std::size_t key_previous = at;
    for (const char* key : kStatKeys) {
      CAPTURE(key);
      const std::size_t key_at = json.find("\"" + std::string(key) + "\": ", at);
      CHECK(key_at < end);
      CHECK(key_at > key_previous);
      key_previous = key_at;
    }
  }
  // Numbers are printed with %.17g: the mean volume 1/6 reads back exactly.
  CHECK(json.find("\"mean\": 0.16666666666666666") != std::string::npos);

  // The CLI adds its own keys to the same object.
  tetfront::io::JsonObject object = q::to_json_object(r);
  object.add("converged", true).add("stage1_tets", 6).add("seconds", 0.25);
  const std::string combined = object.str();
  CHECK(combined.find("\"converged\": true") != std::string::npos);
  CHECK(combined.find("\"seconds\": 0.25\n}") != std::string::npos);
}

TEST_CASE("the table has the paper's rows and columns", "[quality]") {
  const std::string table = q::format_table(q::measure_quality(two_tets()));
  CHECK(table.find("vertices 5  edges 9  faces 7  tets 2") != std::string::npos);
  for (const char* row : {"\nℓ ", "\nV ", "\nσ_min ", "\nρ ", "\nη ", "\ndihedral "})
    CHECK(table.find(row) != std::string::npos);
  for (const char* column : {"min", "μ", "max", "σ", "norm min", "norm max", "norm σ", "frac>0.5"})
    CHECK(table.find(column) != std::string::npos);
  CHECK(table.find("0 below 10°") != std::string::npos);
  // Every row has the same width in columns (code points).
  auto columns = [](const std::string& line) {
    return std::count_if(line.begin(), line.end(),
                         [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
  };
  std::size_t start = table.find('\n') + 1;
  const std::size_t header_end = table.find('\n', start);
  const auto width = columns(table.substr(start, header_end - start));
  for (int row = 0; row < 6; ++row) {
    start = table.find('\n', start) + 1;
    const std::size_t end = table.find('\n', start);
    CHECK(columns(table.substr(start, end - start)) == width);
  }
}

// The JSON writer (src/io/json_writer.h) is tested here with its one user.
TEST_CASE("JsonObject: escaping, nesting, numbers, order", "[json]") {
  using tetfront::io::JsonArray;
  using tetfront::io::JsonObject;
  JsonObject inner;
  inner.add("x", 0.1).add("inf", HUGE_VAL).add("nan", std::nan(""));
  JsonArray list;
  list.push("a").push(std::size_t(3)).push(false).push(JsonObject());
  JsonObject o;
  o.add("text", "quote \" backslash \\ newline \n tab \t bell \x07 é");
  o.add("literal", "is a string, not a bool");
  o.add("count", std::size_t(18161)).add("negative", -4).add("zero", -0.0);
  o.add("inner", inner).add("list", list).add("empty", JsonArray());
  CHECK(o.str() ==
        "{\n"
        "  \"text\": \"quote \\\" backslash \\\\ newline \\n tab \\t bell \\u0007 é\",\n"
        "  \"literal\": \"is a string, not a bool\",\n"
        "  \"count\": 18161,\n"
        "  \"negative\": -4,\n"
        "  \"zero\": -0,\n"
        "  \"inner\": {\n"
        "    \"x\": 0.10000000000000001,\n"
        "    \"inf\": null,\n"
        "    \"nan\": null\n"
        "  },\n"
        "  \"list\": [\n"
        "    \"a\",\n"
        "    3,\n"
        "    false,\n"
        "    {}\n"
        "  ],\n"
        "  \"empty\": []\n"
        "}");
  CHECK(o.contains("inner"));
  CHECK_FALSE(o.contains("missing"));
  CHECK_THROWS_AS(o.add("count", 1), std::logic_error);
  CHECK(JsonObject().str() == "{}");
}

TEST_CASE("printable_fraction: a shortfall never prints as the whole") {
  CHECK(q::printable_fraction(1.0, 1e-4) == 1.0);
  CHECK(q::printable_fraction(0.5, 1e-4) == 0.5);
  CHECK(q::printable_fraction(0.0, 1e-4) == 0.0);
  CHECK(std::isnan(q::printable_fraction(std::nan(""), 1e-4)));
  const double one_short = 1.0 - 1.0 / 37179;  // one tet of 37,179
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.2f", 100.0 * one_short);
  REQUIRE(std::string(percent) == "100.00");  // what plain rounding prints
  std::snprintf(percent, sizeof percent, "%.2f", 100.0 * q::printable_fraction(one_short, 1e-4));
  CHECK(std::string(percent) == "99.99");
}

TEST_CASE("format_table: one flat tet among 30,000 regular ones is not 100% above 0.5") {
  TetMesh m;
  m.points = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {0.4, 0.4, 0.2}};
  for (int i = 0; i < 30000; ++i) m.tets.push_back({0, 1, 2, 3});  // regular
  m.tets.push_back({0, 1, 2, 4});  // nearly on the plane x + y + z = 1
  if (signed_volume(m, m.tets.back()) < 0) std::swap(m.tets.back()[1], m.tets.back()[2]);
  const q::QualityReport r = q::measure_quality(m);
  REQUIRE(r.eta.frac_above_half == Approx(30000.0 / 30001));
  const std::string table = q::format_table(r);
  const std::size_t row = table.find("\nη ");
  REQUIRE(row != std::string::npos);
  const std::string line = table.substr(row + 1, table.find('\n', row + 1) - row - 1);
  CHECK(line.substr(line.size() - 10) == " 9.999e-01");
}

TEST_CASE("boundary faces: the tet on each boundary triangle against its best", "[quality]") {
  TetMesh m = two_tets();
  // The right corner's three faces at the origin are on the boundary, the
  // slanted face is shared, and two faces of the regular tet are boundary too.
  m.boundary = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 4}, {2, 3, 4}};
  const q::BoundaryFaceReport b = q::measure_boundary_faces(m);
  CHECK(b.triangles == 5);
  CHECK(b.tets == 5);
  const auto p = [&](int v) { return tetfront::Point(m.points[v][0], m.points[v][1], m.points[v][2]); };
  const double corner = q::mean_ratio(p(0), p(1), p(2), p(3));
  CHECK(b.eta_mean == Approx((3 * corner + 2 * 1.0) / 5));
  const double right_face = q::best_mean_ratio_on_triangle(p(0), p(1), p(2));
  CHECK(b.eta_bound_mean == Approx((3 * right_face + 2 * 1.0) / 5));
  CHECK(b.eta_bound_mean >= b.eta_mean);
  // Also in the report, its table and its JSON.
  const q::QualityReport r = q::measure_quality(m);
  CHECK(r.boundary_faces.tets == 5);
  CHECK(q::format_table(r).find("boundary: 5 tets on its 5 triangles") != std::string::npos);
  CHECK(q::to_json(r).find("\"boundary_faces\": {") != std::string::npos);
}

TEST_CASE("boundary faces: none without triangles; a triangle of no tet is not counted",
          "[quality]") {
  TetMesh m = two_tets();
  CHECK(q::measure_boundary_faces(m).tets == 0);
  CHECK(std::isnan(q::measure_boundary_faces(m).eta_mean));
  CHECK(q::format_table(q::measure_quality(m)).find("boundary:") == std::string::npos);
  m.boundary = {{0, 2, 1}, {0, 1, 4}};  // the second is no face of a tet
  const q::BoundaryFaceReport b = q::measure_boundary_faces(m);
  CHECK(b.triangles == 2);
  CHECK(b.tets == 1);
  m.boundary.push_back({0, 1, 9});
  CHECK_THROWS_AS(q::measure_boundary_faces(m), std::invalid_argument);
}
