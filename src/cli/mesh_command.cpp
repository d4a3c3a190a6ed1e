// tetfront mesh: read, validate, mesh, certify, write, report; tetfront
// optimize: read, check, optimise, certify, write, report; tetfront quality.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/report.h"
#include "io/read_surface.h"
#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "io/triangulate_polygons.h"
#include "io/validate_surface.h"
#include "optimize/boundary_first.h"
#include "plot/histogram_svg.h"
#include "plot/slice_svg.h"
#include "quality/quality_report.h"
#include "tetfront/tetfront.h"

namespace tetfront::cli {
namespace {

const int kOutputFailed = 6;

// Refuses (UsageError) a mesh path, given by `what`, of a format not written
// (at `order`: Medit's has no second-order tets).
void require_written_format(const std::string& what, const std::string& path, int order) {
  if (!io::is_written_mesh_extension(path))
    throw UsageError(what + " " + path + ": use .mesh, .msh, .vtu, .vtk, .node, .ele or .inp");
  if (order == 2 && io::is_medit_path(path))
    throw UsageError(what + " " + path + " with --order 2: " + io::kMeditSecondOrder);
}

// Writes `text` to a temporary file renamed onto `path`, so that no partial
// file is left. Throws std::runtime_error naming the path on failure.
void write_text_file(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

// The --plot and --slice pictures of `mesh`, headed by the file name of `source`.
void write_pictures(const TetMesh& mesh, const PictureArguments& pictures,
                    const std::string& source) {
  const std::string title = std::filesystem::path(source).filename().string();
  if (!pictures.histogram_svg.empty())
    write_text_file(pictures.histogram_svg, plot::quality_histograms_svg(mesh, title));
  for (const SliceRequest& slice : pictures.slices)
    write_text_file(slice.svg, plot::slice_svg(mesh, slice.plane, pictures.slice_measure, title));
}

// The report's line on what --orient did: how many triangles it reversed.
std::string orient_line(const io::Soup& soup, const SurfaceMesh& surface) {
  std::size_t reversed = 0;
  for (std::size_t f = 0; f < surface.triangles.size(); ++f) {
    const std::vector<long long>& read = soup.faces[f].vertices;
    reversed += surface.triangles[f][1] != read[1];
  }
  return "orient: " + std::to_string(reversed) + " of " +
         std::to_string(surface.triangles.size()) + " triangles reversed\n";
}

// The report's line on what --triangulate split.
std::string triangulate_line(const io::PolygonSplit& split) {
  return "triangulate: " + std::to_string(split.polygons) + " polygons split into " +
         std::to_string(split.triangles) + " triangles (" + std::to_string(split.not_planar) +
         " with corners off their plane)\n";
}

}  // namespace

int run_mesh(const std::vector<std::string>& raw) {
  const MeshArguments args = parse_mesh_arguments(raw);
  require_written_format("output", args.output, args.options.element_order);
  if (!args.partial.empty())
    require_written_format("--partial", args.partial, args.options.element_order);
  // read_surface, with the soup kept to tell what --orient reversed (after
  // --triangulate's split, its faces are the surface's triangles).
  io::Soup soup = io::read_soup(args.surface);
  const io::PolygonSplit split =
      args.triangulate ? io::triangulate_polygons(soup, args.surface) : io::PolygonSplit{};
  const SurfaceMesh surface = io::validate_soup(soup, args.surface, args.options.orient);
  const MeshResult result = mesh_surface(surface, args.options);
  const quality::QualityReport quality = quality::measure_quality(result.mesh);
  std::string report = format_mesh_report(args.surface, surface, result, quality);
  if (args.options.orient) report.insert(report.find('\n') + 1, orient_line(soup, surface));
  if (args.triangulate) report.insert(report.find('\n') + 1, triangulate_line(split));
  std::fputs(report.c_str(), stdout);
  try {
    if (!args.report_json.empty())
      write_text_file(args.report_json, mesh_report_json(result, quality) + "\n");
    // The pictures show the mesh that is written, the partial one included.
    if (result.status == Status::ok) {
      io::write_tet_mesh(result.mesh, args.output);
      write_pictures(result.mesh, args.pictures, args.surface);
    } else if (!result.converged && !args.partial.empty()) {
      io::write_tet_mesh(result.mesh, args.partial);
      write_pictures(result.mesh, args.pictures, args.surface);
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "tetfront: error: %s\n", e.what());
    return kOutputFailed;
  }
  const std::string partial = args.partial.empty()
                                  ? "; --partial FILE keeps what was built"
                                  : "; PARTIAL mesh written to " + args.partial;
  const std::string where = describe_front_left(result);
  if (result.status == Status::not_converged && result.time_limit_reached)
    std::fprintf(stderr,
                 "tetfront: error: time limit of %g s reached with %d front faces left "
                 "(restart %d) in %s; no mesh written%s\n",
                 args.options.time_limit, result.front_faces_left, result.restarts,
                 where.c_str(), partial.c_str());
  else if (result.status == Status::not_converged)
    std::fprintf(stderr,
                 "tetfront: error: convergence deficiency: %d front faces left after %d "
                 "restarts, in %s; no mesh written%s\n",
                 result.front_faces_left, result.restarts, where.c_str(), partial.c_str());
  if (result.status == Status::certificate_failed)
    std::fprintf(stderr, "tetfront: error: certificate failed (a bug); no mesh written\n");
  return int(result.status);
}

int run_optimize(const std::vector<std::string>& raw) {
  const OptimizeArguments args = parse_optimize_arguments(raw);
  require_written_format("output", args.output, args.options.element_order);
  TetMesh given = io::read_checkable_mesh(args.mesh);
  if (is_second_order(given))
    throw InputError(args.mesh + ": error: a second-order mesh; optimise its linear mesh, then "
                     "--order 2 adds the edge nodes");
  const int added = optimize::prepare_to_optimize(given, args.mesh, args.overlap);
  const MeshResult result = optimize_tet_mesh(given, args.options);
  const quality::QualityReport quality = quality::measure_quality(result.mesh);
  std::string report = format_optimize_report(args.mesh, given, result, quality);
  if (added > 0)  // (a file without triangles has its boundary rebuilt by the reader)
    report.insert(report.find('\n') + 1,
                  "boundary: " + std::to_string(added) +
                      " faces of one tet that the file's triangles lack were added" +
                      (given.boundary_markers.empty() ? "" : " (marker 0)") + "\n");
  std::fputs(report.c_str(), stdout);
  try {
    if (!args.report_json.empty())
      write_text_file(args.report_json, optimize_report_json(result, quality) + "\n");
    if (result.status == Status::ok) {
      io::write_tet_mesh(result.mesh, args.output);
      write_pictures(result.mesh, args.pictures, args.mesh);
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "tetfront: error: %s\n", e.what());
    return kOutputFailed;
  }
  if (result.status == Status::certificate_failed)
    std::fprintf(stderr, "tetfront: error: certificate failed (a bug); no mesh written\n");
  return int(result.status);
}

int run_quality(const std::vector<std::string>& raw) {
  const QualityArguments args = parse_quality_arguments(raw);
  const TetMesh mesh = io::read_checkable_mesh(args.mesh);  // every format check reads
  const quality::QualityReport report = quality::measure_quality(mesh);
  std::fputs((args.json ? quality::to_json(report) + "\n" : quality::format_table(report)).c_str(),
             stdout);
  try {
    write_pictures(mesh, args.pictures, args.mesh);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "tetfront: error: %s\n", e.what());
    return kOutputFailed;
  }
  return 0;
}

}  // namespace tetfront::cli
