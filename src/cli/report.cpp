#include "cli/report.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "io/json_writer.h"

namespace tetfront::cli {
namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

io::JsonArray point_json(const Point3& p) {
  io::JsonArray a;
  for (double x : p) a.push(x);
  return a;
}

io::JsonArray front_regions_json(const std::vector<FrontRegion>& regions) {
  io::JsonArray out;
  for (const FrontRegion& region : regions)
    out.push(io::JsonObject()
                 .add("faces", region.faces)
                 .add("min", point_json(region.min))
                 .add("max", point_json(region.max)));
  return out;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::not_converged: return "not_converged";
    case Status::certificate_failed: return "certificate_failed";
    case Status::cancelled: return "cancelled";
    default: return "error";
  }
}

std::string format_summary(const char* name, const QualitySummary& s) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "  %-7s %8d tets  η mean %.4f min %.4f  η>0.5 %.2f%%  dihedral %.2f..%.2f°  "
                "%d below 10°\n",
                name, s.tets, s.eta_mean, s.eta_min,
                100.0 * quality::printable_fraction(s.eta_frac_above_half, 1e-4), s.dihedral_min,
                s.dihedral_max, s.dihedrals_below_10);
  return buffer;
}

std::string format_optimization(const OptimizationReport& o, double seconds) {
  if (!o.ran && o.cut_by_time_limit) return "optimisation: skipped, the time limit had passed\n";
  if (!o.ran) return "optimisation: off\n";
  std::string cut = o.cut_by_time_limit ? "optimisation: stopped at the time limit\n" : "";
  if (o.sweeps_undone > 0)
    cut += "optimisation: " + std::to_string(o.sweeps_undone) +
           (o.sweeps_undone == 1 ? " sweep" : " sweeps") +
           " undone, as the mean η ended below the generated mesh's; then moves for the worst "
           "tet kept the mean\n";
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "optimisation: %d sweeps in %.3f s: %d vertex moves, %d edge removals, %d 2-3 "
                "flips, %d edge collapses, %d edge splits\n",
                o.passes, seconds, o.vertices_moved, o.edges_removed, o.faces_flipped,
                o.edges_collapsed, o.edges_split);
  return buffer + cut + format_summary("before", o.before) + format_summary("after", o.after);
}

io::JsonObject summary_json(const QualitySummary& s) {
  io::JsonObject json;
  json.add("tets", s.tets)
      .add("eta_mean", s.eta_mean)
      .add("eta_min", s.eta_min)
      .add("eta_frac_above_half", s.eta_frac_above_half)
      .add("dihedral_min", s.dihedral_min)
      .add("dihedral_max", s.dihedral_max)
      .add("dihedrals_below_10_deg", s.dihedrals_below_10)
      .add("tets_with_dihedral_below_10_deg", s.tets_with_dihedral_below_10);
  return json;
}

io::JsonObject size_field_json(const SizeFieldReport& f) {
  io::JsonObject json;
  json.add("mode", f.graded ? "graded" : "uniform")
      .add("gradation", f.gradation)
      .add("h_min", f.h_min)
      .add("h_max", f.h_max)
      .add("ratio_mean", f.ratio_mean)
      .add("ratio_std", f.ratio_std)
      .add("ratio_frac_within_0.7_1.4", f.ratio_frac_within);
  return json;
}

io::JsonObject optimization_json(const OptimizationReport& o) {
  io::JsonObject json;
  json.add("ran", o.ran)
      .add("passes", o.passes)
      .add("vertices_moved", o.vertices_moved)
      .add("edges_removed", o.edges_removed)
      .add("faces_flipped", o.faces_flipped)
      .add("edges_collapsed", o.edges_collapsed)
      .add("edges_split", o.edges_split)
      .add("cut_by_time_limit", o.cut_by_time_limit)
      .add("sweeps_undone", o.sweeps_undone);
  if (o.ran) json.add("before", summary_json(o.before)).add("after", summary_json(o.after));
  return json;
}

}  // namespace

std::string describe_front_left(const MeshResult& r) {
  if (r.front_regions.empty()) return "";
  const FrontRegion& largest = r.front_regions.front();
  char box[224];
  std::snprintf(box, sizeof box, "%d faces, in x [%.6g, %.6g] y [%.6g, %.6g] z [%.6g, %.6g]",
                largest.faces, largest.min[0], largest.max[0], largest.min[1], largest.max[1],
                largest.min[2], largest.max[2]);
  if (r.front_components_left == 1) return std::string("1 component, ") + box;
  return std::to_string(r.front_components_left) + " components; the largest, " + box;
}

namespace {

// ", N boundary markers (a, b, ...)" for a surface with markers: the
// distinct values, the first few.
std::string marker_summary(std::vector<int> markers) {
  if (markers.empty()) return "";
  std::sort(markers.begin(), markers.end());
  markers.erase(std::unique(markers.begin(), markers.end()), markers.end());
  constexpr std::size_t kListed = 8;
  std::string out = ", " + std::to_string(markers.size()) + " boundary marker" +
                    (markers.size() == 1 ? "" : "s") + " (";
  for (std::size_t i = 0; i < markers.size() && i < kListed; ++i)
    out += (i ? ", " : "") + std::to_string(markers[i]);
  return out + (markers.size() > kListed ? ", ...)" : ")");
}

io::JsonArray certificate_failures_json(const MeshResult& r) {
  io::JsonArray failures;
  for (const std::string& f : r.certificate_failures) failures.push(f);
  return failures;
}

// The certificate's lines of a report (empty when it was not asked for).
std::string format_certificate(const MeshResult& r) {
  std::string out;
  if (r.certificate_failures.empty() && r.certified)
    out += format("certified (%.3f s)\n", r.seconds.certify);
  else if (!r.certified && r.certificate_failures.empty())
    out += "not certified (--no-certify)\n";
  for (const std::string& failure : r.certificate_failures)
    out += "CERTIFICATE FAILED: " + failure + "\n";
  return out;
}

}  // namespace

