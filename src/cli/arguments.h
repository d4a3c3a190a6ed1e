// Command-line parsing of the tetfront CLI. Errors throw UsageError (exit 2).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/quality_samples.h"
#include "plot/slice_svg.h"
#include "tetfront/options.h"

namespace tetfront::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// --slice AXIS=POS FILE.svg
struct SliceRequest {
  plot::SlicePlane plane;
  std::string svg;
};

// The pictures of a mesh, for both commands.
struct PictureArguments {
  std::string histogram_svg;                          // --plot FILE.svg
  std::vector<SliceRequest> slices;                   // --slice AXIS=POS FILE.svg, repeatable
  plot::Measure slice_measure = plot::Measure::sigma_min;  // --slice-measure NAME
};

struct MeshArguments {
  std::string surface;      // SURFACE
  std::string output;       // -o MESH
  std::string report_json;  // --report FILE.json
  std::string partial;      // --partial FILE
  bool quiet = false;       // --quiet
  bool triangulate = false; // --triangulate: polygon faces split (io/triangulate_polygons.h)
  Options options;
  PictureArguments pictures;
};

struct OptimizeArguments {
  std::string mesh;         // MESH
  std::string output;       // -o MESH
  std::string report_json;  // --report FILE.json
  bool quiet = false;       // --quiet
  bool overlap = true;      // --no-overlap: the input check skips the overlap tests
  Options options;          // its optimisation, threads, time-limit and certify fields
  PictureArguments pictures;
};

struct QualityArguments {
  std::string mesh;
  bool json = false;
  PictureArguments pictures;
};

MeshArguments parse_mesh_arguments(const std::vector<std::string>& args);
QualityArguments parse_quality_arguments(const std::vector<std::string>& args);
OptimizeArguments parse_optimize_arguments(const std::vector<std::string>& args);

extern const char* const kUsage;

}  // namespace tetfront::cli
