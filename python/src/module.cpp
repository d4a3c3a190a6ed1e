// The Python module tetfront._tetfront (re-exported by the package tetfront):
// mesh, mesh_file, quality, check, plot_quality and plot_slice on numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "arrays.h"
#include "check/report_json.h"
#include "cli/report.h"
#include "optimize/boundary_first.h"
#include "options_kwargs.h"
#include "plot/histogram_svg.h"
#include "plot/slice_svg.h"
#include "quality/quality_report.h"
#include "tetfront/check.h"
#include "tetfront/tetfront.h"

namespace tetfront::python {
namespace {

// The report as a dict, parsed from the same JSON text as `--report`.
py::dict json_dict(const std::string& json) {
  return py::module_::import("json").attr("loads")(json);
}

// Raises `exception_type` with message `what` and the report as `.report`.
[[noreturn]] void raise_with_report(const py::object& exception_type, const std::string& what,
                                    const py::dict& report) {
  py::object error = exception_type(what);
  error.attr("report") = report;
  PyErr_SetObject(exception_type.ptr(), error.ptr());
  throw py::error_already_set();
}

// Raises KeyboardInterrupt (or what a signal handler raised) if Ctrl-C came
// while the GIL was released.
void raise_pending_signals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// Options::should_stop for a run without the GIL: takes the GIL for a moment
// to run Python's signal handlers; a handler's exception (KeyboardInterrupt)
// is kept in `raised` and stops the mesher.
std::function<bool()> stop_on_python_signals(std::optional<py::error_already_set>& raised) {
  return [&raised] {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() == 0) return false;
    raised.emplace();  // fetches and clears the pending exception
    return true;
  };
}

// What `work` made of the options, run without the GIL and stopped at once
// on Ctrl-C, with its report as a dict (report_json's text, parsed).
struct Released {
  MeshResult result;
  py::dict report;
};

Released run_released(const MeshKeywords& k, const std::function<MeshResult(const Options&)>& work,
                      std::string (*report_json)(const MeshResult&,
                                                 const quality::QualityReport&)) {
  MeshResult result;
  std::string json;
  std::optional<py::error_already_set> raised;
  Options options = k.options;
  options.should_stop = stop_on_python_signals(raised);
  {
    py::gil_scoped_release release;
    result = work(options);
    if (result.status != Status::cancelled)
      json = report_json(result, quality::measure_quality(result.mesh));
  }
  if (raised) throw *raised;
  raise_pending_signals();
  return {std::move(result), json_dict(json)};
}

// (points, tets, report), or CertificateError when the certificate failed.
py::tuple mesh_tuple(const Released& r, bool return_regions, const py::module_& module) {
  if (r.result.status == Status::certificate_failed) {
    std::string what = "certificate failed (a bug); no mesh returned";
    for (const std::string& failure : r.result.certificate_failures) what += "; " + failure;
    raise_with_report(module.attr("CertificateError"), what, r.report);
  }
  const TetMesh& mesh = r.result.mesh;
  if (return_regions)
    return py::make_tuple(points_to_array(mesh.points), mesh_tets_to_array(mesh),
                          markers_to_array(mesh.tet_regions, mesh.tets.size()), r.report);
  return py::make_tuple(points_to_array(mesh.points), mesh_tets_to_array(mesh), r.report);
}

// Meshes a surface that is not yet validated.
py::tuple mesh_surface_to_python(const SurfaceMesh& unchecked, const std::string& name,
                                 const MeshKeywords& k, const py::module_& module) {
  const Released r = run_released(
      k,
      [&](const Options& options) {
        return mesh_surface(validate_surface(unchecked, name, options.orient), options);
      },
      cli::mesh_report_json);
  if (r.result.status == Status::not_converged && !k.partial) {
    char why[96] = "convergence deficiency: ";
    if (r.result.time_limit_reached)
      std::snprintf(why, sizeof why, "time limit of %g s reached with ", k.options.time_limit);
    raise_with_report(module.attr("ConvergenceError"),
                      why + std::to_string(r.result.front_faces_left) + " front faces left after " +
                          std::to_string(r.result.restarts) + " restarts, in " +
                          cli::describe_front_left(r.result) +
                          "; no mesh returned (partial=True returns what was built)",
                      r.report);
  }
  return mesh_tuple(r, k.return_regions, module);
}

TetMesh tet_mesh_from_arrays(const py::handle& points, const py::handle& tets) {
  TetMesh mesh;
  mesh.points = points_from_array(points, "points");
  mesh.tets = tets_from_array(tets, "tets", mesh.points.size());
  return mesh;
}

// Checks and optimises another mesher's mesh (optimize()).
py::tuple optimize_to_python(TetMesh mesh, const MeshKeywords& k, const py::module_& module) {
  return mesh_tuple(run_released(
                        k,
                        [&](const Options& options) {
                          optimize::prepare_to_optimize(mesh, "mesh");
                          return optimize_tet_mesh(mesh, options);
                        },
                        cli::optimize_report_json),
                    k.return_regions, module);
}

// `surface` as the (points, triangles) pair that check() takes.
SurfaceMesh surface_from_pair(const py::handle& surface) {
  if (!py::isinstance<py::sequence>(surface) || py::isinstance<py::str>(surface) ||
      py::len(surface) != 2)
    throw py::value_error("surface: error: expected a (points, triangles) pair of arrays");
  const py::sequence pair = py::reinterpret_borrow<py::sequence>(surface);
  SurfaceMesh mesh;
  mesh.points = points_from_array(pair[0], "surface points");
  mesh.triangles = triangles_from_array(pair[1], "surface triangles", mesh.points.size());
  return mesh;
}

const char* const kCheckDoc = R"(Checks a tet mesh exactly, as `tetfront check --json`.

points: float array (N, 3); tets: integer array (T, 4), taken as they are,
or (T, 10) for 10-node tets in VTK's order (meshio's "tetra10": corners,
then edges 01, 12, 02, 03, 13, 23): their edge nodes and, over each whole
curved tet, the sign of the Jacobian are checked too.
surface: None, or a (points, triangles) pair the mesh should fill (its
vertices, triangles as the boundary faces, volume), as `--surface`.
Returns the dict of `tetfront check --json` ("file" is "arrays"): "valid",
a key per defect class with count, title and first offenders, "figures".
Raises ValueError for malformed arrays (shape, dtype, non-finite
coordinates, indices out of range). The GIL is released while checking.)";