std::string format_mesh_report(const std::string& input, const SurfaceMesh& surface,
                               const MeshResult& r, const quality::QualityReport& q) {
  const double generated = double(r.stage1_tets + r.stage2_tets);
  const double tets = double(r.mesh.tets.size());
  std::string out = "input: " + input + " (" + std::to_string(surface.points.size()) +
                    " vertices, " + std::to_string(surface.triangles.size()) + " triangles" +
                    marker_summary(surface.triangle_markers) + ")\n";
  const SizeFieldReport& f = r.size_field;
  if (f.graded)
    out += format("size: graded (gradation %.3g), h %.4g..%.4g", f.gradation, f.h_min,
                  f.h_max) + format(" (restarts: %.0f)\n", r.restarts);
  else
    out += format("h_E: %.6g (restarts: %.0f)\n", r.size_used, r.restarts);
  out += format("edge length / target: mean %.3f std %.3f, %.1f%% in [0.7, 1.4]\n",
                f.ratio_mean, f.ratio_std, 100.0 * f.ratio_frac_within);
  out += format("stage 1: %.0f tets (%.1f%%) in %.3f s\n", r.stage1_tets,
                generated > 0 ? 100.0 * r.stage1_tets / generated : 0.0, r.seconds.stage1);
  out += format("stage 2: %.0f tets (%.1f%%) in %.3f s\n", r.stage2_tets,
                generated > 0 ? 100.0 * r.stage2_tets / generated : 0.0, r.seconds.stage2);
  out += format("fallbacks: %.0f star fills, %.0f Steiner fills, %.0f tets retreated",
                r.star_fills, r.steiner_fills, r.retreats) +
         format(" (%.3f s)\n", r.seconds.fallbacks);
  if (r.converged) out += format_optimization(r.optimization, r.seconds.optimize);
  out += format("total: %.3f s, %.0f tets/s\n", r.seconds.total,
                r.seconds.total > 0 ? tets / r.seconds.total : 0.0);
  out += quality::format_table(q);
  if (!r.converged)
    out += "NOT CONVERGED: " + std::to_string(r.front_faces_left) + " front faces left" +
           (r.time_limit_reached ? " at the time limit" : "") + ", in " +
           describe_front_left(r) + "\n";
  else
    out += format_certificate(r);
  return out;
}

std::string mesh_report_json(const MeshResult& r, const quality::QualityReport& q) {
  io::JsonObject seconds;
  seconds.add("stage1", r.seconds.stage1)
      .add("stage2", r.seconds.stage2)
      .add("fallbacks", r.seconds.fallbacks)
      .add("optimize", r.seconds.optimize)
      .add("certify", r.seconds.certify)
      .add("total", r.seconds.total);
  io::JsonObject json;
  json.add("converged", r.converged)
      .add("certified", r.certified)
      .add("status", status_name(r.status))
      .add("partial", !r.converged)
      .add("time_limit_reached", r.time_limit_reached)
      .add("stage1_tets", r.stage1_tets)
      .add("stage2_tets", r.stage2_tets)
      .add("generated_tets", r.stage1_tets + r.stage2_tets)
      .add("restarts", r.restarts)
      .add("size", r.size_used)
      .add("size_field", size_field_json(r.size_field))
      .add("star_fills", r.star_fills)
      .add("retreats", r.retreats)
      .add("steiner_fills", r.steiner_fills)
      .add("front_faces_left", r.front_faces_left)
      .add("front_components_left", r.front_components_left)
      .add("front_regions", front_regions_json(r.front_regions))
      .add("certificate_failures", certificate_failures_json(r))
      .add("seconds", seconds);
  return json.merge(quality::to_json_object(q))
      .add("optimization", optimization_json(r.optimization))
      .str();
}

std::string format_optimize_report(const std::string& input, const TetMesh& given,
                                   const MeshResult& r, const quality::QualityReport& q) {
  std::string out = "input: " + input + " (" + std::to_string(given.points.size()) +
                    " vertices, " + std::to_string(given.tets.size()) + " tets, " +
                    std::to_string(given.boundary.size()) + " boundary triangles" +
                    marker_summary(given.boundary_markers) + ")\n";
  if (r.optimization.ran) out += format_optimization(r.optimization, r.seconds.optimize);
  else if (r.optimization.cut_by_time_limit) out += "optimisation: none, past the time limit\n";
  else out += "optimisation: none (--optimize-passes 0)\n";
  out += format("total: %.3f s\n", r.seconds.total);
  return out + quality::format_table(q) + format_certificate(r);
}

std::string optimize_report_json(const MeshResult& r, const quality::QualityReport& q) {
  io::JsonObject seconds;
  seconds.add("optimize", r.seconds.optimize)
      .add("certify", r.seconds.certify)
      .add("total", r.seconds.total);
  io::JsonObject json;
  json.add("certified", r.certified)
      .add("status", status_name(r.status))
      .add("time_limit_reached", r.time_limit_reached)
      .add("certificate_failures", certificate_failures_json(r))
      .add("seconds", seconds);
  return json.merge(quality::to_json_object(q))
      .add("optimization", optimization_json(r.optimization))
      .str();
}

}  // namespace tetfront::cli
