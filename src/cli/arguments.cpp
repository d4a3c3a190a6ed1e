#include "cli/arguments.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace tetfront::cli {

const char* const kUsage =
    "usage:\n"
    "  tetfront mesh SURFACE -o MESH [-s H] [--uniform | --graded] [--gradation G]\n"
    "                [--orient] [--triangulate] [--no-certify]\n"
    "                [--optimize-passes N] [--optimize-min-gain G] [--no-optimize]\n"
    "                [--time-limit SECONDS] [--threads N] [--order 1|2]\n"
    "                [--report FILE.json] [--partial FILE] [--quiet] [PICTURES]\n"
    "  tetfront optimize MESH -o MESH [--optimize-passes N] [--optimize-min-gain G]\n"
    "                [--no-certify] [--no-overlap] [--time-limit SECONDS] [--threads N]\n"
    "                [--order 1|2] [--report FILE.json] [--quiet] [PICTURES]\n"
    "  tetfront quality MESH [--json] [PICTURES]\n"
    "  tetfront check MESH [--surface SURFACE] [--json] [--mark BAD.vtu]\n"
    "                 [--no-overlap] [--timing]\n"
    "  tetfront check SURFACE [--json]\n"
    "  tetfront --help | --version\n"
    "PICTURES: --plot FILE.svg               histograms of sigma_min, rho, eta, V, l\n"
    "          --slice AXIS=POS FILE.svg     section by the plane AXIS=POS (x, y, z);\n"
    "                                        repeatable\n"
    "          --slice-measure M             colour of the sections: sigma_min\n"
    "                                        (default), rho or eta\n"
    "SURFACE: .off .obj .stl .ply .poly .smesh (TetGen), or (mesh only) the triangles of\n"
    "         a .mesh .msh .vtu .vtk .inp\n"
    "MESH: .mesh (Medit) .msh (Gmsh 4.1) .vtu (VTK) .vtk (VTK legacy)\n"
    "      .node/.ele (TetGen: writes .node, .ele and .face), .inp (Abaqus, CalculiX)\n"
    "      --order 2: 10-node tets, written and read in all of these but .mesh\n"
    "exit codes: 0 ok, 2 usage, 3 invalid input, 4 not converged,\n"
    "            5 certificate failed, 6 output not written;\n"
    "check: 0 valid, 1 defects found, 2 usage, 3 unreadable or malformed file\n";

namespace {

class ArgumentReader {
 public:
  explicit ArgumentReader(const std::vector<std::string>& args) : args_(args) {}
  bool done() const { return next_ >= args_.size(); }
  const std::string& take() { return args_[next_++]; }
  const std::string& value_of(const std::string& flag) {
    if (done()) throw UsageError(flag + " needs a value");
    return take();
  }

 private:
  const std::vector<std::string>& args_;
  std::size_t next_ = 0;
};

// Whether all of `text` reads as a number (into value).
bool read_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

double positive_number(const std::string& flag, const std::string& text) {
  double value = 0;
  if (!read_number(text, value) || !std::isfinite(value) || value <= 0)
    throw UsageError(flag + " needs a positive number, not '" + text + "'");
  return value;
}

// A number in [0, 1].
double fraction(const std::string& flag, const std::string& text) {
  double value = 0;
  if (!read_number(text, value) || !(value >= 0 && value <= 1))
    throw UsageError(flag + " needs a number in [0, 1], not '" + text + "'");
  return value;
}

int count(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || value < 0 || value > 1000000)
    throw UsageError(flag + " needs a whole number in [0, 1000000], not '" + text + "'");
  return int(value);
}

void set_positional(std::string& slot, const std::string& arg, const char* what) {
  if (!arg.empty() && arg[0] == '-') throw UsageError("unknown option " + arg);
  if (!slot.empty()) throw UsageError(std::string("more than one ") + what + ": " + arg);
  slot = arg;
}

