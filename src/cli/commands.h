// The CLI's subcommands; each returns the process exit code.
#pragma once
#include <string>
#include <vector>

namespace tetfront::cli {

int run_mesh(const std::vector<std::string>& args);
int run_quality(const std::vector<std::string>& args);
int run_optimize(const std::vector<std::string>& args);
int run_check(const std::vector<std::string>& args);

}  // namespace tetfront::cli
