// Polygon faces split into triangles of their own corners (tetfront mesh
// --triangulate): what CAD exports and TetGen's .poly facets hold. Without
// it a face of more than 3 corners is refused (validate_surface.h).
#pragma once
#include <string>

#include "io/read_surface.h"

namespace tetfront::io {

struct PolygonSplit {
  int polygons = 0;    // faces of 4 or more corners split
  int triangles = 0;   // the triangles they gave
  int not_planar = 0;  // of those polygons, how many have corners off their plane (exactly)
};

// Each face of 4 or more corners becomes n - 2 triangles of its corners,
// in its place, with its line and marker: ear clipping in the coordinate
// plane the polygon projects onto best (largest normal component), every
// turn and every corner-in-ear test an exact orientation on the input
// doubles. A corner in line with its neighbours is never an ear tip. A
// polygon that is not simple in that projection (or all in line) cannot be
// split: InputError "NAME:LINE: error: ..." naming the face. Faces with an
// index out of range, or non-finite corners, are left for the validation to
// name. Deterministic: the same polygon gives the same triangles.
PolygonSplit triangulate_polygons(Soup& soup, const std::string& name);

}  // namespace tetfront::io
