// Exact scaling by a power of two. The inexact constructions and measures
// (squared lengths, volumes, η, ideal points) overflow or underflow on
// coordinates far from 1: a cube of side 1e150 has volumes of 1e450, one of
// side 1e-150 squared lengths of 1e-300, and the filtered predicates then
// fall back to exact arithmetic on every call. Multiplying every coordinate
// by 2^k rounds nothing while the results stay normal, keeps the sign of
// every orientation, and (k even) scales every sum, product, quotient and
// square root exactly: work done at a scale near 1 and scaled back is the
// work done at the input's scale, without the overflow.
#pragma once
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::numerics {

// Point sets whose bounding box's largest side lies in
// [2^-kUnscaledExponent, 2^(kUnscaledExponent + 1)) are used as given.
constexpr int kUnscaledExponent = 31;

// The even k for which the largest side of the points' box times 2^k lies in
// [1, 4), when that side is outside the unscaled range; 0 when it is inside,
// when the points have no extent, or when some coordinate would not scale
// exactly (a subnormal result).
int normalising_exponent(const std::vector<Point3>& points);

// Every coordinate times 2^k.
void scale_points(std::vector<Point3>& points, int k);
void scale_point(Point3& p, int k);

}  // namespace tetfront::numerics
