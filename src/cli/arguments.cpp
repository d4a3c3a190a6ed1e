#include "cli/arguments.h"

#include <cmath>
#include <cstdlib>

namespace tetfront::cli {

const char* const kUsage =
    "usage:\n"
    "  tetfront mesh SURFACE -o MESH [-s H] [--orient] [--no-certify]\n"
    "                [--optimize-passes N] [--no-optimize]\n"
    "                [--report FILE.json] [--partial FILE] [--quiet]\n"
    "  tetfront quality MESH [--json]\n"
    "  tetfront check MESH [--surface SURFACE] [--json] [--mark BAD.vtu]\n"
    "                 [--no-overlap] [--timing]\n"
    "  tetfront check SURFACE [--json]\n"
    "  tetfront --help | --version\n"
    "SURFACE: .off .obj .stl .ply; MESH: .mesh (Medit) .msh (Gmsh 4.1) .vtu (VTK)\n"
    "exit codes: 0 ok, 2 usage, 3 invalid input, 4 not converged,\n"
    "            5 certificate failed, 6 output not written;\n"
    "check: 0 valid, 1 defects found, 2 usage, 3 unreadable or malformed file;\n"
    "       MESH also .vtk (legacy) and TetGen .node/.ele\n";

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

double positive_number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || value <= 0)
    throw UsageError(flag + " needs a positive number, not '" + text + "'");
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

}  // namespace

MeshArguments parse_mesh_arguments(const std::vector<std::string>& args) {
  MeshArguments m;
  ArgumentReader r(args);
  while (!r.done()) {
    const std::string& a = r.take();
    if (a == "-o" || a == "--output") m.output = r.value_of(a);
    else if (a == "-s" || a == "--size") m.options.size = positive_number(a, r.value_of(a));
    else if (a == "--orient") m.options.orient = true;
    else if (a == "--no-certify") m.options.certify = false;
    else if (a == "--no-optimize") m.options.optimize = false;
    else if (a == "--optimize-passes") m.options.optimize_passes = count(a, r.value_of(a));
    else if (a == "--report") m.report_json = r.value_of(a);
    else if (a == "--partial") m.partial = r.value_of(a);
    else if (a == "--quiet" || a == "-q") m.quiet = true;
    else set_positional(m.surface, a, "surface");
  }
  if (m.surface.empty()) throw UsageError("mesh: no SURFACE given");
  if (m.output.empty()) throw UsageError("mesh: no output given (-o MESH)");
  m.options.progress = !m.quiet;
  return m;
}

QualityArguments parse_quality_arguments(const std::vector<std::string>& args) {
  QualityArguments q;
  ArgumentReader r(args);
  while (!r.done()) {
    const std::string& a = r.take();
    if (a == "--json") q.json = true;
    else set_positional(q.mesh, a, "mesh");
  }
  if (q.mesh.empty()) throw UsageError("quality: no MESH given");
  return q;
}

}  // namespace tetfront::cli
