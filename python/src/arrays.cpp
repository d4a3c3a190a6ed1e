#include "arrays.h"

#include "elements/second_order.h"

#include <cmath>
#include <string>

namespace tetfront::python {
namespace {

std::string shape_of(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) text += (d ? ", " : "") + std::to_string(a.shape(d));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

[[noreturn]] void fail(const char* name, const std::string& what) {
  throw py::value_error(std::string(name) + ": error: " + what);
}

// numpy.asarray(object), checked for shape (N, columns) and a dtype kind in `kinds`.
py::array as_table(const py::handle& object, const char* name, py::ssize_t columns,
                   const char* kinds, const char* expected) {
  const py::array a = py::module_::import("numpy").attr("asarray")(object);
  const char kind = a.dtype().kind();
  const bool kind_ok = std::string(kinds).find(kind) != std::string::npos;
  if (a.ndim() != 2 || a.shape(1) != columns || !kind_ok)
    fail(name, std::string("expected ") + expected + " array of shape (N, " +
                   std::to_string(columns) + "), got shape " + shape_of(a) + " and dtype " +
                   std::string(py::str(a.dtype())));
  return a;
}

// Indices of `columns` per row, each in [0, vertex_count).
template <std::size_t columns>
std::vector<std::array<int, columns>> indices_from_array(const py::handle& object,
                                                         const char* name, const char* element,
                                                         std::size_t vertex_count) {
  const py::array table = as_table(object, name, columns, "iu", "an integer");
  const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(table);
  if (!a) fail(name, "indices do not fit in int64");
  const auto n = static_cast<std::int64_t>(vertex_count);
  const auto view = a.unchecked<2>();
  std::vector<std::array<int, columns>> rows(static_cast<std::size_t>(view.shape(0)));
  for (py::ssize_t r = 0; r < view.shape(0); ++r)
    for (std::size_t k = 0; k < columns; ++k) {
      const std::int64_t i = view(r, k);
      const std::string at = " at " + std::string(element) + " " + std::to_string(r);
      if (i < 0) fail(name, "negative vertex index " + std::to_string(i) + at);
      if (i >= n)
        fail(name, "vertex index " + std::to_string(i) + " out of range [0, " +
                       std::to_string(n) + ")" + at);
      rows[r][k] = static_cast<int>(i);  // i < n, and n fits an int: see points_from_array
    }
  return rows;
}

}  // namespace

std::vector<Point3> points_from_array(const py::handle& object, const char* name) {
  const py::array table = as_table(object, name, 3, "f", "a float");
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(table);
  const auto view = a.unchecked<2>();
  if (view.shape(0) > py::ssize_t(INT32_MAX)) fail(name, "more than 2^31-1 points");
  std::vector<Point3> points(static_cast<std::size_t>(view.shape(0)));
  for (py::ssize_t r = 0; r < view.shape(0); ++r)
    for (int k = 0; k < 3; ++k) {
      const double x = view(r, k);
      if (std::isnan(x)) fail(name, "NaN coordinate at vertex " + std::to_string(r));
      if (std::isinf(x)) fail(name, "infinite coordinate (inf) at vertex " + std::to_string(r));
      points[r][k] = x;
    }
  return points;
}

std::vector<Triangle> triangles_from_array(const py::handle& object, const char* name,
                                           std::size_t vertex_count) {
  return indices_from_array<3>(object, name, "face", vertex_count);
}

std::vector<Tet> tets_from_array(const py::handle& object, const char* name,
                                 std::size_t vertex_count) {
  return indices_from_array<4>(object, name, "tet", vertex_count);
}

void tets_or_p2_tets_from_array(const py::handle& object, const char* name, TetMesh& mesh) {
  const py::array a = py::module_::import("numpy").attr("asarray")(object);
  if (a.ndim() != 2 || a.shape(1) != 10) {
    mesh.tets = tets_from_array(a, name, mesh.points.size());
    return;
  }
  const auto rows = indices_from_array<10>(a, name, "tet", mesh.points.size());
  mesh.tets.resize(rows.size());
  mesh.tet_edge_nodes.resize(rows.size());
  for (std::size_t t = 0; t < rows.size(); ++t)
    for (int k = 0; k < 10; ++k) {
      if (k < 4) mesh.tets[t][k] = rows[t][k];
      else mesh.tet_edge_nodes[t][elements::kVtkTetEdges[k - 4]] = rows[t][k];
    }
}

std::vector<int> labels_from_array(const py::handle& object, const char* name, std::size_t count) {
  const py::array a = py::module_::import("numpy").attr("asarray")(object);
  const char kind = a.dtype().kind();
  if (a.ndim() != 1 || a.shape(0) != py::ssize_t(count) || (kind != 'i' && kind != 'u'))
    fail(name, "expected an integer array of shape (" + std::to_string(count) +
                   ",), one label per tet, got shape " + shape_of(a) + " and dtype " +
                   std::string(py::str(a.dtype())));
  const auto labels = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!labels) fail(name, "labels do not fit in int64");
  const auto view = labels.unchecked<1>();
  std::vector<int> out(count);
  for (py::ssize_t t = 0; t < view.shape(0); ++t) {
    if (view(t) < INT32_MIN || view(t) > INT32_MAX)
      fail(name, "label " + std::to_string(view(t)) + " out of the int range at tet " +
                     std::to_string(t));
    out[t] = static_cast<int>(view(t));
  }
  return out;
}

