// numpy arrays to and from tetfront's plain mesh types. Every check raises
// ValueError (py::value_error) with a one-line message that names the
// argument, e.g. "triangles: error: vertex index 8 out of range [0, 8) at
// face 5", the same wording as the CLI's surface validation.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::python {

namespace py = pybind11;

// `object` (anything numpy.asarray takes) as N x 3 points. Requires a floating
// dtype, shape (N, 3) and finite values.
std::vector<Point3> points_from_array(const py::handle& object, const char* name);

// `object` as N x K vertex indices, K = 3 (triangles, "face") or 4 (tets,
// "tet"). Requires an integer dtype, shape (N, K) and every index in
// [0, vertex_count).
std::vector<Triangle> triangles_from_array(const py::handle& object, const char* name,
                                           std::size_t vertex_count);
std::vector<Tet> tets_from_array(const py::handle& object, const char* name,
                                 std::size_t vertex_count);
// `tets` (T, 4), or (T, 10) 10-node tets in VTK's (meshio's "tetra10")
// order, into mesh.tets and, for (T, 10), mesh.tet_edge_nodes.
void tets_or_p2_tets_from_array(const py::handle& object, const char* name, TetMesh& mesh);

// `object` as one integer label per tet (TetMesh::tet_regions): integer
// dtype, shape (count,), each label an int. Kept as given, one label too
// (a file's reader takes one label on every tet as none).
std::vector<int> labels_from_array(const py::handle& object, const char* name, std::size_t count);

// `object` as TetGen's region list: float (R, 4) rows x, y, z, label, each
// label an integer value (e.g. 7.0).
std::vector<RegionSeed> region_seeds_from_array(const py::handle& object, const char* name);

// float64 (N, 3), int64 (N, 4) and (N, 3) copies.
py::array_t<double> points_to_array(const std::vector<Point3>& points);
py::array_t<std::int64_t> tets_to_array(const std::vector<Tet>& tets);
// The mesh's tets: int64 (T, 4), or (T, 10) for a second-order mesh, its
// edge nodes in VTK's (and meshio's "tetra10") order: 01, 12, 02, 03, 13, 23.
py::array_t<std::int64_t> mesh_tets_to_array(const TetMesh& mesh);
py::array_t<std::int64_t> triangles_to_array(const std::vector<Triangle>& triangles);
// int64 (count,): the markers, or 1 for each of `count` when there are none.
py::array_t<std::int64_t> markers_to_array(const std::vector<int>& markers, std::size_t count);

}  // namespace tetfront::python
