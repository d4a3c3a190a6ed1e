#include "certify/certificate.h"

#include <algorithm>
#include <sstream>

#include "elements/second_order.h"
#include "kernel.h"
#include "numerics/p2_jacobian.h"

namespace tetfront::certify {
namespace {

// A tet's face, outward, with its vertex set sorted for matching.
struct FaceRecord {
  std::array<int, 3> key;  // sorted vertex ids
  std::array<int, 3> v;    // outward orientation
  int tet;
  int opposite;            // the tet's fourth vertex
  bool operator<(const FaceRecord& o) const {
    return key != o.key ? key < o.key : tet < o.tet;
  }
};

std::array<int, 3> sorted(std::array<int, 3> v) {
  std::sort(v.begin(), v.end());
  return v;
}

bool same_cycle(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

class Certifier {
 public:
  Certifier(const TetMesh& mesh) : mesh_(mesh) {
    points_.reserve(mesh.points.size());
    for (const Point3& p : mesh.points) points_.emplace_back(p[0], p[1], p[2]);
  }

  void check_orientation() {
    for (int t = 0; t < int(mesh_.tets.size()); ++t) {
      const Tet& v = mesh_.tets[t];
      if (CGAL::orientation(pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3])) != CGAL::POSITIVE)
        fail("tet not positively oriented", "tet " + std::to_string(t));
    }
  }

  // Pairs the faces; returns the boundary faces (outward).
  std::vector<FaceRecord> check_faces() {
    std::vector<FaceRecord> faces = all_faces();
    std::vector<FaceRecord> boundary;
    for (std::size_t i = 0; i < faces.size();) {
      std::size_t j = i + 1;
      while (j < faces.size() && faces[j].key == faces[i].key) ++j;
      if (j - i == 1) boundary.push_back(faces[i]);
      else if (j - i == 2) check_pair(faces[i], faces[i + 1]);
      else fail("face shared by more than two tets", "face of tet " + std::to_string(faces[i].tet));
      i = j;
    }
    return boundary;
  }

  void check_boundary(const std::vector<FaceRecord>& boundary,
                      const std::vector<Triangle>& input) {
    std::vector<FaceRecord> expected;
    for (std::size_t i = 0; i < input.size(); ++i)
      expected.push_back({sorted(input[i]), input[i], int(i), -1});
    std::sort(expected.begin(), expected.end());
    std::size_t i = 0, j = 0;
    while (i < boundary.size() || j < expected.size()) {
      if (j == expected.size() || (i < boundary.size() && boundary[i].key < expected[j].key)) {
        fail("boundary face that is not an input triangle", "face of tet " + std::to_string(boundary[i].tet));
        ++i;
      } else if (i == boundary.size() || expected[j].key < boundary[i].key) {
        fail("input triangle that is not a boundary face", "triangle " + std::to_string(expected[j].tet));
        ++j;
      } else {
        if (!same_cycle(boundary[i].v, expected[j].v))
          fail("boundary face oriented inward", "triangle " + std::to_string(expected[j].tet));
        ++i;
        ++j;
      }
    }
  }

  // A second-order mesh: each tet's Jacobian positive over the whole tet
  // (its edge nodes, rounded midpoints or not, keep it unfolded).
  void check_jacobians() {
    for (int t = 0; t < int(mesh_.tets.size()); ++t) {
      if (numerics::p2_jacobian_sign(elements::tet_node_points(mesh_, t), 1).sign !=
          numerics::JacobianSign::positive)
        fail("second-order tet whose Jacobian is not proved positive everywhere",
             "tet " + std::to_string(t));
    }
  }

  Certificate result() const {
    Certificate c;
    for (const auto& [what, count_example] : counts_) {
      std::ostringstream line;
      line << what << ": " << count_example.first << " (first: " << count_example.second << ")";
      c.failures.push_back(line.str());
    }
    c.ok = c.failures.empty();
    return c;
  }

 private:
  const Point& pt(int i) const { return points_[i]; }

  std::vector<FaceRecord> all_faces() const {
    static const int kFaces[4][4] = {{1, 2, 3, 0}, {0, 3, 2, 1}, {0, 1, 3, 2}, {0, 2, 1, 3}};
    std::vector<FaceRecord> faces;
    faces.reserve(mesh_.tets.size() * 4);
    for (int t = 0; t < int(mesh_.tets.size()); ++t) {
      const Tet& v = mesh_.tets[t];
      for (const auto& f : kFaces) {
        const std::array<int, 3> face{v[f[0]], v[f[1]], v[f[2]]};
        faces.push_back({sorted(face), face, t, v[f[3]]});
      }
    }
    std::sort(faces.begin(), faces.end());
    return faces;
  }

  void check_pair(const FaceRecord& f, const FaceRecord& g) {
    const auto side_f = CGAL::orientation(pt(f.v[0]), pt(f.v[1]), pt(f.v[2]), pt(f.opposite));
    const auto side_g = CGAL::orientation(pt(f.v[0]), pt(f.v[1]), pt(f.v[2]), pt(g.opposite));
    if (side_f == CGAL::COPLANAR || side_g == CGAL::COPLANAR || side_f == side_g)
      fail("interior face whose two tets lie on the same side",
           "tets " + std::to_string(f.tet) + " and " + std::to_string(g.tet));
  }

  void fail(const std::string& what, const std::string& example) {
    auto it = std::find_if(counts_.begin(), counts_.end(),
                           [&](const auto& e) { return e.first == what; });
    if (it == counts_.end()) counts_.push_back({what, {1, example}});
    else ++it->second.first;
  }

  const TetMesh& mesh_;
  std::vector<Point> points_;
  std::vector<std::pair<std::string, std::pair<int, std::string>>> counts_;
};

}  // namespace

Certificate certify_mesh(const TetMesh& mesh, const std::vector<Triangle>& input_triangles) {
  const int n = int(mesh.points.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int v : mesh.tets[t])
      if (v < 0 || v >= n)
        return {false, {"tet " + std::to_string(t) + " has vertex index " + std::to_string(v) +
                        " out of range"}};
  if (is_second_order(mesh)) {
    if (mesh.tet_edge_nodes.size() != mesh.tets.size())
      return {false, {"a second-order mesh needs 6 edge nodes per tet"}};
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      for (int v : mesh.tet_edge_nodes[t])
        if (v < 0 || v >= n)
          return {false, {"tet " + std::to_string(t) + " has edge node index " + std::to_string(v) +
                          " out of range"}};
  }
  Certifier c(mesh);
  c.check_orientation();
  c.check_boundary(c.check_faces(), input_triangles);
  if (is_second_order(mesh)) c.check_jacobians();
  return c.result();
}

}  // namespace tetfront::certify
