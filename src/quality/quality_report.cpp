#include "quality/quality_report.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "numerics/power_of_two_scale.h"
#include "quality/tet_metrics.h"

namespace tetfront::quality {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Keys (first, rest) grouped by `first`, a vertex index, then sorted and
// deduplicated within each group: rest[offsets[v] .. offsets[v+1]) are the
// distinct rests of the keys whose first is v. A counting sort plus many
// small sorts is much faster than one sort of all the keys.
template <class Rest>
struct GroupedKeys {
  std::vector<std::size_t> offsets;
  std::vector<Rest> rest;
};

// for_each_key(emit) must call emit(first, rest) for every key, the same way
// each time: it is called twice, to count and to fill.
template <class Rest, class ForEachKey>
GroupedKeys<Rest> group_unique(std::size_t vertex_count, ForEachKey for_each_key) {
  GroupedKeys<Rest> groups;
  groups.offsets.assign(vertex_count + 1, 0);
  for_each_key([&](int first, Rest) { ++groups.offsets[first + 1]; });
  for (std::size_t v = 0; v < vertex_count; ++v) groups.offsets[v + 1] += groups.offsets[v];
  groups.rest.resize(groups.offsets[vertex_count]);
  std::vector<std::size_t> cursor(groups.offsets.begin(), groups.offsets.end() - 1);
  for_each_key([&](int first, Rest rest) { groups.rest[cursor[first]++] = rest; });

  std::size_t kept = 0;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto begin = groups.rest.begin() + groups.offsets[v];
    const auto end = groups.rest.begin() + groups.offsets[v + 1];
    std::sort(begin, end);
    const auto unique_end = std::unique(begin, end);
    groups.offsets[v] = kept;
    kept = std::copy(begin, unique_end, groups.rest.begin() + kept) - groups.rest.begin();
  }
  groups.offsets[vertex_count] = kept;
  groups.rest.resize(kept);
  return groups;
}

constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// Unique edges, grouped by their smaller vertex; rest is the larger one.
GroupedKeys<int> unique_edges(const TetMesh& mesh) {
  return group_unique<int>(mesh.points.size(), [&](auto emit) {
    for (const Tet& t : mesh.tets)
      for (const auto& e : kTetEdges) {
        const int a = t[e[0]], b = t[e[1]];
        if (a < b) emit(a, b); else emit(b, a);
      }
  });
}

// Number of distinct triangles among the tets' faces.
std::size_t count_unique_faces(const TetMesh& mesh) {
  const auto groups = group_unique<std::uint64_t>(mesh.points.size(), [&](auto emit) {
    for (const Tet& t : mesh.tets)
      for (const auto& f : kTetFaces) {
        int v[3] = {t[f[0]], t[f[1]], t[f[2]]};
        std::sort(v, v + 3);
        emit(v[0], (std::uint64_t(std::uint32_t(v[1])) << 32) | std::uint32_t(v[2]));
      }
  });
  return groups.rest.size();
}

void check_indices(const TetMesh& mesh) {
  const auto n = static_cast<std::int64_t>(mesh.points.size());
  for (std::size_t i = 0; i < mesh.tets.size(); ++i)
    for (const int v : mesh.tets[i])
      if (v < 0 || v >= n)
        throw std::invalid_argument("measure_quality: tet " + std::to_string(i) +
                                    " has vertex " + std::to_string(v) + " of " +
                                    std::to_string(n));
}

Point to_point(const Point3& p) { return Point(p[0], p[1], p[2]); }

