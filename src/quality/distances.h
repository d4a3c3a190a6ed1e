// Euclidean distances between points, segments and triangles (inexact
// constructions: used by the quality criteria Q2-Q5 only).
#pragma once
#include <utility>

#include "kernel.h"

namespace tetfront::quality {

double point_segment_distance(const Point& p, const Point& a, const Point& b);
double point_triangle_distance(const Point& p, const Point& a, const Point& b, const Point& c);
double segment_segment_distance(const Point& p0, const Point& p1, const Point& q0,
                                const Point& q1);

// The closest points of segments p0p1 and q0q1, on each (Ericson, §5.1.9).
std::pair<Point, Point> segment_segment_closest_points(const Point& p0, const Point& p1,
                                                       const Point& q0, const Point& q1);

}  // namespace tetfront::quality
