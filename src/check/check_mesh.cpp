// check_tet_mesh: the families of mesh_checks.h in order.
#include <chrono>
#include <stdexcept>

#include "check/mesh_checks.h"

namespace tetfront {

CheckReport check_tet_mesh(const TetMesh& mesh, const SurfaceMesh* surface,
                           const TetCheckOptions& options) {
  if (surface)
    for (const Triangle& t : surface->triangles)
      for (const int v : t)
        if (v < 0 || v >= static_cast<int>(surface->points.size()))
          throw std::invalid_argument("check_tet_mesh: surface triangle index out of range");
  check::DefectLog log;
  check::MeshState state(mesh);
  log.figure("vertices", std::to_string(mesh.points.size()), static_cast<double>(mesh.points.size()));
  log.figure("tets", std::to_string(mesh.tets.size()), static_cast<double>(mesh.tets.size()));
  std::vector<std::pair<std::string, double>> phases;
  const auto timed = [&phases](const char* name, auto run) {
    const auto start = std::chrono::steady_clock::now();
    run();
    phases.emplace_back(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  timed("vertices", [&] { check::check_vertices(state, log); });
  timed("edge nodes", [&] { check::check_edge_nodes(state, log); });
  timed("orientation", [&] { check::check_orientation(state, log); });
  timed("jacobians", [&] { check::check_curved_jacobians(state, log); });
  std::vector<check::BoundaryFace> boundary;
  timed("faces", [&] { boundary = check::check_faces(state, log); });
  log.figure("boundary_faces", std::to_string(boundary.size()), static_cast<double>(boundary.size()));
  if (options.overlap)
    timed("contacts", [&] { check::check_contacts(state, boundary, options.all_box_pairs, log); });
  if (surface) timed("surface", [&] { check::check_against_surface(state, boundary, *surface, log); });
  CheckReport report = log.finish();
  report.phase_seconds = std::move(phases);
  return report;
}

}  // namespace tetfront