double distance(const Point3& a, const Point3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// Two passes (mean first) keep σ accurate when σ << μ, as for V.
Stats summarize(const std::vector<double>& values, bool threshold_on_normalized) {
  Stats s;
  s.count = values.size();
  if (values.empty()) {
    s.min = s.mean = s.max = s.std = kNaN;
    s.norm_min = s.norm_max = s.norm_std = s.frac_above_half = kNaN;
    return s;
  }
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  double sum = 0;
  for (const double x : values) sum += x;
  s.mean = sum / values.size();
  double squares = 0;
  for (const double x : values) squares += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(squares / values.size());
  const bool normalizable = s.mean != 0;
  s.norm_min = normalizable ? s.min / s.mean : kNaN;
  s.norm_max = normalizable ? s.max / s.mean : kNaN;
  s.norm_std = normalizable ? s.std / s.mean : kNaN;
  const double threshold = threshold_on_normalized ? 0.5 * s.mean : 0.5;
  if (threshold_on_normalized && !normalizable) {
    s.frac_above_half = kNaN;
  } else {
    const auto above = std::count_if(values.begin(), values.end(),
                                     [&](double x) { return x > threshold; });
    s.frac_above_half = double(above) / values.size();
  }
  return s;
}

struct TetSamples {
  std::vector<double> volume, sigma_min, rho;  // V, σ_min, ρ
};

TetSamples measure_tets(const TetMesh& mesh) {
  TetSamples samples;
  const std::size_t n = mesh.tets.size();
  samples.volume.reserve(n);
  samples.sigma_min.reserve(n);
  samples.rho.reserve(n);
  for (const Tet& t : mesh.tets) {
    const Point a = to_point(mesh.points[t[0]]), b = to_point(mesh.points[t[1]]);
    const Point c = to_point(mesh.points[t[2]]), d = to_point(mesh.points[t[3]]);
    samples.volume.push_back(signed_volume(a, b, c, d));
    samples.sigma_min.push_back(sigma_min(a, b, c, d));
    samples.rho.push_back(radius_ratio(a, b, c, d));
  }
  return samples;
}

ShapeReport measure_tet_shapes(const TetMesh& mesh) {
  std::vector<double> eta, dihedral;  // η; six angles per tet
  eta.reserve(mesh.tets.size());
  dihedral.reserve(6 * mesh.tets.size());
  for (const Tet& t : mesh.tets) {
    const Point a = to_point(mesh.points[t[0]]), b = to_point(mesh.points[t[1]]);
    const Point c = to_point(mesh.points[t[2]]), d = to_point(mesh.points[t[3]]);
    eta.push_back(mean_ratio(a, b, c, d));
    for (const double angle : dihedral_angles_deg(a, b, c, d)) dihedral.push_back(angle);
  }
  ShapeReport report;
  report.tets = mesh.tets.size();
  report.eta = summarize(eta, false);
  report.dihedral = summarize(dihedral, true);
  report.dihedrals_below_10_deg = static_cast<std::size_t>(
      std::count_if(dihedral.begin(), dihedral.end(), [](double a) { return a < 10.0; }));
  for (std::size_t t = 0; t + 6 <= dihedral.size(); t += 6)
    report.tets_with_dihedral_below_10_deg += std::any_of(
        dihedral.begin() + t, dihedral.begin() + t + 6, [](double a) { return a < 10.0; });
  return report;
}

std::vector<double> edge_lengths(const TetMesh& mesh, const GroupedKeys<int>& edges) {
  std::vector<double> lengths;
  lengths.reserve(edges.rest.size());
  for (std::size_t u = 0; u + 1 < edges.offsets.size(); ++u)
    for (std::size_t k = edges.offsets[u]; k < edges.offsets[u + 1]; ++k)
      lengths.push_back(distance(mesh.points[u], mesh.points[edges.rest[k]]));
  return lengths;
}

io::JsonObject stats_json(const Stats& s) {
  io::JsonObject object;
  object.add("min", s.min).add("mean", s.mean).add("max", s.max).add("std", s.std);
  object.add("frac_above_half", s.frac_above_half);
  object.add("norm_min", s.norm_min).add("norm_max", s.norm_max).add("norm_std", s.norm_std);
  return object;
}

// Left-aligns a UTF-8 label in `width` columns (one column per code point).
std::string pad(const std::string& label, std::size_t width) {
  std::size_t columns = 0;
  for (const char c : label)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++columns;
  return label + std::string(width > columns ? width - columns : 0, ' ');
}

std::string cell(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " %11.3e", value);
  return buffer;
}

std::string table_row(const std::string& label, const Stats& s) {
  // cell() prints four significant digits.
  return pad(label, 10) + cell(s.min) + cell(s.mean) + cell(s.max) + cell(s.std) + "  |" +
         cell(s.norm_min) + cell(s.norm_max) + cell(s.norm_std) + "  |" +
         cell(printable_fraction(s.frac_above_half, 1e-4)) + "\n";
}

struct TriangleHash {
  std::size_t operator()(const std::array<int, 3>& t) const {
    std::uint64_t h = std::uint32_t(t[0]);
    h = h * 0x9E3779B97F4A7C15ULL + std::uint32_t(t[1]);
    h = h * 0x9E3779B97F4A7C15ULL + std::uint32_t(t[2]);
    return std::size_t(h ^ (h >> 29));
  }
};

std::array<int, 3> sorted(std::array<int, 3> t) {
  std::sort(t.begin(), t.end());
  return t;
}

