// Alg. 1, the main scheme: Stage 1, Stage 2, and restarts by size
// perturbation while the front is not empty; then the exact certificate.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>

#include "certify/certificate.h"
#include "elements/solid_regions.h"
#include "io/union_find.h"
#include "numerics/power_of_two_scale.h"
#include "optimize/boundary_first.h"
#include "optimize/optimize_mesh.h"
#include "quality/quality_report.h"
#include "size/size_field.h"
#include "stages/build_state.h"
#include "stages/exact_scale.h"
#include "stages/mesher.h"
#include "stages/retreat.h"
#include "stages/stages.h"
#include "stages/stall_counter.h"
#include "stages/star_fill.h"
#include "stages/steiner_fill.h"
#include "tetfront/tetfront.h"

namespace tetfront {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double mean_edge_length(const SurfaceMesh& s) {
  // Each edge of a closed surface appears in two triangles: the mean over
  // triangle sides equals the mean over edges.
  double sum = 0;
  for (const Triangle& t : s.triangles)
    for (int i = 0; i < 3; ++i) {
      const Point3& a = s.points[t[i]];
      const Point3& b = s.points[t[(i + 1) % 3]];
      sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                       (a[2] - b[2]) * (a[2] - b[2]));
    }
  return sum / (3.0 * double(s.triangles.size()));
}

// The scale of try k: 1, then 1 + δ_k.
double scale_of_try(const Options& o, int k) {
  return k == 0 ? 1.0 : 1.0 + o.restart_deltas[(k - 1) % o.restart_deltas.size()];
}

// Whether the surface's triangles form more than one shell, connected through
// shared vertices (a valid surface's shells share none): else the mesh is one
// solid, and solid_regions need not run.
bool has_several_shells(const SurfaceMesh& surface) {
  const std::vector<int> shells = io::shell_of_triangles(surface.points.size(), surface.triangles);
  return std::any_of(shells.begin(), shells.end(), [](int shell) { return shell > 0; });
}

// The paper's constant h_E, or the graded field (see Options::size_mode).
size::SizeField make_size_field(const SurfaceMesh& surface, const Options& o) {
  const std::vector<double> h_v = size::vertex_edge_sizes(surface);
  const bool graded = o.size_mode == SizeMode::graded ||
                      (o.size_mode == SizeMode::automatic && size::sizes_vary(surface, h_v));
  if (!graded) return size::SizeField::uniform(o.size > 0 ? o.size : mean_edge_length(surface));
  const double cap = o.size > 0 ? o.size : *std::max_element(h_v.begin(), h_v.end());
  return size::SizeField::graded(surface, h_v, o.gradation, cap);
}

// h over the mesh vertices and ℓ/h over its edges, h the mean at the ends.
SizeFieldReport measure_size_field(const TetMesh& mesh, const size::SizeField& field,
                                   int inputs) {
  SizeFieldReport r;
  std::vector<double> h(mesh.points.size());
  for (int v = 0; v < int(h.size()); ++v) {
    const Point3& p = mesh.points[v];
    h[v] = v < inputs ? field.at_vertex(v) : field.at(Point(p[0], p[1], p[2]));
  }
  if (h.empty()) return r;
  r.h_min = *std::min_element(h.begin(), h.end());
  r.h_max = *std::max_element(h.begin(), h.end());
  const std::vector<std::pair<int, int>> edges = quality::unique_edge_list(mesh);
  double sum = 0, sum_sq = 0, within = 0;
  for (const auto& [a, b] : edges) {
    const Point3& p = mesh.points[a];
    const Point3& q = mesh.points[b];
    const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                               (p[2] - q[2]) * (p[2] - q[2]));
    const double ratio = l / (0.5 * (h[a] + h[b]));
    sum += ratio, sum_sq += ratio * ratio;
    within += ratio >= 0.7 && ratio <= 1.4;
  }
  const double n = double(std::max<std::size_t>(edges.size(), 1));
  r.ratio_mean = sum / n;
  r.ratio_std = std::sqrt(std::max(sum_sq / n - r.ratio_mean * r.ratio_mean, 0.0));
  r.ratio_frac_within = within / n;
  return r;
}

// The alive tets, with the Steiner points they use renumbered after the
// input points (which all stay, bit-exact and in input order).
TetMesh to_tet_mesh(const stages::BuildState& s, const SurfaceMesh& surface) {
  TetMesh mesh;
  mesh.points = surface.points;
  mesh.boundary = surface.triangles;
  const int inputs = int(surface.points.size());
  std::vector<int> new_index(s.points.size(), -1);
  for (int i = 0; i < inputs; ++i) new_index[i] = i;
  for (std::size_t t = 0; t < s.tets.size(); ++t) {
    if (!s.tet_alive[t]) continue;
    Tet tet = s.tets[t];
    for (int& v : tet) {
      if (new_index[v] < 0) {
        new_index[v] = int(mesh.points.size());
        mesh.points.push_back({s.points[v].x(), s.points[v].y(), s.points[v].z()});
      }
      v = new_index[v];
    }
    mesh.tets.push_back(tet);
    mesh.tet_stage.push_back(s.tet_stage[t]);
  }
  return mesh;
}

