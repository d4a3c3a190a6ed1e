// A test surface whose triangle sizes vary: a sphere of radius 1 with a
// concentric spherical cavity of radius 0.2, both icospheres of the same
// level, so the cavity's triangles are 5 times smaller. Isotropic
// triangles, closed, outward for the solid between the spheres.
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "tetfront/mesh.h"

namespace tetfront_test {

inline void add_icosphere(tetfront::SurfaceMesh& s, int level, double radius, bool inward) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> unit = {
      {-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
      {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<tetfront::Triangle> tris = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto normalise = [](std::array<double, 3> p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{p[0] / l, p[1] / l, p[2] / l};
  };
  for (auto& p : unit) p = normalise(p);
  for (int k = 0; k < level; ++k) {
    std::map<std::pair<int, int>, int> middle_of;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [it, added] = middle_of.emplace(key, int(unit.size()));
      if (added)
        unit.push_back(normalise({(unit[a][0] + unit[b][0]) / 2, (unit[a][1] + unit[b][1]) / 2,
                                  (unit[a][2] + unit[b][2]) / 2}));
      return it->second;
    };
    std::vector<tetfront::Triangle> finer;
    for (const auto& [a, b, c] : tris) {
      const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    tris = std::move(finer);
  }
  const int base = int(s.points.size());
  for (const auto& p : unit) s.points.push_back({radius * p[0], radius * p[1], radius * p[2]});
  for (const auto& [a, b, c] : tris)
    s.triangles.push_back(inward ? tetfront::Triangle{base + a, base + c, base + b}
                                 : tetfront::Triangle{base + a, base + b, base + c});
}

inline tetfront::SurfaceMesh graded_shell_surface(int level) {
  tetfront::SurfaceMesh s;
  add_icosphere(s, level, 1.0, false);
  add_icosphere(s, level, 0.2, true);
  return s;
}

}  // namespace tetfront_test
