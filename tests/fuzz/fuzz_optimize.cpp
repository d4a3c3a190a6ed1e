// libFuzzer target for `tetfront optimize` on a Medit file: what reads and
// passes prepare_to_optimize (the exact check as the filling of its own
// boundary, turned outward), as in the CLI, is optimised, and the
// result must pass the certificate: the boundary and its vertices kept,
// every tet positively oriented, the faces paired. Anything else (a failed
// certificate, a crash, a sanitizer report, an exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "io/tet_mesh_io.h"
#include "optimize/boundary_first.h"
#include "tetfront/tetfront.h"

namespace {

// Larger meshes make each run slow; what fails on them fails on small ones.
constexpr std::size_t kMaxTets = 400;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tetfront::TetMesh mesh;
  try {
    mesh = tetfront::io::parse_medit(bytes, "fuzz.mesh");
  } catch (const tetfront::InputError&) {
    return 0;
  }
  if (mesh.tets.size() > kMaxTets) return 0;
  try {
    tetfront::optimize::prepare_to_optimize(mesh, "fuzz.mesh");  // as tetfront optimize
  } catch (const tetfront::InputError&) {
    return 0;
  }
  tetfront::Options options;
  options.threads = 1;
  options.progress = false;
  options.optimize_passes = 3;
  const tetfront::MeshResult r = tetfront::optimize_tet_mesh(mesh, options);
  if (r.status != tetfront::Status::ok || !r.certified) {
    for (const auto& failure : r.certificate_failures) std::fprintf(stderr, "%s\n", failure.c_str());
    std::abort();
  }
  return 0;
}
