#include "stages/ideal_node.h"

#include <algorithm>
#include <cmath>

#include "numerics/face_normal.h"

namespace tetfront::stages {

IdealNode ideal_node(const Point& a, const Point& b, const Point& c, double size) {
  IdealNode node;
  node.unit_normal = numerics::unit_face_normal(a, b, c);
  node.foot = CGAL::centroid(a, b, c);
  const double mean_edge = (std::sqrt((b - a).squared_length()) +
                            std::sqrt((c - b).squared_length()) +
                            std::sqrt((a - c).squared_length())) / 3.0;
  node.target_length = std::clamp(size, 0.7 * mean_edge, 1.4 * mean_edge);
  const double spread_sq = ((a - node.foot).squared_length() +
                            (b - node.foot).squared_length() +
                            (c - node.foot).squared_length()) / 3.0;
  const double floor = 0.35 * mean_edge;
  node.height = std::sqrt(std::max(node.target_length * node.target_length - spread_sq,
                                   floor * floor));
  node.point = ideal_point_at(node, 1.0);
  node.search_radius = std::sqrt(std::max({(a - node.point).squared_length(),
                                           (b - node.point).squared_length(),
                                           (c - node.point).squared_length()}));
  return node;
}

}  // namespace tetfront::stages
