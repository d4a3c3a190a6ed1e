// The optimisation pass as a whole: its flip sweeps plan tets on two threads
// and carry the plans out in order, which must make the same mesh as
// planning each tet in turn on one.
#include "optimize/optimize_mesh.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "elements/solid_regions.h"
#include "test_paths.h"
#include "tetfront/tetfront.h"

using namespace tetfront;

namespace {

// The points' bits, so that -0.0 and 0.0 differ and NaN equals itself.
bool same_bits(const std::vector<Point3>& a, const std::vector<Point3>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(Point3)) == 0;
}

// A closed cylinder as CAD tessellates it: `segments` points per rim, the
// side in one band of needle triangles, each cap a fan from its centre.
SurfaceMesh fan_cylinder(int segments, double radius, double height) {
  SurfaceMesh s;
  for (double z : {0.0, height})
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * M_PI * i / segments;
      s.points.push_back({radius * std::cos(a), radius * std::sin(a), z});
    }
  const int bottom = int(s.points.size()), top = bottom + 1;
  s.points.push_back({0, 0, 0});
  s.points.push_back({0, 0, height});
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    s.triangles.push_back({i, j, segments + j});
    s.triangles.push_back({i, segments + j, segments + i});
    s.triangles.push_back({bottom, j, i});
    s.triangles.push_back({top, segments + i, segments + j});
  }
  return s;
}

}  // namespace

TEST_CASE("optimize_mesh: never worse than the generated mesh", "[optimize]") {
  // Every tet of a thin pin is poor, so every move serves its worst tet.
  // Collapses and flips that raised it took the pin's few good tets with
  // them: mean η fell from 0.129 to 0.004 before such sweeps were undone
  // (and run again with moves that keep the mean: 0.218).
  const auto [segments, radius, height] = GENERATE(table<int, double, double>(
      {{24, 0.05, 3.0}, {48, 0.5, 2.0}, {96, 0.5, 0.3}, {64, 1.0, 0.5}}));
  CAPTURE(segments, radius, height);
  const MeshResult r = mesh_surface(fan_cylinder(segments, radius, height), Options{});
  REQUIRE(r.converged);
  CHECK(r.certified);
  const QualitySummary& before = r.optimization.before;
  const QualitySummary& after = r.optimization.after;
  CHECK(after.eta_mean >= before.eta_mean);
  CHECK(after.eta_min >= before.eta_min);
  CHECK(after.dihedral_min >= before.dihedral_min);
}

TEST_CASE("optimize_mesh: sweeps undone for the mean are run again keeping it", "[optimize]") {
  // On this plate, thinner than h, the sweeps end below the generated mean
  // η. Run again from the generated mesh with moves that keep the mean,
  // they still remove its slivers (4.1 degrees before; 18.5 after).
  const SurfaceMesh surface = read_surface(tetfront_test::data_path("gmsh_thin_plate.off"));
  const MeshResult r = mesh_surface(surface, Options{});
  REQUIRE(r.converged);
  CHECK(r.certified);
  const OptimizationReport& o = r.optimization;
  CHECK(o.sweeps_undone > 0);
  CHECK(o.after.eta_mean >= o.before.eta_mean);
  CHECK(o.after.eta_min >= o.before.eta_min);
  CHECK(o.after.dihedral_min > o.before.dihedral_min + 10);
  CHECK(o.after.tets_with_dihedral_below_10 == 0);
}

TEST_CASE("optimize_mesh: two threads make the one-thread mesh, bit for bit", "[optimize]") {
  const SurfaceMesh surface = read_surface(tetfront_test::data_path("cube_h12.off"));
  Options generate_only;
  generate_only.optimize = false;
  const MeshResult generated = mesh_surface(surface, generate_only);
  REQUIRE(generated.converged);
  const int fixed = int(surface.points.size());
  const auto never = [] { return false; };
  optimize::OptimizeCounts one, two;
  const TetMesh a = optimize::optimize_mesh(generated.mesh, fixed, 10, 1e-3, never, one, 1);
  const TetMesh b = optimize::optimize_mesh(generated.mesh, fixed, 10, 1e-3, never, two, 2);
  // Every kind of move the plans make was made, so both paths ran.
  CHECK(one.edges_removed > 0);
  CHECK(one.edges_collapsed > 0);
  CHECK(one.edges_split > 0);
  CHECK(two.passes == one.passes);
  CHECK(two.vertices_moved == one.vertices_moved);
  CHECK(two.edges_removed == one.edges_removed);
  CHECK(two.faces_flipped == one.faces_flipped);
  CHECK(two.edges_collapsed == one.edges_collapsed);
  CHECK(two.edges_split == one.edges_split);
  CHECK(b.tets == a.tets);
  CHECK(same_bits(b.points, a.points));
  // The surface is kept: its points first, bit-exact.
  REQUIRE(a.points.size() >= surface.points.size());
  CHECK(same_bits(std::vector<Point3>(a.points.begin(), a.points.begin() + fixed),
                  surface.points));
}

