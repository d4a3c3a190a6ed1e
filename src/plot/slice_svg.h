// A plane section of a tet mesh as SVG: the paper's Figure 1(b). Every tet
// cut by an axis-aligned plane is drawn as its section polygon, coloured by
// a shape measure, with a colour legend.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "plot/quality_samples.h"
#include "tetfront/mesh.h"

namespace tetfront::plot {

struct SlicePlane {
  int axis = 2;           // 0, 1, 2 for x, y, z
  double position = 0.0;  // the plane is {p : p[axis] = position}
};

// Parses "AXIS=POS", e.g. "z=0.5" or "x=-1e-3". Throws std::invalid_argument
// with a one-line message when the axis is not x, y or z or POS is not a
// finite number.
SlicePlane parse_slice_plane(const std::string& text);

// "z=0.5"-style name of the plane, with %g.
std::string slice_plane_name(const SlicePlane& plane);

// The section of one tet: a triangle or a quadrilateral in the plane's two
// other coordinates (x-y for z, x-z for y, y-z for x), in counter-clockwise
// order around its centroid.
struct SectionPolygon {
  std::size_t tet;                       // index of the tet
  std::vector<std::array<double, 2>> corners;
};

// The sections of the tets with a vertex strictly below the plane and one on
// or above it: a face lying in the plane is drawn once, by the tet below it.
// Sections that degenerate to a point or a segment are left out. In tet order.
// Throws std::invalid_argument when a tet refers to a missing vertex.
std::vector<SectionPolygon> section_polygons(const TetMesh& mesh, const SlicePlane& plane);

// The colour of a measure value in [0, 1] (viridis; clamped), "#rrggbb".
std::string quality_colour(double value);

// The whole picture. `title` heads it (e.g. the mesh's file name). The view
// spans the bounding box of all the mesh's vertices in the plane's two
// coordinates, so sections at different positions line up.
std::string slice_svg(const TetMesh& mesh, const SlicePlane& plane, Measure measure,
                      const std::string& title);

}  // namespace tetfront::plot
