// The kernel centre of the star fill: found inside a star-shaped set of
// faces, and refused, without a crash, where no plane can be written.
#include <array>
#include <optional>
#include <vector>

#include <catch2/catch.hpp>

#include "stages/star_fill.h"

using tetfront::Point;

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
