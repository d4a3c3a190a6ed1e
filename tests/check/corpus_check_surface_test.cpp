// Acceptance 3: check SURFACE names the defect of every file of
// ../shared/data/bad and dirty (exit 1 with that class, or exit 3 with the
// reader's message for broken files), and passes surfaces/ and nasty/.
#include <catch2/catch.hpp>

#include <map>

#include "test_support.h"

using namespace tetfront_test;

namespace {

// The class (or, for exit 3, the words of the reader's message) by stem.
const std::map<std::string, std::pair<int, std::string>> kExpected = {
    {"binary_garbage", {3, "binary"}},
    {"degenerate_repeated_index", {1, "degenerate triangles"}},
    {"degenerate_zero_area_triangle", {1, "degenerate triangles"}},
    {"duplicated_vertices_soup", {1, "used vertices at the coordinates of another used vertex"}},
    {"empty", {3, "empty file"}},
    {"header_too_many_faces", {3, "unexpected end of file"}},
    {"header_too_many_vertices", {3, "header count mismatch"}},
    {"inconsistent_orientation", {1, "edges traversed the same way"}},
    {"index_negative", {1, "faces with a vertex index out of range"}},
    {"index_out_of_range", {1, "faces with a vertex index out of range"}},
    {"inf_coordinate", {1, "vertices with non-finite coordinates"}},
    {"inward_cube", {1, "does not bound a volume with outward normals"}},
    {"missing_header_keyword", {3, "missing OFF header keyword"}},
    {"nan_coordinate", {1, "vertices with non-finite coordinates"}},
    {"nonmanifold_edge_three_triangles", {1, "edges with more than two faces"}},
    {"nonmanifold_edge_two_cubes", {1, "edges with more than two faces"}},
    {"nonmanifold_vertex_two_cubes", {1, "vertices whose faces form more than one fan"}},
    {"open_cube_missing_face", {1, "boundary edges"}},
    {"quad_faces_cube", {1, "faces that are not triangles"}},
    {"self_intersecting_two_cubes", {1, "pairs of faces that intersect"}},
    {"truncated", {3, "unexpected end of file"}},
    {"two_cubes_touching_face", {1, "pairs of faces that intersect"}},
    {"zero_volume_double_triangle", {1, "faces with the vertices of an earlier face"}},
    {"abc_00000002_nonmanifold", {1, "edges with more than two faces"}},
    {"casting_inward", {1, "does not bound a volume with outward normals"}},
    {"cow_nonmanifold_vertex", {1, "vertices whose faces form more than one fan"}},
    {"lion_open", {1, "boundary edges"}},
    {"pinion_self_intersecting", {1, "pairs of faces that intersect"}},
    {"squirrel_nonmanifold_edges", {1, "edges with more than two faces"}},
    {"truck_multi_defect", {1, "boundary edges"}},
    {"wingnut_self_intersecting", {1, "pairs of faces that intersect"}},
};

// The line "  FAIL <count>  <title>" of a failing class.
bool names_failing_class(const std::string& out, const std::string& title) {
  for (std::size_t at = out.find("FAIL"); at != std::string::npos; at = out.find("FAIL", at + 1)) {
    const std::string line = out.substr(at, out.find('\n', at) - at);
    if (line.find(title) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("check SURFACE on the shared corpus") {
  const std::string shared = shared_data_dir();
  if (shared.empty()) {
    WARN("SKIPPED: ../shared/data is absent");
    return;
  }
  TempDir scratch("check_corpus");
  for (const char* folder : {"bad", "dirty"})
    for (const fs::path& file : files_in(fs::path(shared) / folder)) {
      INFO(file.string());
      const auto expected = kExpected.find(file.stem().string());
      REQUIRE(expected != kExpected.end());
      const Run run = run_cli({"check", file.string()}, scratch);
      CHECK(run.exit_code == expected->second.first);
      if (expected->second.first == 3) CHECK(run.err.find(expected->second.second) != std::string::npos);
      else CHECK(names_failing_class(run.out, expected->second.second));
    }
  for (const char* folder : {"surfaces", "nasty"})
    for (const fs::path& file : files_in(fs::path(shared) / folder)) {
      INFO(file.string());
      const Run run = run_cli({"check", file.string()}, scratch);
      CHECK(run.exit_code == 0);
      CHECK(run.out.find("verdict: valid") != std::string::npos);
    }
}
