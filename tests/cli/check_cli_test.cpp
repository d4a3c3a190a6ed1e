// tetfront check on the command line: exit codes, JSON keys, --mark.
#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tetfront_test;

TEST_CASE("check exit codes: 0 valid, 1 defects, 2 usage, 3 unreadable") {
  TempDir dir("check_cli");
  const std::string good = std::string(TETFRONT_DATA_DIR) + "/../tests/fuzz/seeds/medit/tiny.mesh";
  CHECK(run_cli({"check", good}, dir).exit_code == 0);
  CHECK(run_cli({"check", data_path("cube_h5.off")}, dir).exit_code == 0);
  CHECK(run_cli({"check"}, dir).exit_code == 2);
  CHECK(run_cli({"check", good, "--bogus"}, dir).exit_code == 2);
  const std::string broken = dir.file("broken.mesh");
  std::ofstream(broken) << "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n";
  const Run bad = run_cli({"check", broken}, dir);
  CHECK(bad.exit_code == 3);
  CHECK(bad.err.find("broken.mesh:5: error:") != std::string::npos);
  // One tet inverted against three others: exit 1, named, JSON key, mark.
  const std::string mixed = dir.file("mixed.mesh");
  std::ofstream(mixed) << "MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                          "0 0 -1 0\nTetrahedra\n2\n1 2 3 4 1\n1 2 3 5 1\nEnd\n";
  const Run text = run_cli({"check", mixed, "--mark", dir.file("bad.vtu")}, dir);
  CHECK(text.exit_code == 1);
  CHECK(text.out.find("FAIL        1  inverted tets") != std::string::npos);
  CHECK(read_text(dir.file("bad.vtu")).find("Name=\"defect\"") != std::string::npos);
  const Run json = run_cli({"check", mixed, "--json"}, dir);
  CHECK(json.exit_code == 1);
  CHECK(json.out.find("\"inverted_tets\": {\n    \"count\": 1") != std::string::npos);
  CHECK(json.out.find("\"valid\": false") != std::string::npos);
}
