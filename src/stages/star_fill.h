// Convergence fallback after Stage 2 (beyond the paper): a closed component
// of the front whose kernel has an interior point is filled with the star of
// tets joining that Steiner point to each of its faces.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "stages/build_state.h"
#include "stages/neighbourhood.h"

namespace tetfront::stages {

// V1-V2, exactly, of the tet joining front face `face` to p (node `apex`,
// or -1 for a new node), as the front is now.
bool tet_to_point_is_valid(const BuildState& state, int face, int apex, const Point& p);
// The same verdict, for the many faces scored against one point while the
// front does not change: `probe` carries V2's hints (what failed the last
// tets to p, tested first) and scratch from one call to the next. A hint
// fails a tet only by one of V2's own tests, so no verdict changes. Keep
// a probe only while no tet is built: a node hint may have left the front.
bool tet_to_point_is_valid(const BuildState& state, int face, int apex, const Point& p,
                           Neighbourhood& probe);

// The Chebyshev centre of the kernel of `triangles` (each facing its
// interior, counter-clockwise seen from it): the point of their bounding box
// farthest from their planes on all their positive sides (a closed surface's
// kernel lies in that box), by exact LPs over a growing subset of the planes
// until no other plane is violated. nullopt when the kernel has no interior
// point, or a triangle's normal is zero or not finite in floating point.
// Inexact: callers check the point exactly.
std::optional<Point> kernel_centre(const std::vector<Point>& points,
                                   const std::vector<std::array<int, 3>>& triangles);

// The front's faces grouped into edge-connected components, each sorted.
std::vector<std::vector<int>> front_components(const front::Front& front);

// Fills every component that is star-shaped from the Chebyshev centre of its
// kernel (exact LPs); each tet still passes V1-V2 exactly. Returns the
// number of components filled.
int fill_star_shaped_cavities(BuildState& state);

}  // namespace tetfront::stages
