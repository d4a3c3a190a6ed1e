#include "stages/exact_scale.h"

#include <algorithm>
#include <cmath>

#include "numerics/power_of_two_scale.h"

namespace tetfront::stages {

SurfaceMesh scaled_surface(const SurfaceMesh& surface, int k) {
  SurfaceMesh out = surface;
  numerics::scale_points(out.points, k);
  return out;
}

void scale_back(MeshResult& result, const SurfaceMesh& original, int k) {
  std::vector<Point3>& points = result.mesh.points;
  const std::size_t inputs = std::min(points.size(), original.points.size());
  std::copy(original.points.begin(), original.points.begin() + inputs, points.begin());
  for (std::size_t i = inputs; i < points.size(); ++i) numerics::scale_point(points[i], -k);
  result.size_used = std::ldexp(result.size_used, -k);
  result.size_field.h_min = std::ldexp(result.size_field.h_min, -k);
  result.size_field.h_max = std::ldexp(result.size_field.h_max, -k);
  for (FrontRegion& region : result.front_regions) {
    numerics::scale_point(region.min, -k);
    numerics::scale_point(region.max, -k);
  }
}

}  // namespace tetfront::stages