// measure_boundary_faces of a mesh whose tets' indices are checked.
BoundaryFaceReport boundary_faces_of(const TetMesh& mesh) {
  BoundaryFaceReport r;
  r.triangles = mesh.boundary.size();
  // Each distinct boundary triangle (sorted vertices) by its first index, and
  // per index its first tet (-1: none yet); sums in triangle order.
  std::unordered_map<std::array<int, 3>, int, TriangleHash> index_of;
  std::vector<int> tet_on(mesh.boundary.size(), -1);
  const auto n = static_cast<std::int64_t>(mesh.points.size());
  std::vector<bool> on_boundary(mesh.points.size(), false);
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    for (const int v : mesh.boundary[i]) {
      if (v < 0 || v >= n)
        throw std::invalid_argument("measure_quality: boundary triangle " + std::to_string(i) +
                                    " has vertex " + std::to_string(v) + " of " +
                                    std::to_string(n));
      on_boundary[v] = true;
    }
    index_of.emplace(sorted(mesh.boundary[i]), int(i));
  }
  for (int t = 0; t < int(mesh.tets.size()); ++t) {
    const Tet& v = mesh.tets[t];
    // Most tets have at most two boundary vertices, hence no boundary face.
    int boundary_vertices = 0;
    for (const int u : v) boundary_vertices += on_boundary[u];
    if (boundary_vertices < 3) continue;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> face{};
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != skip) face[j++] = v[k];
      const auto it = index_of.find(sorted(face));
      if (it != index_of.end() && tet_on[it->second] < 0) tet_on[it->second] = t;
    }
  }
  double eta_sum = 0, bound_sum = 0;
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i) {
    if (tet_on[i] < 0) continue;
    const Tet& v = mesh.tets[tet_on[i]];
    const Triangle& triangle = mesh.boundary[i];
    ++r.tets;
    eta_sum += mean_ratio(to_point(mesh.points[v[0]]), to_point(mesh.points[v[1]]),
                          to_point(mesh.points[v[2]]), to_point(mesh.points[v[3]]));
    bound_sum += best_mean_ratio_on_triangle(to_point(mesh.points[triangle[0]]),
                                             to_point(mesh.points[triangle[1]]),
                                             to_point(mesh.points[triangle[2]]));
  }
  r.eta_mean = r.tets > 0 ? eta_sum / double(r.tets) : kNaN;
  r.eta_bound_mean = r.tets > 0 ? bound_sum / double(r.tets) : kNaN;
  return r;
}

}  // namespace

std::vector<std::pair<int, int>> unique_edge_list(const TetMesh& mesh) {
  const GroupedKeys<int> edges = unique_edges(mesh);
  std::vector<std::pair<int, int>> list;
  list.reserve(edges.rest.size());
  for (std::size_t u = 0; u + 1 < edges.offsets.size(); ++u)
    for (std::size_t k = edges.offsets[u]; k < edges.offsets[u + 1]; ++k)
      list.emplace_back(int(u), edges.rest[k]);
  return list;
}

namespace {

// The mesh scaled by 2^k (numerics/power_of_two_scale.h): the shape measures
// are the same, lengths times 2^k, volumes times 2^3k.
TetMesh scaled_copy(const TetMesh& mesh, int k) {
  TetMesh out = mesh;
  numerics::scale_points(out.points, k);
  return out;
}

// A length or volume measure taken at scale 2^k, at scale 1 (`power`: 1 for
// lengths, 3 for volumes); the normalised values do not change.
void scale_back(Stats& s, int k, int power) {
  for (double* x : {&s.min, &s.mean, &s.max, &s.std}) *x = std::ldexp(*x, -k * power);
}

// The distinct edge nodes of a second-order mesh (0 for a linear one).
std::size_t count_edge_nodes(const TetMesh& mesh) {
  std::vector<char> seen(mesh.points.size(), 0);
  std::size_t count = 0;
  const auto mark = [&](const auto& nodes) {
    for (const int v : nodes)
      if (v >= 0 && v < int(seen.size()) && !seen[v]) seen[v] = 1, ++count;
  };
  for (const auto& nodes : mesh.tet_edge_nodes) mark(nodes);
  for (const auto& nodes : mesh.boundary_edge_nodes) mark(nodes);
  return count;
}

QualityReport measure_quality_as_given(const TetMesh& mesh) {
  QualityReport report;
  report.edge_nodes = count_edge_nodes(mesh);
  report.vertices = mesh.points.size() - report.edge_nodes;
  report.tets = mesh.tets.size();
  std::vector<int> labels = mesh.tet_regions;
  std::sort(labels.begin(), labels.end());
  report.regions = std::max<std::size_t>(
      1, std::unique(labels.begin(), labels.end()) - labels.begin());
  const auto edges = unique_edges(mesh);
  report.edges = edges.rest.size();
  report.faces = count_unique_faces(mesh);
  report.edge_length = summarize(edge_lengths(mesh, edges), true);
  const TetSamples samples = measure_tets(mesh);
  report.volume = summarize(samples.volume, true);
  report.sigma_min = summarize(samples.sigma_min, false);
  report.rho = summarize(samples.rho, false);
  const ShapeReport shapes = measure_tet_shapes(mesh);
  report.eta = shapes.eta;
  report.dihedral = shapes.dihedral;
  report.dihedrals_below_10_deg = shapes.dihedrals_below_10_deg;
  report.tets_with_dihedral_below_10_deg = shapes.tets_with_dihedral_below_10_deg;
  report.boundary_faces = boundary_faces_of(mesh);  // indices checked by the caller
  return report;
}

}  // namespace

