#include "stages/parameters.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace tetfront::stages {
namespace {

const double kDegree = M_PI / 180.0;

LoopCriteria decayed_criteria(const Options& o, int stage, double factor) {
  LoopCriteria c;
  c.stage = stage;
  c.min_face_point = o.min_face_point_distance * factor;
  c.min_edge_point = o.min_edge_point_distance * factor;
  c.min_edge_edge = o.min_edge_edge_distance * factor;
  c.min_face_edge_angle = o.min_face_edge_angle_deg * kDegree * factor;
  c.min_face_face_angle = o.min_face_face_angle_deg * kDegree * factor;
  return c;
}

std::vector<double> shrinking_heights(const Options& o) {
  std::vector<double> heights;
  // The small slack keeps 0.8^k that rounds just below the floor.
  for (double h = 1.0; h >= o.ideal_height_floor - 1e-9; h *= o.ideal_height_shrink)
    heights.push_back(h);
  return heights;
}

}  // namespace

int resolved_threads(int requested) {
  if (requested <= 0) requested = int(std::thread::hardware_concurrency());
  return std::clamp(requested, 1, 2);
}

Parameters derive_parameters(const Options& o, double size) {
  Parameters p;
  p.threads = resolved_threads(o.threads);
  p.size = size;
  p.max_passes_per_level = o.max_passes_per_level;
  p.last_level_stall_passes = o.last_level_stall_passes;
  double factor = 1.0;
  for (double min_quality : o.stage1_min_quality) {
    LoopCriteria c = decayed_criteria(o, 1, factor);
    c.min_quality = min_quality;
    c.min_point_face = o.min_point_face_distance;
    c.ideal_heights = {1.0};
    p.stage1.push_back(c);
    factor *= o.criteria_decay;
  }
  double point_face = o.min_point_face_distance;
  const int loops = int(o.stage2_min_quality.size());
  for (int k = 0; k < loops; ++k) {
    const bool last = k + 1 == loops;
    LoopCriteria c = decayed_criteria(o, 2, last ? 0.0 : factor);
    c.min_quality = o.stage2_min_quality[k];
    c.min_point_face = last ? 0.0 : point_face;
    c.ideal_heights = shrinking_heights(o);
    c.search_radius_factor = 1.5;
    p.stage2.push_back(c);
    factor *= o.criteria_decay;
    point_face *= o.point_face_distance_decay;
  }
  return p;
}

}  // namespace tetfront::stages
