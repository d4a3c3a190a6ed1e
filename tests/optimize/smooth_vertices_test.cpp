// Smoothing moves only free vertices, keeps every tet positive, and raises
// the worst tet of a distorted star.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "optimize/complex_support.h"
#include "optimize/smooth_vertices.h"
#include "optimize/tet_complex.h"

using namespace tetfront;
using optimize::TetComplex;
using tetfront_test::worst_objective;

namespace {

// An octahedron around a centre vertex 6: eight tets, each a face of the
// octahedron coned to the centre.
TetMesh octahedron_star(const Point3& centre) {
  TetMesh m;
  m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, centre};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  auto pt = [&](int i) { return Point(m.points[i][0], m.points[i][1], m.points[i][2]); };
  for (const auto& f : faces) {
    Tet t = {f[0], f[1], f[2], 6};
    if (CGAL::orientation(pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])) != CGAL::POSITIVE)
      std::swap(t[0], t[1]);
    m.tets.push_back(t);
  }
  return m;
}

}  // namespace

TEST_CASE("a displaced centre moves back towards the middle", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 6);
  for (int t = 0; t < 8; ++t)
    REQUIRE(CGAL::orientation(m.point(m.tet(t)[0]), m.point(m.tet(t)[1]), m.point(m.tet(t)[2]),
                              m.point(m.tet(t)[3])) == CGAL::POSITIVE);
  const double before = worst_objective(m);
  const Point fixed_before = m.point(0);
  optimize::Smoother smoother(m);
  for (int sweep = 0; sweep < 10; ++sweep) smoother.sweep(m);
  CHECK(worst_objective(m) > before);
  const double centred = worst_objective(TetComplex(octahedron_star({0, 0, 0}), 7));  // the optimum
  CHECK(worst_objective(m) > centred - 1e-3);
  CHECK(std::sqrt((m.point(6) - CGAL::ORIGIN).squared_length()) < 0.05);
  for (int t = 0; t < 8; ++t)
    CHECK(CGAL::orientation(m.point(m.tet(t)[0]), m.point(m.tet(t)[1]), m.point(m.tet(t)[2]),
                            m.point(m.tet(t)[3])) == CGAL::POSITIVE);
  CHECK(std::memcmp(&fixed_before, &m.point(0), sizeof(Point)) == 0);
}

TEST_CASE("fixed vertices never move", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 7);  // all fixed
  optimize::Smoother smoother(m);
  CHECK(smoother.sweep(m) == 0);
  CHECK(m.point(6) == Point(0.4, 0.25, -0.15));
}

TEST_CASE("a sweep revisits only the vertices whose star changed", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 6);
  optimize::Smoother smoother(m);
  int sweeps = 0;
  while (smoother.sweep(m) > 0) REQUIRE(++sweeps < 50);
  const Point settled = m.point(6);
  const Point displaced(0.4, 0.25, -0.15);
  // An unnoticed move changes no star: the centre is not visited again.
  m.move_vertex(6, displaced, false);
  CHECK(smoother.sweep(m) == 0);
  CHECK(m.point(6) == displaced);
  // A noticed one does: the centre is visited and moves back.
  m.move_vertex(6, displaced);
  CHECK(smoother.sweep(m) == 1);
  CHECK((m.point(6) - settled).squared_length() < (displaced - settled).squared_length());
}

