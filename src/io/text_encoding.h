// A UTF-8 byte order mark, as Windows editors write before text, is not
// part of any of the text formats read here: the readers skip it (line 1
// stays line 1). Unskipped, an OBJ's first vertex line would be an unknown
// record, silently dropped, and a Medit keyword would be unknown.
#pragma once
#include <string_view>

namespace tetfront::io {

inline std::string_view without_utf8_bom(std::string_view bytes) {
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  return bytes.substr(0, kUtf8Bom.size()) == kUtf8Bom ? bytes.substr(kUtf8Bom.size()) : bytes;
}

}  // namespace tetfront::io