const char* const kMeshDoc = R"(Fills a closed triangle surface with tetrahedra.

points: float array (N, 3); triangles: integer array (M, 3), outward oriented.
size: h_E, the element size (None: the mean boundary edge length).
options: the fields of tetfront::Options by name, and partial=True to get the
mesh built so far instead of ConvergenceError.
Returns (points float64 (P, 3), tets int64 (T, 4), report dict); the input
points come first, bit-exact; the report has the keys of `--report` JSON.
return_regions=True returns (points, tets, regions, report), regions int64
(T,): each tet's solid, 1, 2, ... in the order of each solid's first
triangle (all 1 for one solid), as the files' region labels.
region_points: None, or TetGen's region list as a float array (R, 4) of
x, y, z, label: the solid holding each point takes its label (an integer),
the others are numbered after the largest, as a .poly's region list.
element_order=2 (`--order 2`) gives 10-node tets, int64 (T, 10): corners,
then edge nodes in VTK's order (meshio's "tetra10"), after the other points.
Raises ValueError for malformed arrays, InputError (a ValueError) for an
invalid surface, ConvergenceError and CertificateError (RuntimeErrors with a
.report). The GIL is released while meshing.)";

}  // namespace
}  // namespace tetfront::python

PYBIND11_MODULE(_tetfront, m) {
  namespace py = pybind11;
  using namespace tetfront;
  using namespace tetfront::python;
  m.doc() = "tetfront: two-stage advancing-front tetrahedral meshing (numpy in, numpy out)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  m.attr("ConvergenceError") = py::reinterpret_steal<py::object>(
      PyErr_NewException("tetfront.ConvergenceError", PyExc_RuntimeError, nullptr));
  m.attr("CertificateError") = py::reinterpret_steal<py::object>(
      PyErr_NewException("tetfront.CertificateError", PyExc_RuntimeError, nullptr));

  m.def(
      "mesh",
      [m](const py::object& points, const py::object& triangles, const py::object& size,
          const py::object& region_points, const py::kwargs& kwargs) {
        const MeshKeywords k = mesh_keywords(size, kwargs);
        SurfaceMesh surface;
        surface.points = points_from_array(points, "points");
        surface.triangles = triangles_from_array(triangles, "triangles", surface.points.size());
        if (!region_points.is_none())
          surface.region_seeds = region_seeds_from_array(region_points, "region_points");
        return mesh_surface_to_python(surface, "surface", k, m);
      },
      py::arg("points"), py::arg("triangles"), py::arg("size") = py::none(),
      py::arg("region_points") = py::none(), kMeshDoc);

  m.def(
      "mesh_file",
      [m](const std::string& path, const py::object& size, const py::kwargs& kwargs) {
        // triangulate is the reading's, not the mesher's: taken out of the options.
        py::dict options(kwargs);
        const bool triangulate =
            options.contains("triangulate") && py::cast<bool>(options.attr("pop")("triangulate"));
        const MeshKeywords k = mesh_keywords(size, py::kwargs(options));
        SurfaceMesh surface;
        {
          py::gil_scoped_release release;
          surface = read_surface(path, k.options.orient, triangulate);
        }
        return mesh_surface_to_python(surface, path, k, m);
      },
      py::arg("path"), py::arg("size") = py::none(),
      "Reads a surface (.off .obj .stl .ply .poly .smesh, or the triangles of a .mesh .msh\n"
      ".vtu .vtk .inp) and meshes it as mesh() does; an unreadable or invalid file raises\n"
      "InputError with the CLI's message. triangulate=True splits polygon faces as\n"
      "`tetfront mesh --triangulate` does.");

  m.def(
      "optimize",
      [m](const py::object& points, const py::object& tets, const py::object& triangles,
          const py::object& regions, const py::kwargs& kwargs) {
        const MeshKeywords k = mesh_keywords(py::none(), kwargs);
        TetMesh mesh = tet_mesh_from_arrays(points, tets);
        if (!triangles.is_none())
          mesh.boundary = triangles_from_array(triangles, "triangles", mesh.points.size());
        if (!regions.is_none())
          mesh.tet_regions = labels_from_array(regions, "regions", mesh.tets.size());
        return optimize_to_python(std::move(mesh), k, m);
      },
      py::arg("points"), py::arg("tets"), py::arg("triangles") = py::none(),
      py::arg("regions") = py::none(),
      "Optimises another mesher's tet mesh as `tetfront optimize` does and returns\n"
      "(points, tets, report): its boundary triangles (`triangles`, else the faces of one\n"
      "tet) and their vertices are kept bit-exact and come first in `points`; interior\n"
      "vertices move, and some are removed or added. An invalid mesh raises InputError\n"
      "naming its first defect. regions: one integer label per tet (materials): the\n"
      "faces between two labels are kept, and each tet keeps its label; with\n"
      "return_regions=True the result is (points, tets, regions, report). options:\n"
      "optimize_passes, optimize_min_gain, threads, time_limit, certify, progress.");

  m.def(
      "read_surface",
      [](const std::string& path, bool orient, bool triangulate) {
        SurfaceMesh surface;
        {
          py::gil_scoped_release release;
          surface = read_surface(path, orient, triangulate);
        }
        return py::make_tuple(points_to_array(surface.points),
                              triangles_to_array(surface.triangles),
                              markers_to_array(surface.triangle_markers, surface.triangles.size()));
      },
      py::arg("path"), py::arg("orient") = false, py::arg("triangulate") = false,
      "Reads and validates a surface file as mesh_file() does and returns (points,\n"
      "triangles, markers): float64 (N, 3), int64 (M, 3), and int64 (M,), each triangle's\n"
      "boundary marker (its Medit reference, Gmsh physical group, OBJ group or STL solid;\n"
      "1 where the file has none). mesh(points, triangles) keeps these triangles as its\n"
      "boundary, so the markers are those of the mesh's boundary triangles too.");

  m.def(
      "quality",
      [](const py::object& points, const py::object& tets) {
        TetMesh mesh;
        mesh.points = points_from_array(points, "points");
        tets_or_p2_tets_from_array(tets, "tets", mesh);
        std::string json;
        {
          py::gil_scoped_release release;
          json = quality::to_json(quality::measure_quality(mesh));
        }
        return json_dict(json);
      },
      py::arg("points"), py::arg("tets"),
      "The quality report of any tet mesh as a dict, the JSON of `tetfront quality --json`;\n"
      "tets (T, 4), or (T, 10) 10-node tets in meshio's tetra10 order (measured by their corners).");

  m.def(
      "check",
      [](const py::object& points, const py::object& tets, const py::object& surface) {
        TetMesh mesh;
        mesh.points = points_from_array(points, "points");
        tets_or_p2_tets_from_array(tets, "tets", mesh);
        const bool with_surface = !surface.is_none();
        const SurfaceMesh boundary = with_surface ? surface_from_pair(surface) : SurfaceMesh();
        std::string json;
        {
          py::gil_scoped_release release;
          const CheckReport report = check_tet_mesh(mesh, with_surface ? &boundary : nullptr);
          json = check::report_json("arrays", report);
        }
        return json_dict(json);
      },
      py::arg("points"), py::arg("tets"), py::arg("surface") = py::none(), kCheckDoc);

  m.def(
      "plot_quality",
      [](const py::object& points, const py::object& tets, const std::string& title) {
        const TetMesh mesh = tet_mesh_from_arrays(points, tets);
        py::gil_scoped_release release;
        return plot::quality_histograms_svg(mesh, title);
      },
      py::arg("points"), py::arg("tets"), py::arg("title") = "mesh",
      "SVG text of the quality histograms (σ_min, ρ, η, V/μ, ℓ/μ), as `--plot`.");

  m.def(
      "plot_slice",
      [](const py::object& points, const py::object& tets, const std::string& plane,
         const std::string& measure, const std::string& title) {
        const TetMesh mesh = tet_mesh_from_arrays(points, tets);
        const auto colour_by = plot::measure_by_name(measure);
        if (!colour_by)
          throw py::value_error("measure needs sigma_min, rho or eta, not '" + measure + "'");
        const plot::SlicePlane slice_plane = plot::parse_slice_plane(plane);
        py::gil_scoped_release release;
        return plot::slice_svg(mesh, slice_plane, *colour_by, title);
      },
      py::arg("points"), py::arg("tets"), py::arg("plane"), py::arg("measure") = "sigma_min",
      py::arg("title") = "mesh",
      "SVG text of the section by plane 'AXIS=POS' (e.g. 'z=0.5'), as `--slice`.");
}
