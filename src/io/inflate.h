// zlib streams (RFC 1950 around RFC 1951's deflate), decoded without zlib:
// the compressed .vtu blocks that ParaView and meshio write by default
// (compressor="vtkZLibDataCompressor"). Stored, fixed and dynamic Huffman
// blocks; the Adler-32 checksum is verified.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tetfront::io {

// What is wrong with a stream, e.g. "invalid distance too far back".
struct InflateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bytes of the zlib stream `in`, which must decode to exactly
// `expected_size` bytes (a stream that would write more stops there with an
// error, so a bad size cannot exhaust memory). Throws InflateError.
std::string zlib_inflate(std::string_view in, std::size_t expected_size);

}  // namespace tetfront::io
