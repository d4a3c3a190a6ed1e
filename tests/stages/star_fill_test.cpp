// The kernel centre of the star fill: found inside a star-shaped set of
// faces, and refused, without a crash, where no plane can be written; and
// the validity test of its tets, with a probe kept across faces or not.
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <catch2/catch.hpp>

#include "chazelle_polyhedron.h"
#include "stages/build_state.h"
#include "stages/star_fill.h"
#include "tetfront/tetfront.h"

using tetfront::Point;
using tetfront::Vector;

namespace {

using Faces = std::vector<std::array<int, 3>>;

// The four faces of tet `points`, each with the opposite vertex on its positive side.
Faces inward_faces(const std::vector<Point>& p) {
  Faces faces;
  for (int k = 0; k < 4; ++k) {
    std::array<int, 3> f{};
    for (int i = 0, j = 0; i < 4; ++i)
      if (i != k) f[j++] = i;
    if (CGAL::orientation(p[f[0]], p[f[1]], p[f[2]], p[k]) != CGAL::POSITIVE) std::swap(f[1], f[2]);
    faces.push_back(f);
  }
  return faces;
}

bool sees_all(const std::vector<Point>& p, const Faces& faces, const Point& x) {
  for (const auto& f : faces)
    if (CGAL::orientation(p[f[0]], p[f[1]], p[f[2]], x) != CGAL::POSITIVE) return false;
  return true;
}

}  // namespace

TEST_CASE("kernel centre: inside a tet, seen by every face", "[stages][star_fill]") {
  const std::vector<Point> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Faces faces = inward_faces(p);
  const std::optional<Point> centre = tetfront::stages::kernel_centre(p, faces);
  REQUIRE(centre);
  CHECK(sees_all(p, faces, *centre));
  // The Chebyshev centre of this tet is its incentre, at r = 1 / (3 + sqrt 3).
  const double r = 1.0 / (3.0 + std::sqrt(3.0));
  CHECK(centre->x() == Approx(r).epsilon(1e-9));
  CHECK(centre->y() == Approx(r).epsilon(1e-9));
  CHECK(centre->z() == Approx(r).epsilon(1e-9));
}

TEST_CASE("kernel centre: two faces turned away from each other have no kernel",
          "[stages][star_fill]") {
  // z >= 0 and z <= -1 at once.
  const std::vector<Point> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {1, 0, -1}, {0, 1, -1}};
  const Faces faces{{0, 1, 2}, {3, 5, 4}};
  REQUIRE(CGAL::orientation(p[0], p[1], p[2], Point(0, 0, 1)) == CGAL::POSITIVE);
  REQUIRE(CGAL::orientation(p[3], p[5], p[4], Point(0, 0, -2)) == CGAL::POSITIVE);
  CHECK_FALSE(tetfront::stages::kernel_centre(p, faces));
}

TEST_CASE("kernel centre: a face whose normal is zero or overflows is refused",
          "[stages][star_fill]") {
  std::vector<Point> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Faces faces = inward_faces(p);
  SECTION("collinear vertices: the normal is exactly zero") {
    p.push_back({2, 2, 2});
    p.push_back({4, 4, 4});
    faces.push_back({0, 4, 5});
  }
  SECTION("huge coordinates: the normal's length overflows") {
    p.push_back({1e200, 0, 0});
    p.push_back({0, 1e200, 0});
    faces.push_back({0, 4, 5});
  }
  CHECK_FALSE(tetfront::stages::kernel_centre(p, faces));
}

namespace {

// The surface of the cube [-1, 1]^3, each side cut into n x n squares of two
// triangles, pushed out along each direction d to radius(d) |d|, every
// triangle facing the origin. radius = 1 keeps the cube.
template <class Radius>
Faces radial_cube(int n, Radius radius, std::vector<Point>& p) {
  Faces faces;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const auto corner = [&](int i, int j) {
        double x[3];
        x[axis] = sign;
        x[(axis + 1) % 3] = -1.0 + 2.0 * i / n;
        x[(axis + 2) % 3] = -1.0 + 2.0 * j / n;
        const Vector d(x[0], x[1], x[2]);
        p.push_back(CGAL::ORIGIN + d * radius(d));
        return int(p.size()) - 1;
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int a = corner(i, j), b = corner(i + 1, j), c = corner(i + 1, j + 1),
                    d = corner(i, j + 1);
          for (std::array<int, 3> f : {std::array<int, 3>{a, b, c}, std::array<int, 3>{a, c, d}}) {
            if (CGAL::orientation(p[f[0]], p[f[1]], p[f[2]], Point(CGAL::ORIGIN)) !=
                CGAL::POSITIVE)
              std::swap(f[1], f[2]);
            faces.push_back(f);
          }
        }
    }
  return faces;
}


