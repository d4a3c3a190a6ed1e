#include "front/front.h"

#include <algorithm>
#include <cmath>

namespace tetfront::front {

std::uint64_t Front::edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

namespace {

// The largest float f with origin + f <= x, and the smallest with
// origin + f >= x, as Front::box computes them (in double).
float offset_below(double origin, double x) {
  float f = float(x - origin);
  while (origin + double(f) > x) f = std::nextafter(f, -HUGE_VALF);
  return f;
}

float offset_above(double origin, double x) {
  float f = float(x - origin);
  while (origin + double(f) < x) f = std::nextafter(f, HUGE_VALF);
  return f;
}

}  // namespace

CompactBox Front::compact(const CGAL::Bbox_3& box) const {
  CompactBox b;
  for (int d = 0; d < 3; ++d) {
    b.low[d] = offset_below(origin_[d], box.min(d));
    b.high[d] = offset_above(origin_[d], box.max(d));
  }
  return b;
}

void Front::use_grid(const CGAL::Bbox_3& domain, double node_cell, double face_cell) {
  node_index_.use_grid(domain, node_cell);
  index_.use_grid(domain, face_cell);
}

Front::Star& Front::star(int v) {
  if (v >= int(stars_.size())) stars_.resize(2 * v + 16);
  return stars_[v];
}

void Front::count_edges(const std::array<int, 3>& v, int delta) {
  for (int i = 0; i < 3; ++i) {
    const int lo = std::min(v[i], v[(i + 1) % 3]), hi = std::max(v[i], v[(i + 1) % 3]);
    auto& edges = star(lo).edges;
    auto it = std::find_if(edges.begin(), edges.end(),
                           [&](const std::pair<int, int>& e) { return e.first == hi; });
    if (it == edges.end()) it = edges.insert(edges.end(), {hi, 0});
    it->second += delta;
    if (it->second == 0) {
      edges_left_log_.emplace_back(lo, hi);
      *it = edges.back();
      edges.pop_back();
    }
  }
}

void Front::link_faces(int face, int delta) {
  for (int x : faces_[face].v) {
    std::vector<int>& around = star(x).faces;
    if (delta > 0) {
      if (around.empty()) node_index_.insert(x, points_[x]);
      around.push_back(face);
    } else {
      around.erase(std::find(around.begin(), around.end(), face));
      if (around.empty()) {
        node_index_.erase(x, points_[x]);
        nodes_left_log_.push_back(x);
      }
    }
  }
}

int Front::add_or_close(int a, int b, int c) {
  const int existing = find(a, b, c);
  if (existing >= 0) {
    remove(existing);
    return -1;
  }
  const Point& pa = points_[a];
  const Point& pb = points_[b];
  const Point& pc = points_[c];
  const double area = 0.5 * std::sqrt(CGAL::cross_product(pb - pa, pc - pa).squared_length());
  const int id = int(faces_.size());
  faces_.push_back({{a, b, c}, true, area, compact(pa.bbox() + pb.bbox() + pc.bbox())});
  count_edges(faces_[id].v, +1);
  link_faces(id, +1);
  index_.insert(id, box(id));
  ++alive_count_;
  added_log_.push_back(id);
  return id;
}

void Front::remove(int face) {
  FrontFace& f = faces_[face];
  if (!f.alive) return;
  f.alive = false;
  count_edges(f.v, -1);
  link_faces(face, -1);
  index_.erase(face, box(face));
  --alive_count_;
  removed_log_.push_back(face);
}

int Front::find(int a, int b, int c) const {
  if (a >= int(stars_.size())) return -1;
  for (int f : stars_[a].faces) {
    const auto& v = faces_[f].v;
    const bool has_b = v[0] == b || v[1] == b || v[2] == b;
    const bool has_c = v[0] == c || v[1] == c || v[2] == c;
    if (has_b && has_c) return f;
  }
  return -1;
}

bool Front::on_front(const Blocker& b) const {
  switch (b.kind) {
    case Blocker::Kind::face: return alive(b.a);
    case Blocker::Kind::node: return !faces_around(b.a).empty();
    case Blocker::Kind::edge: return edge_count(b.a, b.b) > 0;
    case Blocker::Kind::none: break;
  }
  return false;
}

int Front::edge_count(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  if (lo >= int(stars_.size())) return 0;
  for (const auto& [end, count] : stars_[lo].edges)
    if (end == hi) return count;
  return 0;
}

std::vector<int> Front::alive_faces() const {
  std::vector<int> ids;
  for (int i = 0; i < int(faces_.size()); ++i)
    if (faces_[i].alive) ids.push_back(i);
  return ids;
}

}  // namespace tetfront::front
