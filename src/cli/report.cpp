#include "cli/report.h"

#include <cstdio>
#include <string>

namespace tetfront::cli {
namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::not_converged: return "not_converged";
    case Status::certificate_failed: return "certificate_failed";
    default: return "error";
  }
}

}  // namespace

std::string format_mesh_report(const std::string& input, const SurfaceMesh& surface,
                               const MeshResult& r, const quality::QualityReport& q) {
  const double tets = double(r.mesh.tets.size());
  std::string out = "input: " + input + " (" + std::to_string(surface.points.size()) +
                    " vertices, " + std::to_string(surface.triangles.size()) + " triangles)\n";
  out += format("h_E: %.6g (restarts: %.0f)\n", r.size_used, r.restarts);
  out += format("stage 1: %.0f tets (%.1f%%) in %.3f s\n", r.stage1_tets,
                tets > 0 ? 100.0 * r.stage1_tets / tets : 0.0, r.seconds.stage1);
  out += format("stage 2: %.0f tets (%.1f%%) in %.3f s\n", r.stage2_tets,
                tets > 0 ? 100.0 * r.stage2_tets / tets : 0.0, r.seconds.stage2);
  out += format("fallbacks: %.0f star fills, %.0f tets retreated\n", r.star_fills, r.retreats);
  out += format("total: %.3f s, %.0f tets/s\n", r.seconds.total,
                r.seconds.total > 0 ? tets / r.seconds.total : 0.0);
  out += quality::format_table(q);
  if (!r.converged)
    out += "NOT CONVERGED: " + std::to_string(r.front_faces_left) + " front faces left\n";
  else if (r.certificate_failures.empty() && r.certified)
    out += format("certified (%.3f s)\n", r.seconds.certify);
  else if (!r.certified && r.certificate_failures.empty())
    out += "not certified (--no-certify)\n";
  for (const std::string& failure : r.certificate_failures)
    out += "CERTIFICATE FAILED: " + failure + "\n";
  return out;
}

std::string mesh_report_json(const MeshResult& r, const quality::QualityReport& q) {
  io::JsonObject seconds;
  seconds.add("stage1", r.seconds.stage1)
      .add("stage2", r.seconds.stage2)
      .add("certify", r.seconds.certify)
      .add("total", r.seconds.total);
  io::JsonArray failures;
  for (const std::string& f : r.certificate_failures) failures.push(f);
  io::JsonObject json;
  json.add("converged", r.converged)
      .add("certified", r.certified)
      .add("status", status_name(r.status))
      .add("partial", !r.converged)
      .add("stage1_tets", r.stage1_tets)
      .add("stage2_tets", r.stage2_tets)
      .add("restarts", r.restarts)
      .add("size", r.size_used)
      .add("star_fills", r.star_fills)
      .add("retreats", r.retreats)
      .add("front_faces_left", r.front_faces_left)
      .add("certificate_failures", failures)
      .add("seconds", seconds);
  return json.merge(quality::to_json_object(q)).str();
}

}  // namespace tetfront::cli