// Steiner fills, each followed by star fills, while they make tets and
// the front keeps shrinking (and no stop is asked).
void run_steiner_fills(stages::BuildState& s, const Options& o, int round,
                       stages::Progress& progress, MeshResult& result) {
  stages::StallCounter stall(s.front.size());
  for (int i = 0; i < o.steiner_fills_per_round && s.front.size() > 0 && !progress.poll();
       ++i) {
    if (stall.after_round(s.front.size()) > o.steiner_fill_stall)
      break;  // the fills no longer shrink the front: retreat instead
    const int used = stages::fill_from_steiner_points(s, o.steiner_fill_max_faces);
    if (used == 0) break;
    result.steiner_fills += used;
    result.star_fills += stages::fill_star_shaped_cavities(s);
    progress.fallback(round + 1, std::size_t(s.alive_tets()), s.front.size());
  }
}

// After Stage 2: star-fill cavities, then Steiner-fill the rest, else
// retreat and run Stage 2 again.
void run_fallbacks(stages::BuildState& s, const Options& o, stages::Progress& progress,
                   MeshResult& result) {
  for (int round = 0; round < o.fallback_rounds && s.front.size() > 0 && !progress.poll();
       ++round) {
    progress.fallback(round + 1, std::size_t(s.alive_tets()), s.front.size());
    result.star_fills += stages::fill_star_shaped_cavities(s);
    if (s.front.size() == 0) break;
    run_steiner_fills(s, o, round, progress, result);
    if (s.front.size() == 0) break;
    // Round r removes r + 1 layers, so that a cavity that Stage 2 refills
    // the same way grows until it can be filled otherwise.
    int removed = 0;
    for (int layer = 0; layer <= round; ++layer) removed += stages::retreat_from_front(s);
    result.retreats += removed;
    if (removed == 0) break;
    stages::run_stage(s, s.params.stage2, progress);
  }
}

QualitySummary summarize(const TetMesh& mesh) {
  const quality::ShapeReport q = quality::measure_shapes(mesh);
  QualitySummary s;
  s.tets = int(q.tets);
  s.eta_mean = q.eta.mean;
  s.eta_min = q.eta.min;
  s.eta_frac_above_half = q.eta.frac_above_half;
  s.dihedral_min = q.dihedral.min;
  s.dihedral_max = q.dihedral.max;
  s.dihedrals_below_10 = int(q.dihedrals_below_10_deg);
  s.tets_with_dihedral_below_10 = int(q.tets_with_dihedral_below_10_deg);
  return s;
}

void run_optimization(const Options& o, const SurfaceMesh& surface, stages::Progress& progress,
                      MeshResult& result) {
  const Clock::time_point t = Clock::now();
  OptimizationReport& report = result.optimization;
  report.ran = true;
  report.before = summarize(result.mesh);
  optimize::OptimizeCounts counts;
  int sweep = 0;
  const std::size_t generated = result.mesh.tets.size();
  // optimize_mesh asks before each sweep: the line shows the sweep it begins.
  const auto before_sweep = [&] {
    progress.optimizing(++sweep, o.optimize_passes, generated);
    return progress.poll();
  };
  result.mesh = optimize::optimize_mesh(result.mesh, int(surface.points.size()),
                                        o.optimize_passes, o.optimize_min_gain, before_sweep,
                                        counts, stages::resolved_threads(o.threads));
  report.passes = counts.passes;
  report.vertices_moved = counts.vertices_moved;
  report.edges_removed = counts.edges_removed;
  report.faces_flipped = counts.faces_flipped;
  report.edges_collapsed = counts.edges_collapsed;
  report.edges_split = counts.edges_split;
  report.sweeps_undone = counts.sweeps_undone;
  report.after = summarize(result.mesh);
  result.seconds.optimize = seconds_since(t);
}

// The front's components as FrontRegions, the largest first (at most
// kReportedFrontRegions of them), into `result`.
constexpr std::size_t kReportedFrontRegions = 5;

