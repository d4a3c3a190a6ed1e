// libFuzzer target for one tet-mesh reader, chosen at compile time by
// TETFRONT_FUZZ_FORMAT (medit, gmsh, vtu, vtk, inp, tetgen). A malformed input
// must throw InputError; anything else (a crash, a sanitizer report, another
// exception) is a finding. What parses is then checked, so the checker also
// meets arbitrary meshes.
#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <string_view>

#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "tetfront/check.h"

namespace {

tetfront::TetMesh parse(std::string_view bytes) {
  using namespace tetfront::io;
  const std::string name = "fuzz";
  const std::string format = TETFRONT_FUZZ_FORMAT;
  if (format == "medit") return parse_medit(bytes, name);
  if (format == "gmsh") return parse_gmsh(bytes, name);
  if (format == "vtu") return parse_vtu(bytes, name);
  if (format == "vtk") return parse_vtk_legacy(bytes, name);
  if (format == "inp") {
    // The .inp text, then after a NUL byte the text every *INCLUDE gets.
    const std::size_t split = std::min(bytes.find('\0'), bytes.size());
    const std::string included(bytes.substr(std::min(split + 1, bytes.size())));
    return parse_abaqus(bytes.substr(0, split), name, [&](const std::string& input, const std::string&) {
      return SideFile{input, included, input == "missing" ? "cannot open" : ""};
    });
  }
  // tetgen: the .node text, a NUL byte, the .ele text, and optionally a
  // second NUL byte and the .face text.
  const std::size_t split = std::min(bytes.find('\0'), bytes.size());
  const std::string_view rest = bytes.substr(std::min(split + 1, bytes.size()));
  const std::size_t face_split = rest.find('\0');
  if (face_split == std::string_view::npos)
    return parse_tetgen(bytes.substr(0, split), name + ".node", rest, name + ".ele");
  return parse_tetgen(bytes.substr(0, split), name + ".node", rest.substr(0, face_split), name + ".ele",
                      rest.substr(face_split + 1), name + ".face");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tetfront::TetMesh mesh;
  try {
    mesh = parse(bytes);
  } catch (const tetfront::InputError&) {
    return 0;  // the expected outcome for garbage
  }
  // A reader gives no boundary markers or one per boundary triangle.
  if (!mesh.boundary_markers.empty() && mesh.boundary_markers.size() != mesh.boundary.size())
    std::abort();
  // A second-order mesh has edge nodes for every tet and boundary triangle.
  if (!mesh.tet_edge_nodes.empty() && (mesh.tet_edge_nodes.size() != mesh.tets.size() ||
                                       mesh.boundary_edge_nodes.size() != mesh.boundary.size()))
    std::abort();
  if (mesh.tet_edge_nodes.empty() && !mesh.boundary_edge_nodes.empty()) std::abort();
  if (mesh.tets.size() <= 64) tetfront::check_tet_mesh(mesh, nullptr);
  return 0;
}