namespace {

// The faces between differently labelled tets, as sorted corner coordinates
// (the optimiser renumbers vertices).
std::vector<std::array<Point3, 3>> interface_faces(const TetMesh& m) {
  std::map<std::array<int, 3>, int> label_of;  // face -> the label of its first tet
  std::vector<std::array<Point3, 3>> out;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f{};
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != skip) f[j++] = m.tets[t][i];
      std::sort(f.begin(), f.end());
      const auto [it, added] = label_of.emplace(f, m.tet_regions[t]);
      if (!added && it->second != m.tet_regions[t]) {
        std::array<Point3, 3> corners{m.points[f[0]], m.points[f[1]], m.points[f[2]]};
        std::sort(corners.begin(), corners.end());
        out.push_back(corners);
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

// The volume of the tets of each label.
std::map<int, double> volume_by_label(const TetMesh& m) {
  std::map<int, double> volume;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const Point3 &a = m.points[m.tets[t][0]], &b = m.points[m.tets[t][1]],
                 &c = m.points[m.tets[t][2]], &d = m.points[m.tets[t][3]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    volume[m.tet_regions[t]] += (u[0] * (v[1] * w[2] - v[2] * w[1]) -
                                 u[1] * (v[0] * w[2] - v[2] * w[0]) +
                                 u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
  }
  return volume;
}

// A generated (unoptimised) mesh of the box [0, 2] x [0, 1]^2, its tets
// labelled 4 left of x = 1 (by centroid) and 8 right of it: a jagged
// internal interface, as between two materials.
TetMesh labelled_box() {
  SurfaceMesh box = read_surface(tetfront_test::data_path("cube_h5.off"));
  for (Point3& p : box.points) p[0] *= 2;
  Options generate;
  generate.optimize = false;
  TetMesh mesh = mesh_surface(box, generate).mesh;
  for (const Tet& t : mesh.tets) {
    double x = 0;
    for (int v : t) x += mesh.points[v][0] / 4;
    mesh.tet_regions.push_back(x < 1 ? 4 : 8);
  }
  return mesh;
}

}  // namespace

TEST_CASE("optimize_tet_mesh keeps the faces between regions and each region's tets",
          "[optimize][regions]") {
  const TetMesh mesh = labelled_box();
  const auto interfaces = interface_faces(mesh);
  REQUIRE(interfaces.size() > 20);
  const MeshResult r = optimize_tet_mesh(mesh, Options{});
  REQUIRE(r.certified);
  REQUIRE(r.optimization.vertices_moved + r.optimization.edges_removed > 0);
  REQUIRE(r.mesh.tet_regions.size() == r.mesh.tets.size());
  CHECK(interface_faces(r.mesh) == interfaces);  // the same faces, their corners unmoved
  const auto before = volume_by_label(mesh), after = volume_by_label(r.mesh);
  REQUIRE(after.size() == 2);
  for (const auto& [label, volume] : before) CHECK(after.at(label) == Approx(volume).epsilon(1e-12));
  CHECK(r.optimization.after.eta_mean > r.optimization.before.eta_mean);
}

TEST_CASE("optimize_tet_mesh lists the given faces between regions again, in order, with markers",
          "[optimize][regions]") {
  // As Gmsh saves a mesh of two volumes: the interface among the triangles.
  TetMesh mesh = labelled_box();
  mesh.boundary_markers.assign(mesh.boundary.size(), 1);
  const std::vector<Triangle> interface = elements::region_interfaces(mesh);
  REQUIRE(interface.size() > 20);
  const std::size_t outer = mesh.boundary.size();
  for (std::size_t i = 0; i < interface.size(); ++i) {
    // Interleaved, to see the order kept.
    mesh.boundary.insert(mesh.boundary.begin() + std::ptrdiff_t(2 * i), interface[i]);
    mesh.boundary_markers.insert(mesh.boundary_markers.begin() + std::ptrdiff_t(2 * i), 9);
  }
  const MeshResult r = optimize_tet_mesh(mesh, Options{});
  REQUIRE(r.certified);
  REQUIRE(r.optimization.vertices_moved > 0);
  CHECK(r.mesh.boundary_markers == mesh.boundary_markers);
  REQUIRE(r.mesh.boundary.size() == outer + interface.size());
  for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
    for (int k = 0; k < 3; ++k)
      CHECK(r.mesh.points[r.mesh.boundary[i][k]] == mesh.points[mesh.boundary[i][k]]);
  CHECK(interface_faces(r.mesh) == interface_faces(mesh));
}