const std::string& svg_file(const std::string& flag, const std::string& path) {
  const std::string suffix = ".svg";
  if (path.size() <= suffix.size() || path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw UsageError(flag + " needs a .svg file, not '" + path + "'");
  return path;
}

// Takes the picture option `flag` and its values; false if `flag` is none.
bool take_picture_option(const std::string& flag, ArgumentReader& r, PictureArguments& p) {
  if (flag == "--plot") {
    p.histogram_svg = svg_file(flag, r.value_of(flag));
  } else if (flag == "--slice") {
    const std::string& plane_text = r.value_of(flag);
    SliceRequest slice;
    try {
      slice.plane = plot::parse_slice_plane(plane_text);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--slice: ") + e.what());
    }
    slice.svg = svg_file(flag, r.value_of(flag));
    p.slices.push_back(slice);
  } else if (flag == "--slice-measure") {
    const std::string& name = r.value_of(flag);
    const auto measure = plot::measure_by_name(name);
    if (!measure) throw UsageError("--slice-measure needs sigma_min, rho or eta, not '" + name + "'");
    p.slice_measure = *measure;
  } else {
    return false;
  }
  return true;
}

// Takes an option that mesh and optimize share (the optimisation, the run,
// the report); false if `flag` is none of them.
bool take_run_option(const std::string& flag, ArgumentReader& r, Options& o,
                     std::string& report_json, bool& quiet) {
  if (flag == "--no-certify") o.certify = false;
  else if (flag == "--optimize-passes") o.optimize_passes = count(flag, r.value_of(flag));
  else if (flag == "--optimize-min-gain") o.optimize_min_gain = fraction(flag, r.value_of(flag));
  else if (flag == "--time-limit") o.time_limit = positive_number(flag, r.value_of(flag));
  else if (flag == "--threads") o.threads = count(flag, r.value_of(flag));
  else if (flag == "--order") {
    const std::string& order = r.value_of(flag);
    if (order != "1" && order != "2") throw UsageError("--order needs 1 or 2, not '" + order + "'");
    o.element_order = order == "1" ? 1 : 2;
  }
  else if (flag == "--report") report_json = r.value_of(flag);
  else if (flag == "--quiet" || flag == "-q") quiet = true;
  else return false;
  return true;
}

}  // namespace

MeshArguments parse_mesh_arguments(const std::vector<std::string>& args) {
  MeshArguments m;
  ArgumentReader r(args);
  while (!r.done()) {
    const std::string& a = r.take();
    if (a == "-o" || a == "--output") m.output = r.value_of(a);
    else if (a == "-s" || a == "--size") m.options.size = positive_number(a, r.value_of(a));
    else if (a == "--orient") m.options.orient = true;
    else if (a == "--triangulate") m.triangulate = true;
    else if (a == "--no-optimize") m.options.optimize = false;
    else if (a == "--uniform") m.options.size_mode = SizeMode::uniform;
    else if (a == "--graded") m.options.size_mode = SizeMode::graded;
    else if (a == "--gradation") {
      m.options.gradation = positive_number(a, r.value_of(a));
      if (m.options.gradation < 1.0) throw UsageError("--gradation needs a number >= 1");
    }
    else if (a == "--partial") m.partial = r.value_of(a);
    else if (take_run_option(a, r, m.options, m.report_json, m.quiet)) continue;
    else if (take_picture_option(a, r, m.pictures)) continue;
    else set_positional(m.surface, a, "surface");
  }
  if (m.surface.empty()) throw UsageError("mesh: no SURFACE given");
  if (m.output.empty()) throw UsageError("mesh: no output given (-o MESH)");
  m.options.progress = !m.quiet;
  return m;
}

OptimizeArguments parse_optimize_arguments(const std::vector<std::string>& args) {
  OptimizeArguments o;
  ArgumentReader r(args);
  while (!r.done()) {
    const std::string& a = r.take();
    if (a == "-o" || a == "--output") o.output = r.value_of(a);
    else if (a == "--no-overlap") o.overlap = false;
    else if (take_run_option(a, r, o.options, o.report_json, o.quiet)) continue;
    else if (take_picture_option(a, r, o.pictures)) continue;
    else set_positional(o.mesh, a, "mesh");
  }
  if (o.mesh.empty()) throw UsageError("optimize: no MESH given");
  if (o.output.empty()) throw UsageError("optimize: no output given (-o MESH)");
  o.options.progress = !o.quiet;
  return o;
}

QualityArguments parse_quality_arguments(const std::vector<std::string>& args) {
  QualityArguments q;
  ArgumentReader r(args);
  while (!r.done()) {
    const std::string& a = r.take();
    if (a == "--json") q.json = true;
    else if (take_picture_option(a, r, q.pictures)) continue;
    else set_positional(q.mesh, a, "mesh");
  }
  if (q.mesh.empty()) throw UsageError("quality: no MESH given");
  return q;
}

}  // namespace tetfront::cli
