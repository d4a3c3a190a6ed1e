// Helpers shared by the tests: scratch directories, files, and running the
// CLI as a child process.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_paths.h"

namespace tetfront_test {

namespace fs = std::filesystem;

// A fresh directory, removed afterwards.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag = "t") {
    static int serial = 0;
    path = fs::temp_directory_path() / ("tetfront_test_" + tag + "_" + std::to_string(getpid()) +
                                        "_" + std::to_string(serial++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;  // cleanup only: a failure here must not mask the test's result
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

// The regular files of `dir` but READMEs, sorted.
inline std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() != ".md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::string shell_quoted(const std::string& arg) {
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Run {
  int exit_code = -1;
  std::string out, err;
};

// Runs the CLI with `args`; stdout and stderr go to files in `scratch`
// (a directory other than the one whose contents a test inspects). With
// timeout_seconds > 0 a longer run is killed (exit code 124, timeout(1)),
// so that a hang fails the test at once instead of at the ctest timeout.
inline Run run_cli(const std::vector<std::string>& args, const TempDir& scratch,
                   int timeout_seconds = 0) {
  static int serial = 0;
  const std::string out = scratch.file("stdout" + std::to_string(serial));
  const std::string err = scratch.file("stderr" + std::to_string(serial++));
  std::string command = shell_quoted(cli_path());
  if (timeout_seconds > 0) command = "timeout " + std::to_string(timeout_seconds) + " " + command;
  for (const std::string& a : args) command += " " + shell_quoted(a);
  command += " > " + shell_quoted(out) + " 2> " + shell_quoted(err) + " < /dev/null";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

}  // namespace tetfront_test
