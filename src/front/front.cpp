#include "front/front.h"

#include <algorithm>
#include <cmath>

namespace tetfront::front {

std::uint64_t Front::edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

std::size_t Front::TripleHash::operator()(const std::array<int, 3>& t) const {
  std::uint64_t h = std::uint32_t(t[0]);
  h = h * 0x9E3779B97F4A7C15ull ^ std::uint32_t(t[1]);
  h = h * 0x9E3779B97F4A7C15ull ^ std::uint32_t(t[2]);
  return std::size_t(h ^ (h >> 29));
}

std::array<int, 3> Front::sorted(int a, int b, int c) {
  std::array<int, 3> t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

void Front::count_edges(const std::array<int, 3>& v, int delta) {
  for (int i = 0; i < 3; ++i) {
    int& count = edge_counts_[edge_key(v[i], v[(i + 1) % 3])];
    count += delta;
  }
}

void Front::count_node_faces(const std::array<int, 3>& v, int delta) {
  for (int x : v) {
    if (x >= int(node_faces_.size())) node_faces_.resize(2 * x + 16, 0);
    const int before = node_faces_[x];
    node_faces_[x] += delta;
    if (before == 0) node_index_.insert(x, points_[x].bbox());
    if (node_faces_[x] == 0) node_index_.erase(x, points_[x].bbox());
  }
}

int Front::add_or_close(int a, int b, int c) {
  const auto key = sorted(a, b, c);
  const auto it = face_of_vertices_.find(key);
  if (it != face_of_vertices_.end()) {
    remove(it->second);
    return -1;
  }
  const Point& pa = points_[a];
  const Point& pb = points_[b];
  const Point& pc = points_[c];
  const double area = 0.5 * std::sqrt(CGAL::cross_product(pb - pa, pc - pa).squared_length());
  const int id = int(faces_.size());
  faces_.push_back({{a, b, c}, area, pa.bbox() + pb.bbox() + pc.bbox(), true});
  face_of_vertices_.emplace(key, id);
  count_edges(faces_[id].v, +1);
  count_node_faces(faces_[id].v, +1);
  index_.insert(id, faces_[id].box);
  ++alive_count_;
  added_log_.push_back(id);
  return id;
}

void Front::remove(int face) {
  FrontFace& f = faces_[face];
  if (!f.alive) return;
  f.alive = false;
  face_of_vertices_.erase(sorted(f.v[0], f.v[1], f.v[2]));
  count_edges(f.v, -1);
  count_node_faces(f.v, -1);
  index_.erase(face, f.box);
  --alive_count_;
  removed_log_.push_back(face);
}

int Front::find(int a, int b, int c) const {
  const auto it = face_of_vertices_.find(sorted(a, b, c));
  return it == face_of_vertices_.end() ? -1 : it->second;
}

int Front::edge_count(int a, int b) const {
  const auto it = edge_counts_.find(edge_key(a, b));
  return it == edge_counts_.end() ? 0 : it->second;
}

std::vector<int> Front::alive_faces() const {
  std::vector<int> ids;
  for (int i = 0; i < int(faces_.size()); ++i)
    if (faces_[i].alive) ids.push_back(i);
  return ids;
}

}  // namespace tetfront::front
