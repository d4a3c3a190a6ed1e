// Meshes a surface through the installed public API only and checks the
// basic promises of the result. Usage: consumer SURFACE; exit 0 if they hold.
#include <cstdio>
#include <cstring>
#include <exception>

#include <tetfront/tetfront.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SURFACE\n");
    return 2;
  }
  try {
    const tetfront::SurfaceMesh surface = tetfront::read_surface(argv[1]);
    tetfront::Options options;
    options.progress = false;
    const tetfront::MeshResult result = tetfront::mesh_surface(surface, options);
    const auto& mesh = result.mesh;
    const bool input_first =
        mesh.points.size() >= surface.points.size() &&
        std::memcmp(mesh.points.data(), surface.points.data(),
                    surface.points.size() * sizeof(tetfront::Point3)) == 0;
    std::printf("consumer: status %d, %zu vertices, %zu tets, %zu boundary triangles, certified %d\n",
                int(result.status), mesh.points.size(), mesh.tets.size(), mesh.boundary.size(),
                int(result.certified));
    const bool ok = result.status == tetfront::Status::ok && result.certified &&
                    !mesh.tets.empty() && mesh.boundary.size() == surface.triangles.size() &&
                    input_first;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
