#include "quality/tet_metrics.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using tetfront::Point;
namespace q = tetfront::quality;

namespace {

using Tet4 = std::array<Point, 4>;

// The regular tet with edge 2√2, positively oriented.
Tet4 regular_tet() { return {Point(1, 1, 1), Point(1, -1, -1), Point(-1, -1, 1), Point(-1, 1, -1)}; }

Tet4 right_corner() { return {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)}; }

// Four points of a unit square, the two of one diagonal lifted by h:
// all edges nearly equal, volume nearly 0.
Tet4 sliver(double h) { return {Point(0, 0, 0), Point(1, 1, 0), Point(0, 1, h), Point(1, 0, h)}; }

double volume(const Tet4& t) { return q::signed_volume(t[0], t[1], t[2], t[3]); }
double sigma(const Tet4& t) { return q::sigma_min(t[0], t[1], t[2], t[3]); }
double rho(const Tet4& t) { return q::radius_ratio(t[0], t[1], t[2], t[3]); }
double eta(const Tet4& t) { return q::mean_ratio(t[0], t[1], t[2], t[3]); }
std::array<double, 6> dihedrals(const Tet4& t) {
  auto a = q::dihedral_angles_deg(t[0], t[1], t[2], t[3]);
  std::sort(a.begin(), a.end());
  return a;
}

Tet4 transformed(const Tet4& t, double scale, double dx, double dy, double dz) {
  Tet4 out;
  for (int i = 0; i < 4; ++i)
    out[i] = Point(scale * t[i].x() + dx, scale * t[i].y() + dy, scale * t[i].z() + dz);
  return out;
}

const double kDegree = 180.0 / M_PI;

}  // namespace

TEST_CASE("regular tet: every shape measure is 1, every dihedral acos(1/3)", "[metrics]") {
  const Tet4 t = regular_tet();
  REQUIRE(volume(t) == Approx(16.0 / 6.0));  // edge 2√2: V = a³ / (6√2)
  CHECK(sigma(t) == Approx(1.0).epsilon(1e-12));
  CHECK(rho(t) == Approx(1.0).epsilon(1e-12));
  CHECK(eta(t) == Approx(1.0).epsilon(1e-12));
  for (const double angle : dihedrals(t)) CHECK(angle == Approx(std::acos(1.0 / 3.0) * kDegree));
  CHECK(dihedrals(t)[0] == Approx(70.528779).epsilon(1e-7));
}

TEST_CASE("right-corner tet: known closed forms", "[metrics]") {
  const Tet4 t = right_corner();
  CHECK(volume(t) == Approx(1.0 / 6.0));
  // eta = 12 (3V)^(2/3) / Σℓ², V = 1/6, Σℓ² = 3·1 + 3·2 = 9.
  CHECK(eta(t) == Approx(12.0 * std::pow(0.5, 2.0 / 3.0) / 9.0).epsilon(1e-14));
  CHECK(eta(t) == Approx(0.8399473666).epsilon(1e-9));
  // r = 3V / A = 1 / (3 + √3), R = √3 / 2, so rho = 3 r / R = √3 - 1.
  CHECK(rho(t) == Approx(std::sqrt(3.0) - 1.0).epsilon(1e-14));
  // Solid angle pi/2 at the corner, 2 atan(3 - 2√2) at the other three.
  const auto omega = q::solid_angles(t[0], t[1], t[2], t[3]);
  CHECK(omega[0] == Approx(M_PI / 2));
  const double small = 2.0 * std::atan(3.0 - 2.0 * std::sqrt(2.0));
  for (int i = 1; i < 4; ++i) CHECK(omega[i] == Approx(small).epsilon(1e-14));
  CHECK(sigma(t) == Approx(small / std::acos(23.0 / 27.0)).epsilon(1e-14));
  const auto a = dihedrals(t);
  for (int i = 0; i < 3; ++i) CHECK(a[i] == Approx(std::acos(1.0 / std::sqrt(3.0)) * kDegree));
  for (int i = 0; i < 3; ++i) CHECK(a[i] == Approx(54.7356103).epsilon(1e-8));
  for (int i = 3; i < 6; ++i) CHECK(a[i] == Approx(90.0).epsilon(1e-14));
}

TEST_CASE("sliver: small shape measures, dihedrals near 0 and 180", "[metrics]") {
  const Tet4 t = sliver(1e-4);
  REQUIRE(volume(t) == Approx(1e-4 / 3));
  CHECK(sigma(t) < 1e-2);
  CHECK(rho(t) < 1e-2);
  CHECK(eta(t) < 1e-2);
  CHECK(sigma(t) > 0);
  const auto a = dihedrals(t);
  for (int i = 0; i < 4; ++i) CHECK(a[i] < 0.5);
  for (int i = 4; i < 6; ++i) CHECK(a[i] > 179.5);
}

