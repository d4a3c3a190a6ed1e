// The front's bookkeeping: faces by id across its storage chunks, closing a
// face on its reverse, the per-vertex face lists and edge counts.
#include <algorithm>
#include <cmath>
#include <catch2/catch.hpp>
#include <vector>

#include "front/front.h"

using tetfront::Point;
using tetfront::front::Front;

namespace {

// A strip of 2n triangles over a 2 x (n+1) grid of points in the plane z = 0.
std::vector<Point> grid_points(int n) {
  std::vector<Point> points;
  for (int i = 0; i <= n; ++i) {
    points.emplace_back(i, 0, 0);
    points.emplace_back(i, 1, 0);
  }
  return points;
}

}  // namespace

TEST_CASE("front: faces keep their ids and data across storage chunks", "[front]") {
  const int n = 20000;  // 40000 faces: more than two chunks of 16384
  const std::vector<Point> points = grid_points(n);
  Front front(points);
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    REQUIRE(front.add_or_close(a, c, b) == 2 * i);
    REQUIRE(front.add_or_close(b, c, d) == 2 * i + 1);
  }
  CHECK(front.size() == std::size_t(2 * n));
  for (int id : {0, 16383, 16384, 16385, 32768, 2 * n - 1}) {
    INFO("face " << id);
    const int i = id / 2;
    const std::array<int, 3> expected =
        id % 2 == 0 ? std::array<int, 3>{2 * i, 2 * i + 2, 2 * i + 1}
                    : std::array<int, 3>{2 * i + 1, 2 * i + 2, 2 * i + 3};
    CHECK(front.face(id).v == expected);
    CHECK(front.face(id).alive);
    CHECK(front.face(id).area == Approx(0.5));
    CHECK(front.find(expected[2], expected[0], expected[1]) == id);
  }
  // A diagonal (2i+1, 2i+2) and an inner rung (2i, 2i+1) are in two faces,
  // the end rung in one.
  CHECK(front.edge_count(16385, 16386) == 2);
  CHECK(front.edge_count(16385, 16384) == 2);
  CHECK(front.edge_count(0, 1) == 1);
  CHECK(front.edge_count(0, 3) == 0);
  CHECK(front.faces_around(16386).size() == 3);

  // A reverse face closes the face: it leaves, with its edges and vertex lists.
  const int id = 16384;  // the first face of the second chunk
  const auto v = front.face(id).v;
  CHECK(front.add_or_close(v[0], v[2], v[1]) == -1);
  CHECK_FALSE(front.alive(id));
  CHECK(front.find(v[0], v[1], v[2]) == -1);
  CHECK(front.size() == std::size_t(2 * n - 1));
  CHECK(front.edge_count(v[1], v[2]) == 1);  // the diagonal, now in one face
  CHECK(front.faces_around(v[0]).size() == 2);
  const std::vector<int> alive = front.alive_faces();
  CHECK(alive.size() == std::size_t(2 * n - 1));
  CHECK(std::find(alive.begin(), alive.end(), id) == alive.end());
}

TEST_CASE("front: the nodes and edges that lose their last face are logged", "[front]") {
  const std::vector<Point> points = grid_points(2);  // 0-1 / 2-3 / 4-5
  Front front(points);
  const int first = front.add_or_close(0, 2, 1);
  const int second = front.add_or_close(1, 2, 3);
  front.clear_changes();
  using tetfront::front::Blocker;
  CHECK(front.on_front(Blocker::face(first)));
  CHECK(front.on_front(Blocker::node(0)));
  CHECK(front.on_front(Blocker::edge(2, 1)));
  CHECK_FALSE(front.on_front(Blocker::edge(0, 3)));
  CHECK_FALSE(front.on_front(Blocker{}));

  front.remove(first);
  // Node 0 and edges {0,1}, {0,2} had no other face; the diagonal {1,2} has.
  CHECK(front.nodes_left_since_clear() == std::vector<int>{0});
  std::vector<std::pair<int, int>> edges = front.edges_left_since_clear();
  std::sort(edges.begin(), edges.end());
  CHECK(edges == std::vector<std::pair<int, int>>{{0, 1}, {0, 2}});
  CHECK_FALSE(front.on_front(Blocker::face(first)));
  CHECK_FALSE(front.on_front(Blocker::node(0)));
  CHECK_FALSE(front.on_front(Blocker::edge(0, 1)));
  CHECK(front.on_front(Blocker::edge(1, 2)));
  CHECK(front.on_front(Blocker::node(1)));
  front.clear_changes();
  CHECK(front.nodes_left_since_clear().empty());
  CHECK(front.edges_left_since_clear().empty());
  CHECK(front.alive(second));
}

