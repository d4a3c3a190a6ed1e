// The Steiner fill fallback on a small Chazelle polyhedron, whose slab
// between the crossing grooves no tet on existing nodes can enter.
#include <catch2/catch.hpp>

#include "certify/certificate.h"
#include "chazelle_polyhedron.h"
#include "stages/build_state.h"
#include "stages/star_fill.h"
#include "stages/steiner_fill.h"
#include "tetfront/tetfront.h"

using tetfront::SurfaceMesh;
using tetfront::TetMesh;
namespace stages = tetfront::stages;

namespace {

TetMesh alive_tets(const stages::BuildState& s, const SurfaceMesh& surface) {
  TetMesh mesh;
  for (const tetfront::Point& p : s.points) mesh.points.push_back({p.x(), p.y(), p.z()});
  mesh.boundary = surface.triangles;
  for (std::size_t t = 0; t < s.tets.size(); ++t)
    if (s.tet_alive[t]) mesh.tets.push_back(s.tets[t]), mesh.tet_stage.push_back(2);
  return mesh;
}

}  // namespace

TEST_CASE("steiner fill: the test polyhedron is a valid surface", "[stages][steiner_fill]") {
  const SurfaceMesh s = tetfront_test::chazelle_polyhedron(3, 0.04, 0.4);
  CHECK_NOTHROW(tetfront::validate_surface(s, "chazelle(3)"));
}

TEST_CASE("steiner fill: fallbacks alone fill a small Chazelle polyhedron",
          "[stages][steiner_fill]") {
  const SurfaceMesh surface = tetfront_test::chazelle_polyhedron(3, 0.04, 0.4);
  const double h = 0.5;
  stages::BuildState s(surface, stages::derive_parameters(tetfront::Options(), h),
                       tetfront::size::SizeField::uniform(h));
  // The whole box is one front component and is not star-shaped.
  CHECK(stages::fill_star_shaped_cavities(s) == 0);
  int points = 0;
  for (int i = 0; i < 200 && s.front.size() > 0; ++i) {
    const int used = stages::fill_from_steiner_points(s, 1000);
    if (used == 0) break;
    points += used;
    stages::fill_star_shaped_cavities(s);
  }
  INFO("Steiner points " << points << ", front faces left " << s.front.size());
  REQUIRE(s.front.size() == 0);
  CHECK(points > 0);
  const tetfront::certify::Certificate c =
      tetfront::certify::certify_mesh(alive_tets(s, surface), surface.triangles);
  for (const std::string& f : c.failures) UNSCOPED_INFO(f);
  CHECK(c.ok);
}

TEST_CASE("steiner fill: the mesher converges on a Chazelle polyhedron with it",
          "[stages][steiner_fill]") {
  // Five grooves each way, as in the corpus's 10_chazelle: without Steiner
  // fills no restart converges.
  const SurfaceMesh surface = tetfront_test::chazelle_polyhedron(5, 0.04, 0.4);
  const tetfront::MeshResult r = tetfront::mesh_surface(surface);
  INFO("front faces left " << r.front_faces_left);
  REQUIRE(r.converged);
  CHECK(r.certified);
  CHECK(r.steiner_fills > 0);
  CHECK(r.mesh.tets == tetfront::mesh_surface(surface).mesh.tets);
  tetfront::Options no_steiner;
  no_steiner.steiner_fills_per_round = 0;
  CHECK_FALSE(tetfront::mesh_surface(surface, no_steiner).converged);
}