TEST_CASE("coplanar and coincident tets measure 0", "[metrics]") {
  const Tet4 flat = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0)};
  const Tet4 repeated = {Point(0, 0, 0), Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  const Tet4 collapsed = {Point(2, 3, 4), Point(2, 3, 4), Point(2, 3, 4), Point(2, 3, 4)};
  for (const Tet4& t : {flat, repeated, collapsed}) {
    CHECK(volume(t) == 0.0);
    CHECK(sigma(t) == 0.0);
    CHECK(rho(t) == 0.0);
    CHECK(eta(t) == 0.0);
    for (const double angle : dihedrals(t)) {
      CHECK(std::isfinite(angle));
      CHECK(angle >= 0.0);
      CHECK(angle <= 180.0);
    }
  }
  // A flat quad's dihedrals are 0 (wings on one side) or 180 (opposite sides).
  for (const double angle : dihedrals(flat)) CHECK((angle == Approx(0.0).margin(1e-9) || angle == Approx(180.0)));
}

TEST_CASE("shape measures are invariant under scaling and translation", "[metrics]") {
  const Tet4 t = {Point(0.1, 0.2, 0.05), Point(1.3, 0.1, 0.2), Point(0.4, 0.9, 0.1),
                  Point(0.5, 0.4, 1.1)};
  REQUIRE(volume(t) > 0);
  for (const double scale : {1e-4, 0.5, 3.0, 1e5}) {
    const Tet4 u = transformed(t, scale, 1e3, -7.0, 2.5);
    CAPTURE(scale);
    CHECK(volume(u) == Approx(volume(t) * scale * scale * scale).epsilon(1e-6));
    CHECK(sigma(u) == Approx(sigma(t)).epsilon(1e-6));
    CHECK(rho(u) == Approx(rho(t)).epsilon(1e-6));
    CHECK(eta(u) == Approx(eta(t)).epsilon(1e-6));
    const auto a = dihedrals(t), b = dihedrals(u);
    for (int i = 0; i < 6; ++i) CHECK(b[i] == Approx(a[i]).epsilon(1e-6));
  }
}

TEST_CASE("inverted tet: negative volume, sigma_min 0", "[metrics]") {
  Tet4 t = right_corner();
  std::swap(t[1], t[2]);
  CHECK(volume(t) == Approx(-1.0 / 6.0));
  CHECK(sigma(t) == 0.0);
  // rho and eta measure the shape only: unchanged by the orientation.
  CHECK(rho(t) == Approx(rho(right_corner())));
  CHECK(eta(t) == Approx(eta(right_corner())));
  CHECK(dihedrals(t) == dihedrals(right_corner()));
}

TEST_CASE("shape measures stay within [0, 1]", "[metrics]") {
  // A deterministic spread of tets, from good to needle-like and flat.
  for (int i = 1; i <= 200; ++i) {
    const double s = i / 200.0;
    const Tet4 t = {Point(0, 0, 0), Point(1, 0, 0), Point(s, 1.0 / i, 0),
                    Point(0.5 * s, 0.3 * s, s * s)};
    CAPTURE(i);
    for (const double m : {sigma(t), rho(t), eta(t)}) {
      CHECK(m >= 0.0);
      CHECK(m <= 1.0);
    }
  }
}

TEST_CASE("sigma_min is the smallest of the four solid angles", "[metrics]") {
  // Random tets, slivers, needles and caps: the one-atan2 form agrees with
  // the four angles of solid_angles.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  int positive = 0;
  for (int n = 0; n < 2000; ++n) {
    Tet4 t;
    for (Point& p : t) p = Point(coordinate(random), coordinate(random), coordinate(random));
    if (n % 4 == 1) t[3] = Point(t[0].x() + 1e-3 * t[3].x(), t[0].y(), t[0].z());  // needle
    if (n % 4 == 2) t[3] = CGAL::midpoint(t[1], t[2]) + 1e-4 * (t[3] - CGAL::ORIGIN);  // cap
    if (volume(t) <= 0) std::swap(t[0], t[1]);
    if (volume(t) <= 0) {
      CHECK(sigma(t) == 0);
      continue;
    }
    ++positive;
    const auto omega = q::solid_angles(t[0], t[1], t[2], t[3]);
    const double smallest = *std::min_element(omega.begin(), omega.end());
    CHECK(sigma(t) == Approx(smallest / std::acos(23.0 / 27.0)).epsilon(1e-9).margin(1e-12));
  }
  CHECK(positive > 1900);
  CHECK(sigma(sliver(0)) == 0);  // flat
}

