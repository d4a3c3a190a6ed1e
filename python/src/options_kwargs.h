// tetfront::Options from Python keyword arguments. Each keyword is the
// Options field of the same name (include/tetfront/options.h); `size` is
// h_E (None: the mean boundary edge length).
#pragma once
#include <pybind11/pybind11.h>

#include "tetfront/options.h"

namespace tetfront::python {

namespace py = pybind11;

// What mesh() takes beyond the Options fields.
struct MeshKeywords {
  Options options;
  bool partial = false;  // return what was built when meshing does not converge
  bool return_regions = false;  // return (points, tets, regions, report)
};

// Raises TypeError for an unknown keyword or a value of the wrong type, and
// ValueError for a size that is not a positive finite number, a negative
// count or a non-finite number.
MeshKeywords mesh_keywords(const py::object& size, const py::kwargs& kwargs);

// The keywords mesh() accepts, for its docstring: "orient, certify, ...".
const char* mesh_keyword_names();

}  // namespace tetfront::python
