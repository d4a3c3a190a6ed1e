// mesh_surface with the clock that Options::time_limit reads given: tests
// need the limit to pass at a chosen point of the run, not at a time.
#pragma once
#include <functional>

#include "tetfront/tetfront.h"

namespace tetfront::stages {

// As tetfront::mesh_surface; `seconds` gives the seconds since any fixed
// start, and is read only with a time limit: once at the start, then where
// should_stop is polled.
MeshResult mesh_surface_with_clock(const SurfaceMesh& surface, const Options& options,
                                   const std::function<double()>& seconds);

}  // namespace tetfront::stages