TEST_CASE("SigmaMinThreshold says whether sigma_min reaches q", "[metrics]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  int reached = 0, missed = 0;
  for (const double q : {0.0, 0.05, 0.2, 0.4, 0.6, 0.9, 1.0}) {
    const q::SigmaMinThreshold threshold(q);
    for (int n = 0; n < 500; ++n) {
      Tet4 t;
      for (Point& p : t) p = Point(coordinate(random), coordinate(random), coordinate(random));
      const double s = sigma(t);
      if (std::abs(s - q) < 1e-9) continue;  // a tie within rounding decides nothing
      CHECK(threshold.reached_by(t[0], t[1], t[2], t[3]) == (s >= q));
      (s >= q ? reached : missed)++;
    }
    const Tet4 regular = regular_tet();  // sigma 1, up to rounding
    if (q < 1) CHECK(threshold.reached_by(regular[0], regular[1], regular[2], regular[3]));
    const Tet4 flat = sliver(0);
    CHECK(threshold.reached_by(flat[0], flat[1], flat[2], flat[3]) == (q <= 0));
  }
  CHECK(reached > 100);
  CHECK(missed > 100);
}

namespace {

// The best η over a grid of apexes above (a, b, c), refined twice around the
// best: a search that knows nothing of the closed form.
double best_eta_by_search(const Point& a, const Point& b, const Point& c) {
  const tetfront::Vector n0 = CGAL::cross_product(b - a, c - a);
  const tetfront::Vector n = n0 / std::sqrt(n0.squared_length());
  const tetfront::Vector u0 = b - a;
  const tetfront::Vector u = u0 / std::sqrt(u0.squared_length());
  const tetfront::Vector w = CGAL::cross_product(n, u);
  const Point g = CGAL::centroid(a, b, c);
  const double l = std::sqrt(u0.squared_length());
  double best = 0, bx = 0, by = 0, bz = l;
  for (double span : {1.0 * l, 0.1 * l, 0.01 * l}) {
    const double cx = bx, cy = by, cz = bz;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j)
        for (int k = -10; k <= 10; ++k) {
          const double x = cx + span * i / 10, y = cy + span * j / 10, z = cz + span * k / 10;
          if (z <= 0) continue;
          const double e = q::mean_ratio(a, b, c, g + x * u + y * w + z * n);
          if (e > best) best = e, bx = x, by = y, bz = z;
        }
  }
  return best;
}

}  // namespace

TEST_CASE("best_mean_ratio_on_triangle: the regular tet's face gives 1", "[quality]") {
  const Tet4 t = regular_tet();
  CHECK(q::best_mean_ratio_on_triangle(t[0], t[1], t[2]) == Approx(1.0).epsilon(1e-12));
  CHECK(q::best_mean_ratio_on_triangle(t[1], t[3], t[2]) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("best_mean_ratio_on_triangle: no apex found by search beats it", "[quality]") {
  const std::vector<std::array<Point, 3>> triangles = {
      {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)},       // right isosceles
      {Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 0.1, 0)},   // obtuse, flat
      {Point(0, 0, 0), Point(3, 0, 0), Point(0.2, 0.3, 0.1)},  // long, tilted
      {Point(2, 1, -1), Point(2.5, 1.2, -0.4), Point(1.7, 1.9, -0.8)}};
  for (const auto& t : triangles) {
    const double closed_form = q::best_mean_ratio_on_triangle(t[0], t[1], t[2]);
    const double searched = best_eta_by_search(t[0], t[1], t[2]);
    CAPTURE(closed_form, searched);
    CHECK(closed_form >= searched - 1e-12);
    CHECK(closed_form == Approx(searched).margin(1e-4));
  }
  // The right isosceles triangle's best: 6 (A z)^(2/3) / E with A = 1/2,
  // E = 4, z = sqrt(8/9).
  CHECK(q::best_mean_ratio_on_triangle(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)) ==
        Approx(6.0 * std::cbrt(std::pow(0.5 * std::sqrt(8.0 / 9.0), 2)) / 4.0));
}

TEST_CASE("best_mean_ratio_on_triangle: invariant, and 0 on degenerate triangles",
          "[quality]") {
  const Point a(0.1, 0.2, 0.3), b(1.4, 0.1, 0.2), c(0.5, 1.1, -0.2);
  const double base = q::best_mean_ratio_on_triangle(a, b, c);
  CHECK(base > 0);
  CHECK(base < 1);
  const auto moved = [](const Point& p) { return Point(1e6 * p.x() + 3, 1e6 * p.y() - 2, 1e6 * p.z()); };
  CHECK(q::best_mean_ratio_on_triangle(moved(a), moved(b), moved(c)) == Approx(base).epsilon(1e-9));
  CHECK(q::best_mean_ratio_on_triangle(b, c, a) == Approx(base).epsilon(1e-12));
  CHECK(q::best_mean_ratio_on_triangle(a, c, b) == Approx(base).epsilon(1e-12));
  CHECK(q::best_mean_ratio_on_triangle(Point(0, 0, 0), Point(1, 1, 1), Point(2, 2, 2)) == 0.0);
  CHECK(q::best_mean_ratio_on_triangle(a, a, c) == 0.0);
  CHECK(q::best_mean_ratio_on_triangle(a, a, a) == 0.0);
}
