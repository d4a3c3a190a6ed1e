// A small Chazelle polyhedron for the tests: the unit box with `notches`
// V-grooves cut from the top along y and as many from the bottom along x,
// whose tip edges pass each other `gap` apart. Its surface has vertices on
// the box's rim only, and the slab between the tips is not star-shaped from
// any point: it needs interior Steiner points.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront_test {

namespace chazelle_detail {

using P2 = std::array<double, 2>;

inline double cross(const P2& o, const P2& a, const P2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Ear clipping of a simple counter-clockwise polygon: index triples, CCW.
inline std::vector<std::array<int, 3>> triangulate(const std::vector<P2>& poly) {
  std::vector<int> left(poly.size());
  for (int i = 0; i < int(poly.size()); ++i) left[i] = i;
  std::vector<std::array<int, 3>> out;
  while (left.size() > 3) {
    const int n = int(left.size());
    for (int i = 0; i < n; ++i) {
      const int a = left[(i + n - 1) % n], b = left[i], c = left[(i + 1) % n];
      if (cross(poly[a], poly[b], poly[c]) <= 0) continue;
      bool empty = true;
      for (int q : left)
        if (q != a && q != b && q != c && cross(poly[a], poly[b], poly[q]) >= 0 &&
            cross(poly[b], poly[c], poly[q]) >= 0 && cross(poly[c], poly[a], poly[q]) >= 0)
          empty = false;
      if (!empty) continue;
      out.push_back({a, b, c});
      left.erase(left.begin() + i);
      break;
    }
  }
  out.push_back({left[0], left[1], left[2]});
  return out;
}

class Builder {
 public:
  int vertex(const tetfront::Point3& p) {
    const auto [it, added] = index_.emplace(p, int(surface.points.size()));
    if (added) surface.points.push_back(p);
    return it->second;
  }
  void triangle(const tetfront::Point3& a, const tetfront::Point3& b, const tetfront::Point3& c) {
    surface.triangles.push_back({vertex(a), vertex(b), vertex(c)});
  }
  tetfront::SurfaceMesh surface;

 private:
  std::map<tetfront::Point3, int> index_;
};

}  // namespace chazelle_detail

// The tips lie on the saddles z = 0.5 +- gap / 2 + twist (x - 0.5)(y - 0.5),
// as in Chazelle's construction (twist 0: two flat planes).
inline tetfront::SurfaceMesh chazelle_polyhedron(int notches, double gap, double twist) {
  using chazelle_detail::P2;
  using tetfront::Point3;
  const double w = 0.25 / notches;
  std::vector<double> centre;
  for (int i = 0; i < notches; ++i) centre.push_back((i + 1.0) / (notches + 1));
  auto tip = [&](double x, double y) { return 0.5 + gap / 2 + twist * (x - 0.5) * (y - 0.5); };
  // The top half: the top face, the top grooves and the walls y = 0 and
  // y = 1 that they cut. The bottom half is its image under the reflection
  // (x, y, z) -> (y, 1 - x, 1 - z) (triangles reversed), which maps the box
  // onto itself, the grooves onto grooves along x and the upper saddle onto
  // the lower one.
  std::vector<std::array<Point3, 3>> half;
  auto add = [&](Point3 a, Point3 b, Point3 c) { half.push_back({a, b, c}); };
  std::vector<double> strip = {0.0};
  for (double c : centre) strip.push_back(c - w), strip.push_back(c + w);
  strip.push_back(1.0);
  for (std::size_t i = 0; i + 1 < strip.size(); i += 2) {  // z = 1, outward +z
    const double a = strip[i], b = strip[i + 1];
    add({a, 0, 1}, {b, 0, 1}, {b, 1, 1});
    add({a, 0, 1}, {b, 1, 1}, {a, 1, 1});
  }
  for (double c : centre) {  // the two sides of each groove, outward into it
    const Point3 t0 = {c, 0, tip(c, 0)}, t1 = {c, 1, tip(c, 1)};
    add({c - w, 0, 1}, t0, t1);
    add({c - w, 0, 1}, t1, {c - w, 1, 1});
    add({c + w, 0, 1}, t1, t0);
    add({c + w, 0, 1}, {c + w, 1, 1}, t1);
  }
  for (double y : {0.0, 1.0}) {
    // The wall in (x, z), counter-clockwise seen from -y.
    std::vector<P2> wall = {{0, 0}, {1, 0}, {1, 1}};
    for (int i = notches - 1; i >= 0; --i) {
      wall.push_back({centre[i] + w, 1});
      wall.push_back({centre[i], tip(centre[i], y)});
      wall.push_back({centre[i] - w, 1});
    }
    wall.push_back({0, 1});
    for (const auto& t : chazelle_detail::triangulate(wall)) {
      auto at = [&](int k) { return Point3{wall[k][0], y, wall[k][1]}; };
      if (y == 0) add(at(t[0]), at(t[1]), at(t[2]));
      else add(at(t[0]), at(t[2]), at(t[1]));  // y = 1 faces +y
    }
  }
  chazelle_detail::Builder b;
  for (const auto& t : half) b.triangle(t[0], t[1], t[2]);
  auto image = [](const Point3& p) { return Point3{p[1], 1 - p[0], 1 - p[2]}; };
  for (const auto& t : half) b.triangle(image(t[0]), image(t[2]), image(t[1]));
  return b.surface;
}

}  // namespace tetfront_test