std::vector<RegionSeed> region_seeds_from_array(const py::handle& object, const char* name) {
  const py::array table = as_table(object, name, 4, "fiu", "a number");
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(table);
  const auto view = a.unchecked<2>();
  std::vector<RegionSeed> seeds(static_cast<std::size_t>(view.shape(0)));
  for (py::ssize_t r = 0; r < view.shape(0); ++r) {
    for (int k = 0; k < 3; ++k) {
      seeds[r].point[k] = view(r, k);
      if (!std::isfinite(view(r, k))) fail(name, "non-finite coordinate at region " + std::to_string(r));
    }
    const double label = view(r, 3);
    if (!(label == std::floor(label) && std::fabs(label) <= INT32_MAX))
      fail(name, "label " + std::to_string(label) + " of region " + std::to_string(r) +
                     " is not an integer");
    seeds[r].label = static_cast<int>(label);
  }
  return seeds;
}

py::array_t<double> points_to_array(const std::vector<Point3>& points) {
  py::array_t<double> a({py::ssize_t(points.size()), py::ssize_t(3)});
  auto view = a.mutable_unchecked<2>();
  for (std::size_t r = 0; r < points.size(); ++r)
    for (int k = 0; k < 3; ++k) view(r, k) = points[r][k];
  return a;
}

template <std::size_t K>
py::array_t<std::int64_t> cells_to_array(const std::vector<std::array<int, K>>& cells) {
  py::array_t<std::int64_t> a({py::ssize_t(cells.size()), py::ssize_t(K)});
  auto view = a.mutable_unchecked<2>();
  for (std::size_t r = 0; r < cells.size(); ++r)
    for (std::size_t k = 0; k < K; ++k) view(r, k) = cells[r][k];
  return a;
}

py::array_t<std::int64_t> tets_to_array(const std::vector<Tet>& tets) {
  return cells_to_array(tets);
}

py::array_t<std::int64_t> mesh_tets_to_array(const TetMesh& mesh) {
  if (!is_second_order(mesh)) return cells_to_array(mesh.tets);
  std::vector<std::array<int, 10>> cells(mesh.tets.size());
  for (std::size_t t = 0; t < cells.size(); ++t) {
    const elements::ElementNodes nodes = elements::tet_nodes(mesh, t, elements::kVtkTetEdges);
    for (int k = 0; k < 10; ++k) cells[t][k] = nodes[k];
  }
  return cells_to_array(cells);
}

py::array_t<std::int64_t> triangles_to_array(const std::vector<Triangle>& triangles) {
  return cells_to_array(triangles);
}

py::array_t<std::int64_t> markers_to_array(const std::vector<int>& markers, std::size_t count) {
  py::array_t<std::int64_t> a(py::ssize_t{static_cast<py::ssize_t>(count)});
  auto view = a.mutable_unchecked<1>();
  for (std::size_t r = 0; r < count; ++r) view(r) = markers.empty() ? 1 : markers[r];
  return a;
}

}  // namespace tetfront::python