namespace {

// The unit cube as an n^3 grid of Kuhn cells (six tets around each cell's
// diagonal), boundary vertices first (fixed), the interior ones displaced by
// up to 0.1 cell in each coordinate by a fixed rule.
TetMesh jittered_kuhn_cube(int n, int& fixed) {
  auto on_boundary = [n](int i, int j, int k) {
    return i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
  };
  std::vector<int> index((n + 1) * (n + 1) * (n + 1));
  auto at = [n](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  TetMesh m;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k) {
          if (on_boundary(i, j, k) != (pass == 0)) continue;
          index[at(i, j, k)] = int(m.points.size());
          const int seed = at(i, j, k);
          auto jitter = [&](int axis) {
            return pass == 0 ? 0.0 : 0.1 * (((seed * 7919 + axis * 104729) % 2001) / 1000.0 - 1.0);
          };
          m.points.push_back({(i + jitter(0)) / n, (j + jitter(1)) / n, (k + jitter(2)) / n});
        }
  fixed = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) fixed += on_boundary(i, j, k);
  auto pt = [&](int v) { return Point(m.points[v][0], m.points[v][1], m.points[v][2]); };
  const int axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        int perm[3] = {0, 1, 2};
        do {
          int c[3] = {i, j, k};
          Tet t{};
          t[0] = index[at(c[0], c[1], c[2])];
          for (int s = 0; s < 3; ++s) {
            for (int d = 0; d < 3; ++d) c[d] += axis[perm[s]][d];
            t[s + 1] = index[at(c[0], c[1], c[2])];
          }
          if (CGAL::orientation(pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])) != CGAL::POSITIVE)
            std::swap(t[0], t[1]);
          m.tets.push_back(t);
        } while (std::next_permutation(perm, perm + 3));
      }
  return m;
}

}  // namespace

TEST_CASE("a large mesh's two-thread sweeps are valid and the same every time", "[optimize]") {
  int fixed = 0;
  const TetMesh mesh = jittered_kuhn_cube(18, fixed);  // 4,913 free vertices: split
  REQUIRE(tetfront_test::all_positive(mesh));
  std::vector<std::vector<Point>> runs;
  for (int run = 0; run < 3; ++run) {
    TetComplex m(mesh, fixed);
    const double worst_before = worst_objective(m);
    optimize::Smoother smoother(m);
    int moved = 0;
    for (int sweep = 0; sweep < 3; ++sweep) moved += smoother.sweep(m);
    CHECK(moved > 0);
    CHECK(tetfront_test::all_positive(m));
    CHECK(tetfront_test::six_volume(m) == tetfront_test::six_volume(mesh));
    CHECK(worst_objective(m) >= worst_before);
    for (int v = 0; v < fixed; ++v) REQUIRE(m.point(v) == Point(mesh.points[v][0],
                                                               mesh.points[v][1],
                                                               mesh.points[v][2]));
    runs.emplace_back();
    for (int v = 0; v < m.vertex_count(); ++v) runs.back().push_back(m.point(v));
  }
  CHECK(runs[1] == runs[0]);
  CHECK(runs[2] == runs[0]);
}

TEST_CASE("the two halves of a split sweep share no tet", "[optimize]") {
  int fixed = 0;
  const TetComplex m(jittered_kuhn_cube(18, fixed), fixed);
  const optimize::Halves h = optimize::split_at_median_x(m);
  REQUIRE_FALSE(h.lower.empty());
  REQUIRE_FALSE(h.upper.empty());
  CHECK(h.separator.size() < h.lower.size() / 4);  // a thin slab
  std::vector<int> side(m.vertex_count(), -1);  // 0 lower, 1 upper, 2 separator
  for (int s = 0; s < 3; ++s) {
    const std::vector<int>& list = s == 0 ? h.lower : s == 1 ? h.upper : h.separator;
    CHECK(std::is_sorted(list.begin(), list.end()));
    for (int v : list) {
      REQUIRE_FALSE(m.is_fixed(v));
      REQUIRE(side[v] == -1);  // in one list only
      side[v] = s;
    }
  }
  for (int v = fixed; v < m.vertex_count(); ++v) CHECK(side[v] >= 0);  // every free vertex
  // No tet holds a lower and an upper vertex: a thread moving one never
  // changes a tet, nor a point, that the other reads.
  int shared = 0;
  for (int t = 0; t < m.tet_slots(); ++t) {
    bool has[2] = {false, false};
    for (int v : m.tet(t))
      if (side[v] == 0 || side[v] == 1) has[side[v]] = true;
    shared += has[0] && has[1];
  }
  CHECK(shared == 0);
}

TEST_CASE("a small mesh's sweep is not split", "[optimize]") {
  TetComplex m(octahedron_star({0.4, 0.25, -0.15}), 6);
  const optimize::Halves h = optimize::split_at_median_x(m);
  CHECK(h.lower.empty());
  CHECK(h.upper.empty());
  CHECK(h.separator == std::vector<int>{6});
}