TEST_CASE("front: a face's box holds its double box, and is tight, far from the origin too",
          "[front]") {
  // Coordinates that floats do not hold, near 0, at 1e7 and at 1e-6 scale.
  for (const double scale : {1.0, 1e-6, 1e3}) {
    for (const double offset : {0.0, 1e7, -3.3e5}) {
      INFO("scale " << scale << ", offset " << offset);
      std::vector<Point> points;
      for (int i = 0; i < 30; ++i)
        points.emplace_back(offset + scale * (0.1 * i + 1.0 / 3.0),
                            offset + scale * std::sqrt(double(i + 2)),
                            -offset + scale * (0.7 / (i + 1)));
      Front front(points);
      front.set_origin(points[15]);
      for (int i = 0; i + 2 < 30; i += 3) {
        const int id = front.add_or_close(i, i + 1, i + 2);
        const CGAL::Bbox_3 exact = points[i].bbox() + points[i + 1].bbox() + points[i + 2].bbox();
        const CGAL::Bbox_3 kept = front.box(id);
        for (int d = 0; d < 3; ++d) {
          CHECK(kept.min(d) <= exact.min(d));
          CHECK(kept.max(d) >= exact.max(d));
          // Floats relative to the origin: slack of float precision times the
          // distance from it, not times the offset of 1e7.
          const double reach = 4.0 * scale * 10.0;
          CHECK(exact.min(d) - kept.min(d) <= reach * 1.2e-7);
          CHECK(kept.max(d) - exact.max(d) <= reach * 1.2e-7);
        }
      }
    }
  }
}

TEST_CASE("front: grids answer the nodes and faces near a box as the R-trees do", "[front]") {
  // The same strip on two fronts, one on grids of cells 1.5 and 2 wide;
  // every third face closed again, so nodes leave the index too.
  const int n = 300;
  std::vector<Point> points = grid_points(n);
  for (Point& p : points) p = Point(p.x() * 0.37, p.y(), std::sin(p.x()));
  Front trees(points), grids(points);
  CGAL::Bbox_3 domain;
  for (const Point& p : points) domain += p.bbox();
  grids.use_grid(domain, 1.5, 2.0);
  for (Front* front : {&trees, &grids})
    for (int i = 0; i < n; ++i) {
      const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
      front->add_or_close(a, c, b);
      const int face = front->add_or_close(b, c, d);
      if (i % 3 == 0) front->remove(face);
    }
  const auto sorted = [](std::vector<int> ids) {
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  int hits = 0;
  for (int q = 0; q < 200; ++q) {
    const double x = 0.37 * (q * 1.7), s = 0.05 + 0.02 * (q % 50);
    const CGAL::Bbox_3 box(x, -0.5, -s, x + s, 0.5 + s, s);
    std::vector<int> faces_t, faces_g, nodes_t, nodes_g;
    trees.faces_near(box, faces_t);
    grids.faces_near(box, faces_g);
    trees.nodes_near(box, nodes_t);
    grids.nodes_near(box, nodes_g);
    CHECK(sorted(faces_g) == sorted(faces_t));
    CHECK(sorted(nodes_g) == sorted(nodes_t));
    hits += int(faces_t.size() + nodes_t.size());
  }
  CHECK(hits > 200);  // the queries found things
}
