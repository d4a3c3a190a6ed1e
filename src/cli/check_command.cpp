// tetfront check: validate a tet mesh (optionally against its surface) or a
// triangle surface, and print what is wrong.
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "check/mark_vtu.h"
#include "check/report_json.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "io/read_surface.h"
#include "io/read_tet_formats.h"
#include "tetfront/check.h"
#include "tetfront/tetfront.h"

namespace tetfront::cli {
namespace {

const int kDefectsFound = 1;
const int kOutputFailed = 6;

struct CheckArguments {
  std::string input;    // MESH or SURFACE
  std::string surface;  // --surface SURFACE
  std::string mark;     // --mark BAD.vtu
  bool json = false;
  bool overlap = true;   // --no-overlap skips the box-pair contact tests
  bool timing = false;   // --timing prints the read and check seconds on stderr
};

CheckArguments parse_check_arguments(const std::vector<std::string>& args) {
  CheckArguments c;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--json") c.json = true;
    else if (a == "--surface") c.surface = value();
    else if (a == "--no-overlap") c.overlap = false;
    else if (a == "--timing") c.timing = true;
    else if (a == "--mark") c.mark = value();
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (!c.input.empty()) throw UsageError("check: more than one input: " + a);
    else c.input = a;
  }
  if (c.input.empty()) throw UsageError("check: no MESH or SURFACE given");
  const bool mesh = io::is_checkable_mesh(c.input);
  if (!mesh && (!c.surface.empty() || !c.mark.empty()))
    throw UsageError("check: --surface and --mark need a tet mesh (.mesh .msh .vtu .vtk .node .ele)");
  return c;
}

std::string human(const std::string& input, const CheckReport& report) {
  std::string out = "tetfront check: " + input + "\n";
  for (const Figure& f : report.figures) out += "  " + f.key + ": " + f.text + "\n";
  long long total = 0;
  int classes = 0;
  for (const DefectClass& c : report.defects) {
    char line[32];
    std::snprintf(line, sizeof line, "  %-4s %8lld  ", c.count ? "FAIL" : "ok", c.count);
    out += line + c.title + "\n";
    for (const Offender& o : c.first) out += "         " + o.text + "\n";
    if (c.count > static_cast<long long>(c.first.size()))
      out += "         ... " + std::to_string(c.count - c.first.size()) + " more\n";
    total += c.count;
    classes += c.count > 0;
  }
  out += report.valid() ? "verdict: valid\n"
                        : "verdict: INVALID: " + std::to_string(total) + " defects in " +
                              std::to_string(classes) + " classes\n";
  return out;
}

SurfaceSoup soup_for_check(const io::Soup& soup) {
  SurfaceSoup out;
  out.points = soup.points;
  out.faces.reserve(soup.faces.size());
  for (const io::SoupFace& f : soup.faces) out.faces.push_back(f.vertices);
  for (const io::SoupHole& h : soup.holes) out.holes.push_back({h.point, h.number, h.line});
  for (const io::SoupRegion& r : soup.regions) out.region_points.push_back({r.point, r.number, r.line});
  return out;
}

}  // namespace

int run_check(const std::vector<std::string>& raw) {
  const CheckArguments args = parse_check_arguments(raw);
  CheckReport report;
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  if (io::is_checkable_mesh(args.input)) {
    const auto read_start = Clock::now();
    const TetMesh mesh = io::read_checkable_mesh(args.input);
    const SurfaceMesh surface = args.surface.empty() ? SurfaceMesh() : read_surface(args.surface);
    const double read_seconds = seconds_since(read_start);
    const auto check_start = Clock::now();
    TetCheckOptions options;
    options.overlap = args.overlap;
    report = check_tet_mesh(mesh, args.surface.empty() ? nullptr : &surface, options);
    if (args.timing) {
      std::fprintf(stderr, "timing: tets %zu read_seconds %.3f check_seconds %.3f\n", mesh.tets.size(),
                   read_seconds, seconds_since(check_start));
      std::string phases = "timing phases:";
      for (const auto& [name, seconds] : report.phase_seconds) phases += " " + name + " " + std::to_string(seconds);
      std::fprintf(stderr, "%s\n", phases.c_str());
    }
    if (!args.mark.empty()) {
      try {
        check::write_mark_vtu(mesh, report, args.mark);
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "tetfront: error: %s\n", e.what());
        return kOutputFailed;
      }
    }
  } else {
    report = check_surface(soup_for_check(io::read_soup(args.input)));
  }
  std::fputs((args.json ? check::report_json(args.input, report) : human(args.input, report)).c_str(), stdout);
  return report.valid() ? 0 : kDefectsFound;
}

}  // namespace tetfront::cli
