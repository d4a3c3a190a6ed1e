#include "optimize/boundary_first.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "elements/solid_regions.h"
#include "tetfront/check.h"
#include "tetfront/result.h"

namespace tetfront::optimize {

BoundaryFirst boundary_vertices_first(const TetMesh& mesh) {
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (const Triangle& t : mesh.boundary)
    for (int v : t) on_boundary[v] = 1;
  for (const Triangle& t : elements::region_interfaces(mesh))
    for (int v : t) on_boundary[v] = 1;
  std::vector<int> new_index(mesh.points.size(), -1);
  BoundaryFirst out;
  for (const bool boundary : {true, false})
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
      if (bool(on_boundary[v]) == boundary) {
        new_index[v] = int(out.mesh.points.size());
        out.mesh.points.push_back(mesh.points[v]);
        out.boundary_vertices += boundary;
      }
  auto renumber = [&](auto cells) {
    for (auto& cell : cells)
      for (int& v : cell) v = new_index[v];
    return cells;
  };
  out.mesh.tets = renumber(mesh.tets);
  out.mesh.boundary = renumber(mesh.boundary);
  out.mesh.boundary_markers = mesh.boundary_markers;
  out.mesh.tet_stage = mesh.tet_stage;
  out.mesh.tet_regions = mesh.tet_regions;
  return out;
}

namespace {

Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

std::vector<char> listed_interfaces(const TetMesh& mesh) {
  std::vector<Triangle> interfaces = elements::region_interfaces(mesh);  // sorted corners, in order
  std::vector<char> listed(mesh.boundary.size(), 0);
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    listed[i] = std::binary_search(interfaces.begin(), interfaces.end(), sorted(mesh.boundary[i]));
  return listed;
}

namespace {

// A positively oriented tet's faces, each seen from outside.
constexpr int kOutward[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

Triangle face_of(const Tet& tet, int k) {
  return {tet[kOutward[k][0]], tet[kOutward[k][1]], tet[kOutward[k][2]]};
}

// Every tet face as (sorted corners, 4 x tet + k for face k), sorted: one
// sort of the 4n faces (a std::map of them was 40% of preparing an 860k-tet
// mesh). Equal faces are neighbours.
std::vector<std::pair<Triangle, int>> sorted_tet_faces(const std::vector<Tet>& tets) {
  std::vector<std::pair<Triangle, int>> faces;
  faces.reserve(4 * tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) faces.push_back({sorted(face_of(tets[t], k)), int(4 * t) + k});
  std::sort(faces.begin(), faces.end());
  return faces;
}

// Calls run(first, count) for each run of equal faces in sorted_tet_faces.
template <class Run>
void for_each_face(const std::vector<std::pair<Triangle, int>>& faces, Run run) {
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].first == faces[i].first) ++j;
    run(faces[i], int(j - i));
    i = j;
  }
}

// Throws when a listed triangle other than a face between regions is a face
// of two tets: a clearer message than its check's "not a boundary face".
void refuse_faces_of_one_region(const TetMesh& mesh, const std::vector<char>& interface,
                                const std::string& name) {
  std::vector<Triangle> used_twice;  // sorted
  for_each_face(sorted_tet_faces(mesh.tets), [&](const std::pair<Triangle, int>& face, int uses) {
    if (uses == 2) used_twice.push_back(face.first);
  });
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    if (!interface[i] &&
        std::binary_search(used_twice.begin(), used_twice.end(), sorted(mesh.boundary[i])))
      throw InputError(name + ": error: not a valid tet mesh to optimise: surface triangle " +
                       std::to_string(i) + " is a face of two tets of one region; " +
                       "tetfront optimize keeps listed faces of two tets only between regions");
  }
}

// The tets' faces used once, outward, in tet order.
std::vector<Triangle> faces_used_once(const std::vector<Tet>& tets) {
  std::vector<int> once;  // 4 x tet + k
  for_each_face(sorted_tet_faces(tets), [&](const std::pair<Triangle, int>& face, int uses) {
    if (uses == 1) once.push_back(face.second);
  });
  std::sort(once.begin(), once.end());
  std::vector<Triangle> out;
  out.reserve(once.size());
  for (int at : once) out.push_back(face_of(tets[at / 4], at % 4));
  return out;
}

}  // namespace

std::vector<Triangle> outward_boundary(const TetMesh& mesh) {
  // By vertex set, sorted: the first listed triangle, then the last tet face on it.
  std::vector<std::pair<Triangle, Triangle>> outward;
  for (const Triangle& t : mesh.boundary) outward.push_back({sorted(t), t});
  std::stable_sort(outward.begin(), outward.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  outward.erase(std::unique(outward.begin(), outward.end(),
                            [](const auto& x, const auto& y) { return x.first == y.first; }),
                outward.end());
  const auto entry = [&](const Triangle& sorted_face) {
    const auto it = std::lower_bound(outward.begin(), outward.end(), sorted_face,
                                     [](const auto& e, const Triangle& t) { return e.first < t; });
    return it != outward.end() && it->first == sorted_face ? it : outward.end();
  };
  for (const Tet& tet : mesh.tets)
    for (int k = 0; k < 4; ++k) {
      const Triangle face = face_of(tet, k);
      const auto it = entry(sorted(face));
      if (it != outward.end()) it->second = face;
    }
  // t as given when it is a rotation of its face, else reversed.
  auto same_turn = [](const Triangle& t, const Triangle& face) {
    for (int r = 0; r < 3; ++r)
      if (t[0] == face[r] && t[1] == face[(r + 1) % 3]) return true;
    return false;
  };
  std::vector<Triangle> out = mesh.boundary;
  for (Triangle& t : out)
    if (!same_turn(t, entry(sorted(t))->second)) std::swap(t[1], t[2]);
  return out;
}

// Appends the tets' faces used once that mesh.boundary lacks (marker 0 when
// it has markers); how many.
int add_unlisted_boundary_faces(TetMesh& mesh) {
  std::vector<Triangle> listed;
  for (const Triangle& t : mesh.boundary) listed.push_back(sorted(t));
  std::sort(listed.begin(), listed.end());
  int added = 0;
  for (const Triangle& face : faces_used_once(mesh.tets)) {
    if (std::binary_search(listed.begin(), listed.end(), sorted(face))) continue;
    mesh.boundary.push_back(face);
    if (!mesh.boundary_markers.empty()) mesh.boundary_markers.push_back(0);
    ++added;
  }
  return added;
}

int prepare_to_optimize(TetMesh& mesh, const std::string& name, bool overlap) {
  if (mesh.tets.empty()) throw InputError(name + ": error: no tets to optimise");
  mesh.boundary = outward_boundary(mesh);
  const int added = add_unlisted_boundary_faces(mesh);
  // Listed faces between regions are kept; the check is of the others.
  const std::vector<char> interface = listed_interfaces(mesh);
  SurfaceMesh boundary{mesh.points, {}, {}, {}};
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    if (!interface[i]) boundary.triangles.push_back(mesh.boundary[i]);
  TetCheckOptions options;
  options.overlap = overlap;
  const CheckReport report = check_tet_mesh(mesh, &boundary, options);
  for (const DefectClass& d : report.defects) {
    if (d.count == 0) continue;
    if (d.key == "surface_triangles_lost") refuse_faces_of_one_region(mesh, interface, name);
    std::string what = std::to_string(d.count) + " " + d.title;
    if (!d.first.empty()) what += ", the first: " + d.first.front().text;
    throw InputError(name + ": error: not a valid tet mesh to optimise: " + what +
                     " (tetfront check " + name + " lists them)");
  }
  return added;
}

}  // namespace tetfront::optimize
