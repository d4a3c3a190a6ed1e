// Paths of the test data, set by tests/CMakeLists.txt.
#pragma once
#include <filesystem>
#include <string>

namespace tetfront_test {

inline std::string data_path(const std::string& name) {
  return std::string(TETFRONT_DATA_DIR) + "/" + name;
}

// ../shared/data beside the clone, or "" when this clone has none.
inline std::string shared_data_dir() {
  std::string dir = std::string(TETFRONT_SHARED_DIR) + "/data";
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

inline std::string cli_path() { return TETFRONT_CLI; }

}  // namespace tetfront_test