void record_front_left(const stages::BuildState& s, MeshResult& result) {
  const std::vector<std::vector<int>> components = stages::front_components(s.front);
  result.front_components_left = int(components.size());
  std::vector<FrontRegion> regions;
  std::vector<int> first_face;  // each component's lowest face id (they are sorted)
  for (const std::vector<int>& faces : components) {
    CGAL::Bbox_3 box;
    for (int f : faces)
      for (int v : s.front.face(f).v) box += s.points[v].bbox();
    regions.push_back({int(faces.size()), {box.xmin(), box.ymin(), box.zmin()},
                       {box.xmax(), box.ymax(), box.zmax()}});
    first_face.push_back(faces.front());
  }
  std::vector<int> order(regions.size());
  for (int i = 0; i < int(order.size()); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return regions[a].faces != regions[b].faces ? regions[a].faces > regions[b].faces
                                                : first_face[a] < first_face[b];
  });
  for (std::size_t i = 0; i < order.size() && i < kReportedFrontRegions; ++i)
    result.front_regions.push_back(regions[order[i]]);
}

// Stage 1, Stage 2 and the fallbacks, restarted by size perturbation while
// the front is not empty; the size field of the last try.
size::SizeField generate(const SurfaceMesh& surface, const Options& options,
                         stages::Progress& progress, MeshResult& result) {
  const size::SizeField base_field = make_size_field(surface, options);
  std::unique_ptr<stages::BuildState> state;
  for (int k = 0; k <= options.max_restarts; ++k) {
    result.restarts = k;
    progress.set_restart(k);
    const size::SizeField field = base_field.scaled(scale_of_try(options, k));
    result.size_used = field.cap();  // h_E when uniform
    state = std::make_unique<stages::BuildState>(
        surface, stages::derive_parameters(options, result.size_used), field);
    Clock::time_point t = Clock::now();
    stages::run_stage(*state, state->params.stage1, progress);
    result.seconds.stage1 += seconds_since(t);
    if (progress.stopped()) break;
    t = Clock::now();
    stages::run_stage(*state, state->params.stage2, progress);
    const Clock::time_point fallbacks = Clock::now();
    run_fallbacks(*state, options, progress, result);
    result.seconds.fallbacks += seconds_since(fallbacks);
    result.seconds.stage2 += seconds_since(t);
    if (state->front.size() == 0 || progress.stopped()) break;
  }
  result.converged = state->front.size() == 0;
  result.front_faces_left = int(state->front.size());
  if (!result.converged) record_front_left(*state, result);
  result.stage1_tets = state->stage1_tets;  // alive tets only
  result.stage2_tets = state->stage2_tets;
  result.mesh = to_tet_mesh(*state, surface);
  return state->field;  // the front and its indexes are freed before the optimiser's copy
}

// Whether the run's time limit has passed, by `seconds`; empty without one.
std::function<bool()> time_limit_check(const Options& options,
                                       const std::function<double()>& seconds) {
  if (!(options.time_limit > 0)) return {};
  const double deadline = seconds() + options.time_limit;
  return [&seconds, deadline] { return seconds() > deadline; };
}

// Generation and optimisation (the certificate is left to the caller).
MeshResult build_mesh(const SurfaceMesh& surface, const Options& options,
                      const std::function<double()>& seconds) {
  MeshResult result;
  stages::Progress progress(options.progress, options.should_stop,
                            time_limit_check(options, seconds));
  const size::SizeField field = generate(surface, options, progress, result);
  result.status = result.converged ? Status::ok : Status::not_converged;
  if (result.converged && options.optimize && options.optimize_passes > 0 &&
      !progress.cancelled()) {
    // Out of time already: no sweep; else the sweeps stop at the limit.
    if (!progress.out_of_time()) run_optimization(options, surface, progress, result);
    result.optimization.cut_by_time_limit = progress.out_of_time();
  }
  result.time_limit_reached = progress.out_of_time();
  if (progress.cancelled()) result.status = Status::cancelled;
  result.size_field = measure_size_field(result.mesh, field, int(surface.points.size()));
  result.size_field.graded = !field.is_uniform();
  if (result.size_field.graded) result.size_field.gradation = options.gradation;
  return result;
}

// The exact certificate, on the mesh as it is returned.
void certify_result(const SurfaceMesh& surface, MeshResult& result) {
  const Clock::time_point t = Clock::now();
  const certify::Certificate c = certify::certify_mesh(result.mesh, surface.triangles);
  result.seconds.certify = seconds_since(t);
  result.certified = c.ok;
  result.certificate_failures = c.failures;
  if (!c.ok) result.status = Status::certificate_failed;
}

