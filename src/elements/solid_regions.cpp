#include "elements/solid_regions.h"

#include <algorithm>
#include <array>
#include <utility>

#include "io/union_find.h"
#include "kernel.h"
#include "predicates/triangle_pair.h"

namespace tetfront::elements {
namespace {

using FaceKey = std::array<int, 3>;  // sorted corners

FaceKey face_key(int a, int b, int c) {
  FaceKey k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

// Each face of each tet with its tet, sorted by face: a face that two tets
// share comes twice in a row.
std::vector<std::pair<FaceKey, int>> tet_faces(const TetMesh& mesh) {
  std::vector<std::pair<FaceKey, int>> faces;
  faces.reserve(4 * mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& v = mesh.tets[t];
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f{};
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != skip) f[j++] = v[i];
      faces.emplace_back(face_key(f[0], f[1], f[2]), int(t));
    }
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

// The first tet that has triangle `tri` as a face, or -1.
int tet_of_face(const std::vector<std::pair<FaceKey, int>>& faces, const Triangle& tri) {
  const FaceKey key = face_key(tri[0], tri[1], tri[2]);
  const auto it = std::lower_bound(faces.begin(), faces.end(), std::make_pair(key, -1));
  return it != faces.end() && it->first == key ? it->second : -1;
}

}  // namespace

std::vector<int> solid_regions(const TetMesh& mesh) {
  const std::size_t n = mesh.tets.size();
  if (n == 0) return {};
  io::UnionFind sets(n);
  const std::vector<std::pair<FaceKey, int>> faces = tet_faces(mesh);
  for (std::size_t i = 1; i < faces.size(); ++i)
    if (faces[i].first == faces[i - 1].first) sets.join(faces[i].second, faces[i - 1].second);
  // Labels in the order of each solid's lowest boundary triangle.
  std::vector<int> label_of_root(n, 0);
  int labels = 0;
  for (const Triangle& tri : mesh.boundary) {
    const int t = tet_of_face(faces, tri);
    if (t < 0) continue;
    const std::size_t r = sets.find(std::size_t(t));
    if (label_of_root[r] == 0) label_of_root[r] = ++labels;
  }
  std::vector<int> regions(n);
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t r = sets.find(t);
    if (label_of_root[r] == 0) label_of_root[r] = ++labels;
    regions[t] = label_of_root[r];
  }
  if (labels <= 1) return {};
  return regions;
}

std::vector<int> triangle_regions(const TetMesh& mesh) {
  std::vector<int> regions(mesh.boundary.size(), 1);
  if (mesh.tet_regions.size() != mesh.tets.size()) return regions;
  const std::vector<std::pair<FaceKey, int>> faces = tet_faces(mesh);
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    const int t = tet_of_face(faces, mesh.boundary[i]);
    if (t >= 0) regions[i] = mesh.tet_regions[t];
  }
  return regions;
}

std::vector<Triangle> region_interfaces(const TetMesh& mesh) {
  if (mesh.tet_regions.size() != mesh.tets.size()) return {};
  std::vector<Triangle> interfaces;
  const std::vector<std::pair<FaceKey, int>> faces = tet_faces(mesh);
  for (std::size_t i = 1; i < faces.size(); ++i)
    if (faces[i].first == faces[i - 1].first &&
        mesh.tet_regions[faces[i].second] != mesh.tet_regions[faces[i - 1].second])
      interfaces.push_back(faces[i].first);
  return interfaces;
}

namespace {

// The first tet whose closed box and then closed tet hold p, or -1.
int tet_holding(const TetMesh& mesh, const Point3& p) {
  const Point q(p[0], p[1], p[2]);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& v = mesh.tets[t];
    bool in_box = true;
    for (int k = 0; k < 3 && in_box; ++k) {
      double lo = mesh.points[v[0]][k], hi = lo;
      for (int i = 1; i < 4; ++i) {
        lo = std::min(lo, mesh.points[v[i]][k]);
        hi = std::max(hi, mesh.points[v[i]][k]);
      }
      in_box = lo <= p[k] && p[k] <= hi;
    }
    if (!in_box) continue;
    const auto corner = [&](int i) {
      const Point3& c = mesh.points[v[i]];
      return Point(c[0], c[1], c[2]);
    };
    if (predicates::in_closed_tet(q, corner(0), corner(1), corner(2), corner(3))) return int(t);
  }
  return -1;
}

}  // namespace

std::vector<int> seeded_regions(const TetMesh& mesh, const std::vector<int>& solids,
                                const std::vector<RegionSeed>& seeds) {
  const auto solid_of = [&](std::size_t t) { return solids.empty() ? 1 : solids[t]; };
  int solid_count = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) solid_count = std::max(solid_count, solid_of(t));
  std::vector<int> label_of(solid_count + 1, 0);
  std::vector<char> seeded(solid_count + 1, 0);
  int largest = 0;
  for (const RegionSeed& seed : seeds) {
    const int t = tet_holding(mesh, seed.point);
    if (t < 0) return {};
    label_of[solid_of(t)] = seed.label;
    seeded[solid_of(t)] = 1;
    largest = std::max(largest, seed.label);
  }
  for (int solid = 1; solid <= solid_count; ++solid)
    if (!seeded[solid]) label_of[solid] = ++largest;
  std::vector<int> labels(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) labels[t] = label_of[solid_of(t)];
  return labels;
}

}  // namespace tetfront::elements
