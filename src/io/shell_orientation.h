// Which closed shells of a surface face the wrong way: the shells whose
// faces CGAL's orient_to_bound_a_volume reverses. Shared by the reader's
// rejection and `tetfront check`, so both name the same shells.
#pragma once
#include <cstddef>
#include <vector>

#include <CGAL/Surface_mesh.h>

#include "kernel.h"

namespace tetfront::io {

// A shell that faces the wrong way: its normals point into the volume.
struct WrongShell {
  std::size_t first_face = 0;  // its lowest face index
  std::size_t faces = 0;       // how many faces it has
};

struct ShellOrientation {
  std::size_t shells = 0;          // connected components of the surface
  std::vector<WrongShell> wrong;   // by first face
  bool orientable = true;          // false: no reorientation bounds a volume
};

// `mesh`: a closed, consistently oriented manifold free of intersections
// whose face indices are the surface's (as the readers build it).
ShellOrientation shells_facing_wrong_way(const CGAL::Surface_mesh<Point>& mesh);

}  // namespace tetfront::io
