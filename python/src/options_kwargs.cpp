#include "options_kwargs.h"

#include <cmath>
#include <string>

namespace tetfront::python {
namespace {

// A real number other than a bool: a Python int or float, or a numpy scalar
// that converts like one (np.float64, np.int64, ...).
bool is_real_number(const py::handle& value) {
  return !PyBool_Check(value.ptr()) &&
         (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr()) || PyIndex_Check(value.ptr()));
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

bool to_bool(const std::string& key, const py::handle& value) {
  if (!py::isinstance<py::bool_>(value))
    throw py::type_error(key + " must be a bool, not " + type_name(value));
  return value.cast<bool>();
}

int to_count(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
    throw py::type_error(key + " must be an int, not " + type_name(value));
  const long long n = value.cast<long long>();
  if (n < 0 || n > 1000000000) throw py::value_error(key + " must be in [0, 1e9], not " + std::to_string(n));
  return int(n);
}

double to_number(const std::string& key, const py::handle& value) {
  if (!is_real_number(value))
    throw py::type_error(key + " must be a number, not " + type_name(value));
  const double x = py::float_(py::reinterpret_borrow<py::object>(value));
  if (!std::isfinite(x)) throw py::value_error(key + " must be finite");
  return x;
}

template <std::size_t n>
std::array<double, n> to_numbers(const std::string& key, const py::handle& value) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) ||
      py::len(value) != n)
    throw py::type_error(key + " must be a sequence of " + std::to_string(n) + " numbers");
  std::array<double, n> numbers;
  const py::sequence items = py::reinterpret_borrow<py::sequence>(value);
  for (std::size_t i = 0; i < n; ++i) numbers[i] = to_number(key, items[i]);
  return numbers;
}

SizeMode to_size_mode(const std::string& key, const py::handle& value) {
  if (!py::isinstance<py::str>(value))
    throw py::type_error(key + " must be 'automatic', 'uniform' or 'graded', not " + type_name(value));
  const std::string mode = py::str(value);
  if (mode == "automatic") return SizeMode::automatic;
  if (mode == "uniform") return SizeMode::uniform;
  if (mode == "graded") return SizeMode::graded;
  throw py::value_error(key + " must be 'automatic', 'uniform' or 'graded', not '" + mode + "'");
}

// Sets the field named `key`; false if there is none.
bool set_option(Options& o, const std::string& key, const py::handle& v) {
  if (key == "orient") o.orient = to_bool(key, v);
  else if (key == "certify") o.certify = to_bool(key, v);
  else if (key == "progress") o.progress = to_bool(key, v);
  else if (key == "optimize") o.optimize = to_bool(key, v);
  else if (key == "optimize_passes") o.optimize_passes = to_count(key, v);
  else if (key == "optimize_min_gain") {
    o.optimize_min_gain = to_number(key, v);
    if (!(o.optimize_min_gain >= 0 && o.optimize_min_gain <= 1))
      throw py::value_error("optimize_min_gain must be in [0, 1]");  // as the CLI's
  }
  else if (key == "size_mode") o.size_mode = to_size_mode(key, v);
  else if (key == "gradation") {
    o.gradation = to_number(key, v);
    if (o.gradation < 1.0) throw py::value_error("gradation must be >= 1");
  }
  else if (key == "time_limit") {
    o.time_limit = to_number(key, v);
    if (!(o.time_limit >= 0)) throw py::value_error("time_limit must be >= 0 (seconds; 0: none)");
  }
  else if (key == "threads") o.threads = to_count(key, v);
  else if (key == "element_order") {
    o.element_order = to_count(key, v);
    if (o.element_order != 1 && o.element_order != 2)
      throw py::value_error("element_order must be 1 or 2");
  }
  else if (key == "max_restarts") o.max_restarts = to_count(key, v);
  else if (key == "fallback_rounds") o.fallback_rounds = to_count(key, v);
  else if (key == "steiner_fills_per_round") o.steiner_fills_per_round = to_count(key, v);
  else if (key == "steiner_fill_max_faces") o.steiner_fill_max_faces = to_count(key, v);
  else if (key == "max_passes_per_level") o.max_passes_per_level = to_count(key, v);
  else if (key == "last_level_stall_passes") o.last_level_stall_passes = to_count(key, v);
  else if (key == "restart_deltas") o.restart_deltas = to_numbers<6>(key, v);
  else if (key == "stage1_min_quality") o.stage1_min_quality = to_numbers<4>(key, v);
  else if (key == "stage2_min_quality") o.stage2_min_quality = to_numbers<4>(key, v);
  else if (key == "min_face_point_distance") o.min_face_point_distance = to_number(key, v);
  else if (key == "min_edge_point_distance") o.min_edge_point_distance = to_number(key, v);
  else if (key == "min_edge_edge_distance") o.min_edge_edge_distance = to_number(key, v);
  else if (key == "min_face_edge_angle_deg") o.min_face_edge_angle_deg = to_number(key, v);
  else if (key == "min_face_face_angle_deg") o.min_face_face_angle_deg = to_number(key, v);
  else if (key == "criteria_decay") o.criteria_decay = to_number(key, v);
  else if (key == "min_point_face_distance") o.min_point_face_distance = to_number(key, v);
  else if (key == "point_face_distance_decay") o.point_face_distance_decay = to_number(key, v);
  else if (key == "ideal_height_shrink") o.ideal_height_shrink = to_number(key, v);
  else if (key == "ideal_height_floor") o.ideal_height_floor = to_number(key, v);
  else return false;
  return true;
}

}  // namespace

const char* mesh_keyword_names() {
  return "orient, certify, progress, optimize, optimize_passes, optimize_min_gain, element_order, size_mode, "
         "gradation, time_limit, threads, max_restarts, "
         "fallback_rounds, steiner_fills_per_round, steiner_fill_max_faces, "
         "max_passes_per_level, last_level_stall_passes, "
         "restart_deltas, stage1_min_quality, stage2_min_quality, min_face_point_distance, "
         "min_edge_point_distance, min_edge_edge_distance, min_face_edge_angle_deg, "
         "min_face_face_angle_deg, criteria_decay, min_point_face_distance, "
         "point_face_distance_decay, ideal_height_shrink, ideal_height_floor, partial, return_regions";
}

MeshKeywords mesh_keywords(const py::object& size, const py::kwargs& kwargs) {
  MeshKeywords k;
  // Python's progress line would interleave with a notebook's output; ask for it.
  k.options.progress = false;
  if (!size.is_none()) {
    const bool number = is_real_number(size);
    const double h = number ? double(py::float_(size)) : 0.0;
    if (!number || !std::isfinite(h) || h <= 0)
      throw py::value_error("size needs a positive number, not '" +
                            std::string(py::str(size)) + "'");
    k.options.size = h;
  }
  for (const auto& [key_object, value] : kwargs) {
    const std::string key = py::str(key_object);
    if (key == "partial") k.partial = to_bool(key, value);
    else if (key == "return_regions") k.return_regions = to_bool(key, value);
    else if (!set_option(k.options, key, value))
      throw py::type_error("unexpected keyword argument '" + key + "'; the options are size, " +
                           mesh_keyword_names());
  }
  return k;
}

}  // namespace tetfront::python
