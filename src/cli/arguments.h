// Command-line parsing of the tetfront CLI. Errors throw UsageError (exit 2).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "tetfront/options.h"

namespace tetfront::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MeshArguments {
  std::string surface;      // SURFACE
  std::string output;       // -o MESH
  std::string report_json;  // --report FILE.json
  std::string partial;      // --partial FILE
  bool quiet = false;       // --quiet
  Options options;
};

struct QualityArguments {
  std::string mesh;
  bool json = false;
};

MeshArguments parse_mesh_arguments(const std::vector<std::string>& args);
QualityArguments parse_quality_arguments(const std::vector<std::string>& args);

extern const char* const kUsage;

}  // namespace tetfront::cli