// The Chebyshev centre of all the faces' planes in one exact LP (the
// definition kernel_centre must meet), and its radius.
std::pair<Point, double> one_lp_centre(const std::vector<Point>& p, const Faces& faces) {
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0, false, 0);
  for (int i = 0; i < int(faces.size()); ++i) {
    const Point& a = p[faces[i][0]];
    Vector n = CGAL::cross_product(p[faces[i][1]] - a, p[faces[i][2]] - a);
    n = n / std::sqrt(n.squared_length());
    for (int d = 0; d < 3; ++d) lp.set_a(d, i, -n[d]);
    lp.set_a(3, i, 1.0);
    lp.set_b(i, -(n * (a - CGAL::ORIGIN)));
  }
  lp.set_u(3, true, 100.0);
  lp.set_c(3, -1.0);
  const auto solution = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  REQUIRE(solution.is_optimal());
  double x[4];
  auto it = solution.variable_values_begin();
  for (int d = 0; d < 4; ++d, ++it) x[d] = CGAL::to_double(*it);
  return {Point(x[0], x[1], x[2]), x[3]};
}

}  // namespace

// Thousands of faces: the LPs over subsets of the planes must end at the
// optimum of them all.
TEST_CASE("kernel centre: the centre of a finely cut cube is its middle",
          "[stages][star_fill]") {
  std::vector<Point> p;
  const Faces faces = radial_cube(30, [](const Vector&) { return 1.0; }, p);  // 5400 faces
  const std::optional<Point> centre = tetfront::stages::kernel_centre(p, faces);
  REQUIRE(centre);
  CHECK(sees_all(p, faces, *centre));
  // The largest ball in the cube has radius 1, centred at the origin only.
  CHECK(centre->x() == Approx(0.0).margin(1e-9));
  CHECK(centre->y() == Approx(0.0).margin(1e-9));
  CHECK(centre->z() == Approx(0.0).margin(1e-9));
}

TEST_CASE("kernel centre: a large star-shaped set that is not convex",
          "[stages][star_fill]") {
  std::vector<Point> p;
  const auto wavy = [](const Vector& d) {
    const Vector u = d / std::sqrt(d.squared_length());
    return (1.0 + 0.15 * std::sin(6.0 * u.x()) * std::cos(5.0 * u.y())) /
           std::sqrt(d.squared_length());
  };
  const Faces faces = radial_cube(24, wavy, p);  // 3456 faces
  REQUIRE(sees_all(p, faces, Point(CGAL::ORIGIN)));  // star-shaped from the origin
  const std::optional<Point> centre = tetfront::stages::kernel_centre(p, faces);
  REQUIRE(centre);
  CHECK(sees_all(p, faces, *centre));
  // The dents deepest in decide it: planes that the first LP leaves out.
  const auto [expected, radius] = one_lp_centre(p, faces);
  CHECK(radius > 0.5);
  CHECK(std::sqrt(CGAL::squared_distance(*centre, expected)) < 1e-9);
}

TEST_CASE("kernel centre: two cubes side by side have none", "[stages][star_fill]") {
  // Each cube faces its own middle: no point sees both from inside.
  std::vector<Point> p;
  Faces faces = radial_cube(12, [](const Vector&) { return 1.0; }, p);
  const int shift = int(p.size());
  std::vector<Point> q;
  const Faces second = radial_cube(12, [](const Vector&) { return 1.0; }, q);
  for (const Point& x : q) p.push_back(x + Vector(3, 0, 0));
  for (std::array<int, 3> f : second) faces.push_back({f[0] + shift, f[1] + shift, f[2] + shift});
  CHECK_FALSE(tetfront::stages::kernel_centre(p, faces));
}

TEST_CASE("tet_to_point_is_valid: a probe kept across faces gives every verdict of none",
          "[stages][star_fill]") {
  // The Chazelle polyhedron's grooves hide many points from faces whose
  // planes they are in front of: V2 fails there, and its hints carry over.
  const tetfront::SurfaceMesh surface = tetfront_test::chazelle_polyhedron(3, 0.04, 0.4);
  const double h = 0.5;
  const tetfront::stages::BuildState s(
      surface, tetfront::stages::derive_parameters(tetfront::Options(), h),
      tetfront::size::SizeField::uniform(h));
  CGAL::Bbox_3 box;
  for (const Point& p : s.points) box += p.bbox();
  int valid = 0, hidden = 0, differ = 0;  // hidden: in front of the face, V2 fails
  constexpr int kSteps = 7;
  for (int i = 0; i < kSteps; ++i)
    for (int j = 0; j < kSteps; ++j)
      for (int k = 0; k < kSteps; ++k) {
        const auto at = [&](int axis, int step) {
          return box.min(axis) + (box.max(axis) - box.min(axis)) * (step + 0.5) / kSteps;
        };
        const Point p(at(0, i), at(1, j), at(2, k));
        tetfront::stages::Neighbourhood probe;
        for (int f : s.front.alive_faces()) {
          const bool kept = tetfront::stages::tet_to_point_is_valid(s, f, -1, p, probe);
          const bool fresh = tetfront::stages::tet_to_point_is_valid(s, f, -1, p);
          differ += kept != fresh;
          const auto& v = s.front.face(f).v;
          const bool in_front = CGAL::orientation(s.points[v[0]], s.points[v[1]], s.points[v[2]],
                                                  p) == CGAL::POSITIVE;
          valid += fresh;
          hidden += in_front && !fresh;
        }
      }
  INFO("valid " << valid << ", hidden " << hidden);
  CHECK(differ == 0);
  CHECK(valid > 0);
  CHECK(hidden > 0);
}
