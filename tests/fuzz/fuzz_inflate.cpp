// libFuzzer target for zlib_inflate (io/inflate.h), the decoder of
// compressed .vtu blocks. The input's first two bytes are the size the
// container promises (little-endian), the rest the zlib stream. Expected:
// the bytes, of exactly that size, or an InflateError with a message. A
// finding is anything else: a crash, a sanitizer report, another exception,
// an empty message, or output of another size.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "io/inflate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t expected = std::size_t(data[0]) | std::size_t(data[1]) << 8;
  const std::string_view stream(reinterpret_cast<const char*>(data) + 2, size - 2);
  try {
    if (tetfront::io::zlib_inflate(stream, expected).size() != expected) std::abort();
  } catch (const tetfront::io::InflateError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