// Each measure is taken at a scale near 1, so that a mesh far from unit
// size does not overflow or underflow them.
BoundaryFaceReport measure_boundary_faces(const TetMesh& mesh) {
  check_indices(mesh);
  const int k = numerics::normalising_exponent(mesh.points);
  return k == 0 ? boundary_faces_of(mesh) : boundary_faces_of(scaled_copy(mesh, k));
}

QualityReport measure_quality(const TetMesh& mesh) {
  check_indices(mesh);
  const int k = numerics::normalising_exponent(mesh.points);
  if (k == 0) return measure_quality_as_given(mesh);
  QualityReport report = measure_quality_as_given(scaled_copy(mesh, k));
  scale_back(report.edge_length, k, 1);
  scale_back(report.volume, k, 3);
  return report;
}

ShapeReport measure_shapes(const TetMesh& mesh) {
  check_indices(mesh);
  const int k = numerics::normalising_exponent(mesh.points);
  return k == 0 ? measure_tet_shapes(mesh) : measure_tet_shapes(scaled_copy(mesh, k));
}

double printable_fraction(double fraction, double resolution) {
  return fraction < 1.0 ? std::min(fraction, 1.0 - resolution) : fraction;
}

std::string format_table(const QualityReport& r) {
  std::string out;
  out += "vertices " + std::to_string(r.vertices) + "  edges " + std::to_string(r.edges) +
         "  faces " + std::to_string(r.faces) + "  tets " + std::to_string(r.tets) +
         (r.regions > 1 ? "  regions " + std::to_string(r.regions) : "") +
         (r.edge_nodes ? "  (second order: " + std::to_string(r.edge_nodes) + " edge nodes)" : "") +
         "\n";
  out += pad("", 10);
  out += "         min           μ         max           σ  |";
  out += "    norm min    norm max      norm σ  |    frac>0.5\n";
  out += table_row("ℓ", r.edge_length);
  out += table_row("V", r.volume);
  out += table_row("σ_min", r.sigma_min);
  out += table_row("ρ", r.rho);
  out += table_row("η", r.eta);
  out += table_row("dihedral", r.dihedral);
  out += "dihedral angles in degrees; " + std::to_string(r.dihedrals_below_10_deg) +
         " below 10°, in " + std::to_string(r.tets_with_dihedral_below_10_deg) + " tets\n";
  out += "normalised = value / μ; frac>0.5 is of x/μ for ℓ, V and dihedral, of x for the rest\n";
  const BoundaryFaceReport& b = r.boundary_faces;
  if (b.tets > 0) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "boundary: %zu tets on its %zu triangles, η mean %.4f; the best tet on each "
                  "triangle would give %.4f\n",
                  b.tets, b.triangles, b.eta_mean, b.eta_bound_mean);
    out += line;
  }
  return out;
}

io::JsonObject to_json_object(const QualityReport& r) {
  io::JsonObject object;
  object.add("vertices", r.vertices).add("edges", r.edges).add("faces", r.faces);
  object.add("edge_nodes", r.edge_nodes);
  object.add("regions", r.regions);
  object.add("tets", r.tets).add("dihedrals_below_10_deg", r.dihedrals_below_10_deg);
  object.add("tets_with_dihedral_below_10_deg", r.tets_with_dihedral_below_10_deg);
  object.add("edge_length", stats_json(r.edge_length));
  object.add("volume", stats_json(r.volume));
  object.add("sigma_min", stats_json(r.sigma_min));
  object.add("rho", stats_json(r.rho));
  object.add("eta", stats_json(r.eta));
  object.add("dihedral", stats_json(r.dihedral));
  io::JsonObject boundary;
  boundary.add("triangles", r.boundary_faces.triangles).add("tets", r.boundary_faces.tets);
  boundary.add("eta_mean", r.boundary_faces.eta_mean);
  boundary.add("eta_bound_mean", r.boundary_faces.eta_bound_mean);
  object.add("boundary_faces", boundary);
  return object;
}

std::string to_json(const QualityReport& report) { return to_json_object(report).str(); }

}  // namespace tetfront::quality
