#include "io/read_whole_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "tetfront/result.h"

namespace tetfront::io {

bool read_whole_file(const std::string& path, std::string& bytes, std::string& why) {
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) {
    why = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  char chunk[1 << 16];
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) bytes.append(chunk, got);
  const bool failed = std::ferror(file);
  const int error = errno;
  std::fclose(file);
  if (failed) why = std::string("cannot read: ") + std::strerror(error);
  return !failed;
}

std::string read_whole_file(const std::string& path) {
  std::string bytes, why;
  if (!read_whole_file(path, bytes, why)) throw InputError(path + ": error: " + why);
  return bytes;
}

}  // namespace tetfront::io
