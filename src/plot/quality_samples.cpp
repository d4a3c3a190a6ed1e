#include "plot/quality_samples.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "kernel.h"
#include "quality/tet_metrics.h"

namespace tetfront::plot {
namespace {

Point to_point(const Point3& p) { return Point(p[0], p[1], p[2]); }

std::array<Point, 4> corners(const TetMesh& mesh, const Tet& t) {
  return {to_point(mesh.points[t[0]]), to_point(mesh.points[t[1]]),
          to_point(mesh.points[t[2]]), to_point(mesh.points[t[3]])};
}

double measure_corners(const std::array<Point, 4>& c, Measure measure) {
  switch (measure) {
    case Measure::sigma_min: return quality::sigma_min(c[0], c[1], c[2], c[3]);
    case Measure::rho: return quality::radius_ratio(c[0], c[1], c[2], c[3]);
    case Measure::eta: return quality::mean_ratio(c[0], c[1], c[2], c[3]);
  }
  throw std::logic_error("measure_corners: unknown measure");
}

// The unique edges as (smaller << 32 | larger) keys, sorted.
std::vector<std::uint64_t> unique_edges(const TetMesh& mesh) {
  static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::vector<std::uint64_t> keys;
  keys.reserve(6 * mesh.tets.size());
  for (const Tet& t : mesh.tets)
    for (const auto& e : kEdges) {
      const auto a = std::uint32_t(std::min(t[e[0]], t[e[1]]));
      const auto b = std::uint32_t(std::max(t[e[0]], t[e[1]]));
      keys.push_back((std::uint64_t(a) << 32) | b);
    }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

double distance(const Point3& a, const Point3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

std::optional<Measure> measure_by_name(const std::string& name) {
  if (name == "sigma_min") return Measure::sigma_min;
  if (name == "rho") return Measure::rho;
  if (name == "eta") return Measure::eta;
  return std::nullopt;
}

const char* measure_symbol(Measure measure) {
  switch (measure) {
    case Measure::sigma_min: return "σ_min";
    case Measure::rho: return "ρ";
    case Measure::eta: return "η";
  }
  return "?";
}

void check_tet_indices(const TetMesh& mesh) {
  const auto n = static_cast<long long>(mesh.points.size());
  for (std::size_t i = 0; i < mesh.tets.size(); ++i)
    for (const int v : mesh.tets[i])
      if (v < 0 || v >= n)
        throw std::invalid_argument("tet " + std::to_string(i) + " has vertex " +
                                    std::to_string(v) + ", out of range [0, " +
                                    std::to_string(n) + ")");
}

QualitySamples sample_quality(const TetMesh& mesh) {
  check_tet_indices(mesh);
  QualitySamples samples;
  for (const Tet& t : mesh.tets) {
    const auto c = corners(mesh, t);
    samples.sigma_min.push_back(measure_corners(c, Measure::sigma_min));
    samples.rho.push_back(measure_corners(c, Measure::rho));
    samples.eta.push_back(measure_corners(c, Measure::eta));
    samples.volume.push_back(quality::signed_volume(c[0], c[1], c[2], c[3]));
  }
  for (const std::uint64_t key : unique_edges(mesh))
    samples.edge_length.push_back(
        distance(mesh.points[key >> 32], mesh.points[key & 0xffffffffu]));
  return samples;
}

std::vector<double> measure_tets(const TetMesh& mesh, Measure measure) {
  check_tet_indices(mesh);
  std::vector<double> values;
  values.reserve(mesh.tets.size());
  for (const Tet& t : mesh.tets) values.push_back(measure_corners(corners(mesh, t), measure));
  return values;
}

}  // namespace tetfront::plot
