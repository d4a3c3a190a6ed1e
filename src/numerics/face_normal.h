// The normal of a triangle, finite wherever the triangle is not exactly
// degenerate. On a needle face (a point a few ulps off the opposite edge)
// the double cross product can cancel to exactly zero, and its unit normal,
// the face's ideal node and its search sphere would be NaN.
#pragma once
#include "kernel.h"

namespace tetfront::numerics {

// A normal of (a, b, c) towards where orientation(a, b, c, ·) is positive:
// the double cross product (b - a) x (c - a) when its squared length is a
// normal double, else the exact cross product rounded to doubles and scaled
// so that its largest component is ±1. Zero only for an exactly collinear
// triangle (or a cross product below the smallest double).
Vector face_normal(const Point& a, const Point& b, const Point& c);

// face_normal scaled to unit length; NaN where face_normal is zero.
Vector unit_face_normal(const Point& a, const Point& b, const Point& c);

}  // namespace tetfront::numerics
