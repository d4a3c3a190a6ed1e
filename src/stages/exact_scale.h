// Meshing at a scale near 1 (beyond the paper; see
// numerics/power_of_two_scale.h): a surface far from unit size is meshed
// scaled by an exact power of two, and the mesh scaled back, with the input
// vertices copied back bit-exact.
#pragma once
#include "tetfront/mesh.h"
#include "tetfront/result.h"

namespace tetfront::stages {

// `surface` with every coordinate times 2^k.
SurfaceMesh scaled_surface(const SurfaceMesh& surface, int k);

// Undoes scaled_surface(original, k) on a result: the first points become
// `original`'s (bit-exact), the Steiner points and the reported lengths
// (size_used, h_min, h_max, the front regions' boxes) are times 2^-k.
void scale_back(MeshResult& result, const SurfaceMesh& original, int k);

}  // namespace tetfront::stages
