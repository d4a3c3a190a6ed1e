// Structured test meshes with exact (small integer) coordinates: boxes of
// unit cubes, each split into 6 positive tets around its main diagonal
// (Kuhn), conforming across cubes. Used to plant one defect at a time.
#pragma once
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "kernel.h"
#include "tetfront/check.h"
#include "tetfront/mesh.h"

namespace tetfront_test {

// A box of nx * ny * nz unit cubes with its lowest corner at `origin`,
// appended to `mesh`.
inline void add_box(tetfront::TetMesh& mesh, int nx, int ny, int nz, std::array<double, 3> origin) {
  const int base = static_cast<int>(mesh.points.size());
  auto id = [&](int i, int j, int k) { return base + (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) mesh.points.push_back({origin[0] + i, origin[1] + j, origin[2] + k});
  // The 6 monotone paths from corner 000 to 111; each gives a tet.
  const int order[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& o : order) {
          std::array<int, 3> c = {i, j, k};
          tetfront::Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[o[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          // Half of the paths give negative tets: swap those to positive.
          auto p = [&](int v) { return tetfront::Point(mesh.points[v][0], mesh.points[v][1], mesh.points[v][2]); };
          if (CGAL::orientation(p(t[0]), p(t[1]), p(t[2]), p(t[3])) < 0) std::swap(t[1], t[2]);
          mesh.tets.push_back(t);
        }
}

// The faces used by one tet, oriented outward (the tets being positive).
inline tetfront::SurfaceMesh boundary_surface(const tetfront::TetMesh& mesh) {
  const int faces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::vector<tetfront::Triangle>> uses;
  for (const tetfront::Tet& t : mesh.tets)
    for (const auto& f : faces) {
      const tetfront::Triangle tri = {t[f[0]], t[f[1]], t[f[2]]};
      std::array<int, 3> key = tri;
      std::sort(key.begin(), key.end());
      uses[key].push_back(tri);
    }
  tetfront::SurfaceMesh surface;
  surface.points = mesh.points;
  for (const auto& [key, list] : uses)
    if (list.size() == 1) surface.triangles.push_back(list[0]);
  return surface;
}

// The keys of the classes with a non-zero count.
inline std::set<std::string> failing(const tetfront::CheckReport& report) {
  std::set<std::string> keys;
  for (const auto& c : report.defects)
    if (c.count > 0) keys.insert(c.key);
  return keys;
}

}  // namespace tetfront_test