// That the listed faces between regions still are (their vertices are
// fixed, so a face kept is the same triangle).
void certify_listed_interfaces(const std::vector<Triangle>& listed,
                               const std::vector<char>& interface, MeshResult& result) {
  const std::vector<char> still = optimize::listed_interfaces(result.mesh);
  long long lost = 0;
  for (std::size_t i = 0; i < listed.size(); ++i) lost += interface[i] && !still[i];
  if (lost == 0) return;
  result.certified = false;
  result.certificate_failures.push_back(std::to_string(lost) +
                                        " listed faces between regions are no longer such faces");
  result.status = Status::certificate_failed;
}

}  // namespace

namespace stages {

MeshResult mesh_surface_with_clock(const SurfaceMesh& surface, const Options& options,
                                   const std::function<double()>& seconds) {
  const Clock::time_point start = Clock::now();
  const int k = numerics::normalising_exponent(surface.points);
  MeshResult result;
  if (k == 0) {
    result = build_mesh(surface, options, seconds);
  } else {
    Options scaled = options;
    scaled.size = std::ldexp(options.size, k);
    result = build_mesh(scaled_surface(surface, k), scaled, seconds);
    scale_back(result, surface, k);
  }
  // The boundary is the input's triangles, in its order: so are its markers.
  result.mesh.boundary_markers = surface.triangle_markers;
  // A partial mesh's pieces are no solids.
  if (result.converged && has_several_shells(surface))
    result.mesh.tet_regions = elements::solid_regions(result.mesh);
  bool seeds_placed = true;
  if (result.converged && !surface.region_seeds.empty()) {
    std::vector<int> labels =
        elements::seeded_regions(result.mesh, result.mesh.tet_regions, surface.region_seeds);
    seeds_placed = !labels.empty();
    if (seeds_placed) result.mesh.tet_regions = std::move(labels);
  }
  // On the returned coordinates: a Steiner point scaled back to a
  // subnormal one would have rounded.
  if (options.element_order == 2) result.mesh = make_second_order(result.mesh);
  if (result.converged && options.certify && result.status != Status::cancelled)
    certify_result(surface, result);
  if (!seeds_placed) {  // the validation put each seed strictly inside the volume
    result.certified = false;
    result.certificate_failures.push_back("a region point lies in no tet");
    result.status = Status::certificate_failed;
  }
  result.seconds.total = seconds_since(start);
  return result;
}

}  // namespace stages

MeshResult mesh_surface(const SurfaceMesh& surface, const Options& options) {
  const Clock::time_point start = Clock::now();
  return stages::mesh_surface_with_clock(surface, options, [start] { return seconds_since(start); });
}

MeshResult optimize_tet_mesh(const TetMesh& mesh, const Options& options) {
  if (is_second_order(mesh))
    throw std::invalid_argument("optimize_tet_mesh: the mesh is second-order; give its linear mesh");
  const Clock::time_point start = Clock::now();
  const std::function<double()> seconds = [start] { return seconds_since(start); };
  optimize::BoundaryFirst given = optimize::boundary_vertices_first(mesh);
  // The listed triangles, of which the faces between regions are kept by
  // the optimiser's rules for them, and listed again in the result.
  const std::vector<Triangle> listed = given.mesh.boundary;
  const std::vector<char> interface = optimize::listed_interfaces(given.mesh);
  // The boundary as the surface the result must keep: its points come first
  // (with those of the faces between regions, fixed too).
  SurfaceMesh boundary;
  boundary.points.assign(given.mesh.points.begin(),
                         given.mesh.points.begin() + given.boundary_vertices);
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (!interface[i]) boundary.triangles.push_back(listed[i]);
  given.mesh.boundary = boundary.triangles;
  // Far from unit size, on a copy scaled by 2^k (exact), as mesh_surface.
  const int k = numerics::normalising_exponent(given.mesh.points);
  MeshResult result;
  result.mesh = std::move(given.mesh);
  numerics::scale_points(result.mesh.points, k);
  result.converged = true;
  stages::Progress progress(options.progress, options.should_stop,
                            time_limit_check(options, seconds));
  if (options.optimize && options.optimize_passes > 0 && !progress.out_of_time())
    run_optimization(options, stages::scaled_surface(boundary, k), progress, result);
  result.optimization.cut_by_time_limit = progress.out_of_time();
  result.time_limit_reached = progress.out_of_time();
  result.status = progress.cancelled() ? Status::cancelled : Status::ok;
  if (k != 0) stages::scale_back(result, boundary, k);
  result.mesh.boundary = listed;  // fixed vertices keep their indices
  result.mesh.boundary_markers = mesh.boundary_markers;
  if (options.element_order == 2) result.mesh = make_second_order(result.mesh);
  if (options.certify && result.status != Status::cancelled) {
    certify_result(boundary, result);
    certify_listed_interfaces(listed, interface, result);
  }
  result.seconds.total = seconds();
  return result;
}

}  // namespace tetfront
