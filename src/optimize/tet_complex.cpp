#include "optimize/tet_complex.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "quality/tet_metrics.h"

namespace tetfront::optimize {
namespace {

// True when (w, x, y, z), a reordering of tet t, is an even permutation of it.
bool even_permutation(const Tet& t, const Tet& order) {
  int position[4];
  for (int i = 0; i < 4; ++i)
    position[i] = int(std::find(t.begin(), t.end(), order[i]) - t.begin());
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += position[i] > position[j];
  return inversions % 2 == 0;
}

}  // namespace

std::vector<int> closed_edge_link(const TetComplex& m, int a, int b, const std::vector<int>& ring) {
  if (ring.size() < 3) return {};
  // Each ring tet (a, b, r, s) as the link edge r -> s; rings are small, so a
  // linear search beats a map.
  std::vector<std::array<int, 2>> next;
  next.reserve(ring.size());
  const auto successor = [&next](int r) {
    for (const auto& e : next)
      if (e[0] == r) return e[1];
    return -1;
  };
  for (int t : ring) {
    const Tet& v = m.tet(t);
    Tet order = {a, b, -1, -1};
    int k = 2;
    for (int u : v)
      if (u != a && u != b) order[k++] = u;
    if (!even_permutation(v, order)) std::swap(order[2], order[3]);
    if (successor(order[2]) >= 0) return {};
    next.push_back({order[2], order[3]});
  }
  // Start at the smallest vertex, as the map this replaced did.
  int first = next.front()[0];
  for (const auto& e : next) first = std::min(first, e[0]);
  std::vector<int> link;
  link.reserve(ring.size());
  link.push_back(first);
  while (link.size() < ring.size()) {
    const int s = successor(link.back());
    // Open (no successor) or a second cycle (a vertex seen again): no closed link.
    if (s < 0 || std::find(link.begin(), link.end(), s) != link.end()) return {};
    link.push_back(s);
  }
  if (successor(link.back()) != link.front()) return {};
  return link;
}

TetComplex::TetComplex(const TetMesh& mesh, int fixed_vertices)
    : tets_of_vertex_(mesh.points.size()),
      changed_at_(mesh.points.size(), 1),
      fixed_vertices_(fixed_vertices) {
  if (!mesh.tet_regions.empty() && mesh.tet_regions.size() != mesh.tets.size())
    throw std::invalid_argument("TetComplex: tet_regions has " +
                                std::to_string(mesh.tet_regions.size()) + " entries for " +
                                std::to_string(mesh.tets.size()) + " tets");
  has_regions_ = !mesh.tet_regions.empty();
  points_.reserve(mesh.points.size());
  for (const Point3& p : mesh.points) points_.emplace_back(p[0], p[1], p[2]);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    add_tet(mesh.tets[t], mesh.tet_stage.empty() ? 0 : mesh.tet_stage[t],
            has_regions_ ? mesh.tet_regions[t] : 1);
  floor_ = {1.0, 1.0};
  double smallest_angle = M_PI;
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    floor_.eta = std::min(floor_.eta, shape_[t].eta);
    const Tet& v = tets_[t];
    for (double deg : quality::dihedral_angles_deg(points_[v[0]], points_[v[1]], points_[v[2]],
                                                   points_[v[3]]))
      smallest_angle = std::min(smallest_angle, deg * M_PI / 180.0);
  }
  floor_.sine = std::min(1.0, dihedral_sine_ratio(smallest_angle));
}

void TetComplex::add_tet(const Tet& t, std::uint8_t stage, int region) {
  const int id = int(tets_.size());
  tets_.push_back(t);
  alive_.push_back(true);
  stage_.push_back(stage);
  region_.push_back(region);
  shape_.push_back(tet_shape(points_[t[0]], points_[t[1]], points_[t[2]], points_[t[3]]));
  for (int v : t) tets_of_vertex_[v].push_back(id);
}

std::vector<int> TetComplex::tets_around_edge(int a, int b) const {
  const std::vector<int>& around_a = tets_of_vertex_[a];
  const std::vector<int>& around_b = tets_of_vertex_[b];
  const std::vector<int>& shorter = around_a.size() <= around_b.size() ? around_a : around_b;
  const int other = &shorter == &around_a ? b : a;
  std::vector<int> result;
  result.reserve(8);  // most rings: one allocation, not four
  for (int t : shorter) {
    const Tet& v = tets_[t];
    if (v[0] == other || v[1] == other || v[2] == other || v[3] == other) result.push_back(t);
  }
  return result;
}

int TetComplex::add_vertex(const Point& p) {
  points_.push_back(p);
  tets_of_vertex_.emplace_back();
  changed_at_.push_back(++changes_);
  return int(points_.size()) - 1;
}

void TetComplex::move_vertex(int v, const Point& p, bool noticed) {
  points_[v] = p;
  for (int t : tets_of_vertex_[v]) {
    const Tet& q = tets_[t];
    shape_[t] = tet_shape(points_[q[0]], points_[q[1]], points_[q[2]], points_[q[3]]);
    if (noticed) touch(q);
  }
}

void TetComplex::move_vertex_deferred(int v, const Point& p, bool noticed,
                                      std::vector<int>& touched) {
  points_[v] = p;
  for (int t : tets_of_vertex_[v]) {
    const Tet& q = tets_[t];
    shape_[t] = tet_shape(points_[q[0]], points_[q[1]], points_[q[2]], points_[q[3]]);
    if (noticed) touched.insert(touched.end(), q.begin(), q.end());
  }
}

void TetComplex::apply(const Replacement& r, std::uint8_t stage) {
  replace(r.old, r.fresh, stage);
  if (r.moved_vertex >= 0 && !(r.moved_to == points_[r.moved_vertex]))
    move_vertex(r.moved_vertex, r.moved_to);
}

void TetComplex::replace(const std::vector<int>& old, const std::vector<Tet>& fresh,
                         std::uint8_t stage) {
  const int region = old.empty() ? 1 : region_[old.front()];
  for (int t : old) {
    alive_[t] = false;
    touch(tets_[t]);
    for (int v : tets_[t]) {
      std::vector<int>& around = tets_of_vertex_[v];
      around.erase(std::find(around.begin(), around.end(), t));
    }
  }
  for (const Tet& t : fresh) add_tet(t, stage, region);
}

TetMesh TetComplex::to_tet_mesh(const std::vector<Triangle>& boundary) const {
  // Collapsed vertices are left out; the others keep their order.
  TetMesh mesh;
  std::vector<int> new_index(points_.size(), -1);
  for (std::size_t v = 0; v < points_.size(); ++v) {
    if (!is_fixed(int(v)) && tets_of_vertex_[v].empty()) continue;
    new_index[v] = int(mesh.points.size());
    mesh.points.push_back({points_[v].x(), points_[v].y(), points_[v].z()});
  }
  mesh.boundary = boundary;
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    if (!alive_[t]) continue;
    Tet tet = tets_[t];
    for (int& v : tet) v = new_index[v];
    mesh.tets.push_back(tet);
    mesh.tet_stage.push_back(stage_[t]);
    if (has_regions_) mesh.tet_regions.push_back(region_[t]);
  }
  return mesh;
}

}  // namespace tetfront::optimize
