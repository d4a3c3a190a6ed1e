#include "size/size_field.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

namespace tetfront::size {
namespace {

using PointMap = CGAL::Pointer_property_map<Point>::const_type;
using BaseTraits = CGAL::Search_traits_3<Kernel>;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, BaseTraits>;
using Distance = CGAL::Distance_adapter<std::size_t, PointMap, CGAL::Euclidean_distance<BaseTraits>>;
using Tree = CGAL::Kd_tree<Traits>;
using Incremental = CGAL::Orthogonal_incremental_neighbor_search<Traits, Distance>;

double length(const Point3& a, const Point3& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

struct SizeField::Graded {
  std::vector<Point> points;        // the surface vertices
  std::vector<double> raw;          // h_v
  std::vector<double> at_vertex;    // h at each surface vertex (exact minimum)
  double slope = 0;                 // gradation - 1
  double cap = 0;
  double min_raw = 0;
  std::unique_ptr<Tree> tree;

  // The minimum at x: visits vertices by distance until no farther one
  // can beat the best cone, so it is exact.
  double exact_at(const Point& x) const {
    double best = cap;
    Incremental search(*tree, x, 0.0, true, Distance(PointMap(points.data())));
    for (auto it = search.begin(); it != search.end(); ++it) {
      const double d = std::sqrt(it->second);
      if (min_raw + slope * d >= best) break;
      best = std::min(best, raw[it->first] + slope * d);
    }
    return best;
  }
};

std::vector<double> vertex_edge_sizes(const SurfaceMesh& s) {
  std::vector<double> sum(s.points.size(), 0.0);
  std::vector<int> count(s.points.size(), 0);
  // Each edge of a closed surface is a side of two triangles: counted once
  // per side, it weighs the same at both ends.
  for (const Triangle& t : s.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      const double l = length(s.points[a], s.points[b]);
      sum[a] += l, sum[b] += l;
      count[a] += 1, count[b] += 1;
    }
  for (std::size_t v = 0; v < sum.size(); ++v)
    if (count[v] > 0) sum[v] /= count[v];
  return sum;
}

namespace {

// The smallest size whose weight, with that of the smaller ones, reaches q
// of the total (pairs of size and weight, sorted).
double weighted_quantile(const std::vector<std::pair<double, double>>& sorted, double total,
                         double q) {
  double below = 0;
  for (const auto& [size, weight] : sorted) {
    below += weight;
    if (below >= q * total) return size;
  }
  return sorted.back().first;
}

// A third of the area of each triangle at each of its vertices.
std::vector<double> vertex_areas(const SurfaceMesh& s) {
  std::vector<double> area(s.points.size(), 0.0);
  for (const Triangle& t : s.triangles) {
    const Point3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    const double third = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 6.0;
    for (int corner : t) area[corner] += third;
  }
  return area;
}

}  // namespace

bool sizes_vary(const SurfaceMesh& surface, const std::vector<double>& sizes) {
  std::vector<std::pair<double, double>> used;  // (h_v, area at v) of the used vertices
  const std::vector<double> area = vertex_areas(surface);
  double total_area = 0;
  for (std::size_t v = 0; v < sizes.size(); ++v)
    if (sizes[v] > 0) {
      used.emplace_back(sizes[v], area[v]);
      total_area += area[v];
    }
  if (used.size() < 20) return false;
  std::sort(used.begin(), used.end());  // by h_v first
  const double p5 = used[used.size() / 20].first;
  const double p95 = used[used.size() - 1 - used.size() / 20].first;
  if (p95 > 3.0 * p5) return true;
  if (!(total_area > 0)) return false;
  return weighted_quantile(used, total_area, 0.95) > 4.0 * p5;
}

SizeField SizeField::uniform(double h) { return SizeField(h, nullptr, 1.0); }

SizeField SizeField::graded(const SurfaceMesh& surface, std::vector<double> vertex_sizes,
                            double gradation, double cap) {
  auto g = std::make_shared<Graded>();
  g->raw = std::move(vertex_sizes);
  g->slope = std::max(gradation - 1.0, 0.0);
  g->cap = cap;
  std::vector<std::size_t> used;
  for (std::size_t v = 0; v < surface.points.size(); ++v) {
    const Point3& p = surface.points[v];
    g->points.emplace_back(p[0], p[1], p[2]);
    if (g->raw[v] > 0) used.push_back(v);  // an unused vertex has no size
  }
  g->min_raw = cap;
  for (std::size_t v : used) g->min_raw = std::min(g->min_raw, g->raw[v]);
  g->tree = std::make_unique<Tree>(used.begin(), used.end(), Tree::Splitter(),
                                   Traits(PointMap(g->points.data())));
  g->tree->build();
  g->at_vertex.resize(g->points.size(), cap);
  for (std::size_t v : used) g->at_vertex[v] = g->exact_at(g->points[v]);
  return SizeField(0.0, std::move(g), 1.0);
}

double SizeField::at(const Point& x) const {
  return is_uniform() ? uniform_h_ * scale_ : graded_->exact_at(x) * scale_;
}

double SizeField::at_vertex(int v) const {
  return is_uniform() ? uniform_h_ * scale_ : graded_->at_vertex[v] * scale_;
}

double SizeField::cap() const { return (is_uniform() ? uniform_h_ : graded_->cap) * scale_; }

SizeField SizeField::scaled(double factor) const {
  return SizeField(uniform_h_, graded_, scale_ * factor);
}

}  // namespace tetfront::size
