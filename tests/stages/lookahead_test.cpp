// The lookahead: faces searched ahead on two threads get the answer they
// get when searched as they pop, so the mesh depends on no thread count.
#include <catch2/catch.hpp>

#include "front/face_heap.h"
#include "front/retry_filter.h"
#include "stages/build_state.h"
#include "stages/lookahead.h"
#include "stages/mesh_result_checks.h"
#include "stages/place_tet.h"
#include "test_paths.h"
#include "tetfront/tetfront.h"

namespace stages = tetfront::stages;
using tetfront::SurfaceMesh;

namespace {

bool same_bits(const tetfront::Point& a, const tetfront::Point& b) {
  return tetfront_test::same_bits({a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()});
}

}  // namespace

TEST_CASE("lookahead: every face gets the search made when it pops",
          "[stages][lookahead]") {
  const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path("cube_h12.off"));
  const double h = 1.0 / 12;
  stages::BuildState s(surface, stages::derive_parameters(tetfront::Options(), h),
                       tetfront::size::SizeField::uniform(h));
  const stages::LoopCriteria& k = s.params.stage1[0];
  tetfront::front::RetryFilter retry;  // no verdicts: every candidate is tested
  stages::Lookahead ahead(2, false);  // no pause: the counts below depend on no timing
  stages::PlacementWorkspace ws;
  int built = 0, rejected = 0, compared = 0;
  // Two passes of Stage 1's first level, as run_pass makes them (without the
  // retry filter's sleep: a rejected face is dropped).
  tetfront::front::FaceHeap active;
  for (int f : s.front.alive_faces()) active.push(s.front.face(f).area, f);
  for (int pass = 0; pass < 2; ++pass) {
    tetfront::front::FaceHeap next;
    while (!active.empty()) {
      const int face = active.pop();
      if (!s.front.alive(face)) continue;
      stages::Choice from_ahead, now;
      stages::Rejection why_ahead, why_now;
      const bool found = ahead.choose(s, face, active, k, retry, from_ahead, why_ahead);
      REQUIRE(stages::choose_tet(s, face, k, retry.verdicts(face), ws, now, why_now) == found);
      ++compared;
      if (!found) {
        CHECK(why_ahead.tried == why_now.tried);
        CHECK(why_ahead.verdicts.size() == why_now.verdicts.size());
        ++rejected;
        continue;
      }
      REQUIRE(from_ahead.apex == now.apex);
      if (now.apex < 0) REQUIRE(same_bits(from_ahead.new_point, now.new_point));
      ahead.built(stages::chosen_tet_box(s, face, now));
      for (int f : stages::build_chosen_tet(s, face, k, now))
        if (f >= 0) next.push(s.front.face(f).area, f);
      ++built;
    }
    active = std::move(next);
  }
  const stages::Lookahead::Counts& c = ahead.counts();
  INFO("faces " << compared << ", tets " << built << ", rejected " << rejected << ", batches "
                << c.batches << ", searched ahead " << c.searched_ahead << ", stood "
                << c.stood << ", searched again " << c.searched_again);
  CHECK(built > 1000);
  CHECK(rejected > 0);
  // Both ways of answering were taken: searches that stood and stale ones.
  CHECK(c.stood > compared / 2);
  CHECK(c.searched_again > 0);
  CHECK(c.searched_ahead >= c.stood + c.searched_again);
}

TEST_CASE("lookahead: one thread or two give the same mesh, bit for bit",
          "[stages][lookahead]") {
  // The cube at h = 1/16: over 4,000 free vertices, so the smoothing's
  // halves run on two threads too; and the torus.
  for (const char* name : {"cube_h12.off", "torus.off"}) {
    const SurfaceMesh surface = tetfront::read_surface(tetfront_test::data_path(name));
    tetfront::Options one, two;
    one.threads = 1;
    two.threads = 2;
    if (std::string(name) == "cube_h12.off") one.size = two.size = 1.0 / 16;
    const tetfront::MeshResult a = tetfront::mesh_surface(surface, one);
    const tetfront::MeshResult b = tetfront::mesh_surface(surface, two);
    INFO(name << ": " << a.mesh.tets.size() << " and " << b.mesh.tets.size() << " tets");
    REQUIRE(a.converged);
    REQUIRE(a.certified);
    CHECK(b.certified);
    CHECK(tetfront_test::identical(a.mesh, b.mesh));
    CHECK(a.stage1_tets == b.stage1_tets);
    CHECK(a.optimization.vertices_moved == b.optimization.vertices_moved);
  }
}
