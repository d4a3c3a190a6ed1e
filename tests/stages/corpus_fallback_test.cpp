// The convergence fallbacks on the corpus inputs that needed them: the
// Chazelle polyhedron of nasty/, the reoriented casting of dirty/ and the
// ten thin plates of abc_00000001 mesh with the default options and are
// certified (after the optimisation pass, which once opened a hole in the
// plates' flat tets).
#include <catch2/catch.hpp>

#include <string>

#include "test_paths.h"
#include "tetfront/tetfront.h"

namespace {

void check_converges(const std::string& relative, bool orient) {
  const std::string data = tetfront_test::shared_data_dir();
  if (data.empty()) {
    WARN("../shared/data absent: skipped");
    SUCCEED();
    return;
  }
  INFO(relative);
  const tetfront::SurfaceMesh surface = tetfront::read_surface(data + "/" + relative, orient);
  const tetfront::MeshResult r = tetfront::mesh_surface(surface);
  INFO("front faces left " << r.front_faces_left << ", restarts " << r.restarts);
  REQUIRE(r.converged);
  CHECK(r.certified);
  CHECK(r.steiner_fills > 0);
}

}  // namespace

TEST_CASE("corpus fallback: nasty/10_chazelle", "[stages][corpus]") {
  check_converges("nasty/10_chazelle.off", false);
}

TEST_CASE("corpus fallback: dirty/casting_inward with --orient", "[stages][corpus]") {
  check_converges("dirty/casting_inward.off", true);
}

TEST_CASE("corpus fallback: surfaces/abc_00000001_10_parts (thin plates)", "[stages][corpus]") {
  // Before the Steiner fill refused points too near a face and stopped on
  // a front that no longer shrank, it ran for tens of minutes here.
  check_converges("surfaces/abc_00000001_10_parts.off", false);
}
