// Sizes of the pictures for the plot tests: the size an SVG declares and
// the size of a PNG rendered from it.
#pragma once
#include <catch2/catch.hpp>
#include <cstdint>
#include <regex>
#include <string>
#include <utility>

namespace tetfront_test {

// The width and height an SVG declares on its root element.
inline std::pair<int, int> svg_size(const std::string& svg) {
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("<svg [^>]*width=\"(\\d+)\" height=\"(\\d+)\"")));
  return {std::stoi(m[1]), std::stoi(m[2])};
}

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16 and 20).
inline std::pair<int, int> png_size(const std::string& png) {
  REQUIRE(png.size() > 24);
  REQUIRE(png.compare(1, 3, "PNG") == 0);
  REQUIRE(png.compare(12, 4, "IHDR") == 0);
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return int(v);
  };
  return {be32(16), be32(20)};
}

}  // namespace tetfront_test
