// Hand-written readers, so that every file error names its line.
#include "io/read_surface.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <unordered_map>

#include "io/read_tet_formats.h"
#include "io/read_whole_file.h"
#include "io/text_encoding.h"
#include "io/tet_mesh_io.h"
#include "tetfront/result.h"

namespace tetfront::io {

void throw_input_error(const std::string& name, int line, const std::string& what) {
  const std::string where = line > 0 ? name + ":" + std::to_string(line) : name;
  throw InputError(where + ": error: " + what);
}

namespace {

// ---------------------------------------------------------------- basics --

// The place a message points at.
struct Where {
  const std::string& name;
  int line;
};

[[noreturn]] void fail(const Where& where, const std::string& what) {
  throw_input_error(where.name, where.line, what);
}

// A token for a message: at most 32 bytes, unprintable bytes as '?'.
std::string quoted(std::string_view token) {
  std::string s;
  for (char c : token.substr(0, 32)) s += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (token.size() > 32) s += "...";
  return "'" + s + "'";
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// from_chars accepts no leading '+'; text formats may write one.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  return token;
}

bool parse_integer(std::string_view token, long long& value) {
  token = without_plus(token);
  const char* end = token.data() + token.size();
  auto [p, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && p == end;
}

bool is_number(std::string_view token) {
  token = without_plus(token);
  double value;
  const char* end = token.data() + token.size();
  auto [p, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && p == end;
}

// The double the decimal text denotes, correctly rounded (bit-exact).
double parse_coordinate(std::string_view token, const Where& where) {
  token = without_plus(token);
  double value = 0;
  const char* end = token.data() + token.size();
  auto [p, ec] = std::from_chars(token.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    fail(where, "number " + quoted(token) + " is outside the range of double");
  if (ec != std::errc() || p != end) fail(where, "bad number " + quoted(token));
  return value;
}

std::string str(long long n) { return std::to_string(n); }

// ----------------------------------------------------------- LineReader --

// Splits text into lines of whitespace-separated tokens, skipping lines
// without tokens. With hash_comments, '#' starts a comment to the line end.
// Control bytes other than whitespace mean the file is binary.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& name, const char* format,
             bool hash_comments, std::size_t start = 0, int first_line = 1)
      : text_(text), name_(name), format_(format), hash_comments_(hash_comments),
        pos_(start), next_line_(first_line), line_(first_line - 1) {}

  // Advances to the next line with tokens; false at the end of the text.
  bool next() {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      terminated_ = end != std::string_view::npos;
      if (!terminated_) end = text_.size();
      line_ = next_line_++;
      split(text_.substr(pos_, end - pos_));
      pos_ = terminated_ ? end + 1 : end;
      if (!tokens_.empty()) return true;
    }
    tokens_.clear();
    return false;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  int line() const { return line_; }
  Where where() const { return {name_, line_}; }
  const std::string& name() const { return name_; }
  std::size_t offset() const { return pos_; }  // just after the current line
  // The current line is the file's last and has no newline: a cut file.
  bool cut_short() const { return pos_ >= text_.size() && !terminated_; }

 private:
  void split(std::string_view line) {
    for (unsigned char c : line)
      if ((c < 0x20 && !is_space(c)) || c == 0x7f) fail_binary(c);
    if (hash_comments_) line = line.substr(0, line.find('#'));
    tokens_.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      if (is_space(line[i])) { ++i; continue; }
      std::size_t j = i;
      while (j < line.size() && !is_space(line[j])) ++j;
      tokens_.push_back(line.substr(i, j - i));
      i = j;
    }
  }
  [[noreturn]] void fail_binary(unsigned char c) const {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", c);
    fail(where(), std::string("not a text ") + format_ + " file (binary byte " + hex + ")");
  }
  static bool is_space(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }

  std::string_view text_;
  const std::string& name_;
  const char* format_;
  bool hash_comments_;
  std::size_t pos_;
  int next_line_;
  int line_;
  bool terminated_ = true;
  std::vector<std::string_view> tokens_;
};

// The tokens of a LineReader as one stream (for ASCII STL).
class TokenStream {
 public:
  explicit TokenStream(LineReader& reader) : reader_(reader) {}

  bool next(std::string_view& token) {
    while (index_ >= reader_.tokens().size()) {
      if (!reader_.next()) return false;
      index_ = 0;
    }
    token = reader_.tokens()[index_++];
    return true;
  }
  // The next token; the end of the file here means it was cut.
  std::string_view require(const char* expected) {
    std::string_view token;
    if (!next(token))
      fail(where(), std::string("unexpected end of file (truncated): expected '") + expected + "'");
    return token;
  }
  void expect(const char* keyword) {
    std::string_view token = require(keyword);
    if (!iequals(token, keyword))
      fail(where(), std::string("expected '") + keyword + "', got " + quoted(token));
  }
  void skip_line() { index_ = reader_.tokens().size(); }
  int line() const { return reader_.line(); }
  Where where() const { return reader_.where(); }

 private:
  LineReader& reader_;
  std::size_t index_ = 0;
};

void add_point(Soup& soup, const Point3& p, int line) {
  soup.points.push_back(p);
  soup.point_lines.push_back(line);
}

// Capacity to reserve for `count` records of at least `min_bytes` bytes each
// in `available` bytes: never trust a header count for an allocation.
std::size_t capped(long long count, std::size_t available, std::size_t min_bytes) {
  return static_cast<std::size_t>(
      std::min<long long>(std::max(count, 0LL), static_cast<long long>(available / min_bytes)));
}

// ------------------------------------------------------------------ OFF --

// "[ST][C][N]OFF": which optional vertex fields the file has.
struct OffKind {
  bool texture = false, color = false, normal = false;
};

struct OffCounts {
  long long vertices = 0, faces = 0;
};

OffKind read_off_keyword(const LineReader& r) {
  std::string_view keyword = r.tokens()[0];
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    fail(r.where(), "not an OFF file: missing OFF header keyword (first token is " +
                        quoted(keyword) + ")");
  OffKind kind;
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.substr(0, 2) == "ST") { kind.texture = true; prefix.remove_prefix(2); }
  if (prefix.substr(0, 1) == "C") { kind.color = true; prefix.remove_prefix(1); }
  if (prefix.substr(0, 1) == "N") { kind.normal = true; prefix.remove_prefix(1); }
  if (!prefix.empty())
    fail(r.where(), "unsupported OFF variant " + quoted(keyword) + " (only [ST][C][N]OFF)");
  return kind;
}

// The counts follow the keyword on its line ("OFF 8 12 0") or on the next.
OffCounts read_off_counts(LineReader& r) {
  std::size_t first = 1;
  if (r.tokens().size() == 1) {
    if (!r.next()) fail(r.where(), "unexpected end of file (truncated): no counts after OFF");
    first = 0;
  }
  const auto& t = r.tokens();
  if (iequals(t[first], "BINARY")) fail(r.where(), "binary OFF is not supported");
  OffCounts counts;
  long long edges = 0;
  const std::size_t n = t.size() - first;
  if ((n != 2 && n != 3) || !parse_integer(t[first], counts.vertices) ||
      !parse_integer(t[first + 1], counts.faces) || (n == 3 && !parse_integer(t[first + 2], edges)))
    fail(r.where(), "bad OFF header: expected 'vertices faces edges' counts");
  if (counts.vertices < 0 || counts.faces < 0 || edges < 0)
    fail(r.where(), "bad OFF header: negative count");
  if (counts.vertices > INT_MAX || counts.faces > INT_MAX)
    fail(r.where(), "header count too large (more than 2^31-1)");
  return counts;
}

// Values on a vertex line: x y z [normal] [RGB or RGBA colour] [texture].
std::size_t off_vertex_base_size(const OffKind& kind) {
  return 3 + (kind.normal ? 3 : 0) + (kind.texture ? 2 : 0);
}

bool off_vertex_size_ok(const OffKind& kind, std::size_t n) {
  const std::size_t base = off_vertex_base_size(kind);
  return kind.color ? (n == base + 3 || n == base + 4) : n == base;
}

std::string off_vertex_sizes(const OffKind& kind) {
  const std::size_t base = off_vertex_base_size(kind);
  return kind.color ? str(base + 3) + " or " + str(base + 4) : str(base);
}

// "n i1 ... in": what a face line read in place of a vertex looks like.
bool looks_like_off_face(const std::vector<std::string_view>& t) {
  long long n = 0, index = 0;
  if (!parse_integer(t[0], n) || n < 3 || n > static_cast<long long>(t.size()) - 1) return false;
  for (long long k = 1; k <= n; ++k)
    if (!parse_integer(t[k], index)) return false;
  return true;
}

void read_off_vertex(const LineReader& r, const OffKind& kind, const OffCounts& counts,
                     Soup& soup) {
  const auto& t = r.tokens();
  const std::size_t i = soup.points.size();
  if (!off_vertex_size_ok(kind, t.size())) {
    if (r.cut_short()) fail(r.where(), "unexpected end of file (truncated) in vertex " + str(i));
    if (looks_like_off_face(t))
      fail(r.where(), "header count mismatch: header declares " + str(counts.vertices) +
                          " vertices but the file has only " + str(i) + " (this line is a face)");
    fail(r.where(), "vertex " + str(i) + " has " + str(t.size()) + " values, expected " +
                        off_vertex_sizes(kind));
  }
  add_point(soup, {parse_coordinate(t[0], r.where()), parse_coordinate(t[1], r.where()),
                   parse_coordinate(t[2], r.where())},
            r.line());
}

void read_off_face(const LineReader& r, const OffCounts& counts, Soup& soup) {
  const auto& t = r.tokens();
  const std::size_t f = soup.faces.size();
  long long n = 0;
  if (!parse_integer(t[0], n) || n < 0) {
    if (t.size() == 3 && is_number(t[0]) && is_number(t[1]) && is_number(t[2]))
      fail(r.where(), "header count mismatch: header declares " + str(counts.vertices) +
                          " vertices but the file has more (face " + str(f) +
                          " expected, this line is a vertex)");
    fail(r.where(), "face " + str(f) + ": expected its vertex count, got " + quoted(t[0]));
  }
  const long long listed = static_cast<long long>(t.size()) - 1;
  if (listed < n) {
    const std::string what = "face " + str(f) + " declares " + str(n) +
                             " vertices but lists " + str(listed);
    fail(r.where(), r.cut_short() ? "unexpected end of file (truncated): " + what : what);
  }
  SoupFace face;
  face.line = r.line();
  face.vertices.resize(static_cast<std::size_t>(n));
  for (long long k = 0; k < n; ++k)
    if (!parse_integer(t[k + 1], face.vertices[k]))
      fail(r.where(), "face " + str(f) + ": bad vertex index " + quoted(t[k + 1]));
  soup.faces.push_back(std::move(face));
}

[[noreturn]] void off_ended(const LineReader& r, const char* what, long long declared,
                            std::size_t found) {
  fail(r.where(), "unexpected end of file (truncated): header declares " + str(declared) + " " +
                      what + " but the file has " + str(found));
}

Soup read_off(std::string_view text, const std::string& name) {
  LineReader r(text, name, "OFF", true);
  if (!r.next()) fail(r.where(), "empty file (no data)");
  const OffKind kind = read_off_keyword(r);
  const OffCounts counts = read_off_counts(r);
  Soup soup;
  soup.points.reserve(capped(counts.vertices, text.size(), 6));
  soup.point_lines.reserve(soup.points.capacity());
  soup.faces.reserve(capped(counts.faces, text.size(), 8));
  while (static_cast<long long>(soup.points.size()) < counts.vertices) {
    if (!r.next()) off_ended(r, "vertices", counts.vertices, soup.points.size());
    read_off_vertex(r, kind, counts, soup);
  }
  while (static_cast<long long>(soup.faces.size()) < counts.faces) {
    if (!r.next()) off_ended(r, "faces", counts.faces, soup.faces.size());
    read_off_face(r, counts, soup);
  }
  if (r.next())
    fail(r.where(), "header count mismatch: data after the " + str(counts.faces) +
                        " faces the header declares");
  return soup;
}

// ------------------------------------------------------------------ OBJ --

void read_obj_vertex(const LineReader& r, Soup& soup) {
  const auto& t = r.tokens();
  // v x y z, v x y z w, or v x y z r g b
  if (t.size() != 4 && t.size() != 5 && t.size() != 7)
    fail(r.where(), "vertex " + str(soup.points.size()) + ": expected 'v x y z', got " +
                        str(t.size() - 1) + " values");
  if (t.size() == 5 && parse_coordinate(t[4], r.where()) != 1.0)
    fail(r.where(), "vertex " + str(soup.points.size()) +
                        ": homogeneous coordinate w != 1 is not supported");
  add_point(soup, {parse_coordinate(t[1], r.where()), parse_coordinate(t[2], r.where()),
                   parse_coordinate(t[3], r.where())},
            r.line());
}

// "i", "i/t", "i//n" or "i/t/n"; 1-based, or negative = relative to the end.
long long obj_index(std::string_view token, const LineReader& r, std::size_t f,
                    std::size_t defined) {
  long long index = 0;
  const std::string_view head = token.substr(0, token.find('/'));
  if (!parse_integer(head, index))
    fail(r.where(), "face " + str(f) + ": bad vertex index " + quoted(token));
  if (index == 0)
    fail(r.where(), "face " + str(f) + ": vertex index 0 is invalid (OBJ indices start at 1)");
  return index > 0 ? index - 1 : static_cast<long long>(defined) + index;
}

void read_obj_face(const LineReader& r, Soup& soup) {
  const auto& t = r.tokens();
  SoupFace face;
  face.line = r.line();
  for (std::size_t k = 1; k < t.size(); ++k)
    face.vertices.push_back(obj_index(t[k], r, soup.faces.size(), soup.points.size()));
  soup.faces.push_back(std::move(face));
}

// Face markers from group names, numbered 1, 2, ... in the order their
// first faces come; kept only when two groups or more have faces.
class GroupMarkers {
 public:
  void enter(std::string group) {
    current_ = std::move(group);
    marker_ = 0;  // looked up at its first face
  }
  void face_added(Soup& soup) {
    if (marker_ == 0)
      marker_ = numbers_.try_emplace(current_, int(numbers_.size()) + 1).first->second;
    soup.face_markers.resize(soup.faces.size(), marker_);
  }
  void finish(Soup& soup) const {
    if (numbers_.size() < 2) soup.face_markers.clear();
  }

 private:
  std::unordered_map<std::string, int> numbers_;  // of the groups with faces
  std::string current_ = "default";               // OBJ's group before any `g`
  int marker_ = 0;                                 // current_'s number, once known
};

// The name a `g` or `o` record gives (its tokens after the keyword).
std::string obj_group_name(const std::vector<std::string_view>& t) {
  std::string name;
  for (std::size_t k = 1; k < t.size(); ++k) (name += k > 1 ? " " : "") += std::string(t[k]);
  return name;
}

Soup read_obj(std::string_view text, const std::string& name) {
  LineReader r(text, name, "OBJ", true);
  Soup soup;
  GroupMarkers groups;
  while (r.next()) {
    const std::string_view keyword = r.tokens()[0];
    if (keyword == "v") {
      read_obj_vertex(r, soup);
    } else if (keyword == "f") {
      read_obj_face(r, soup);
      groups.face_added(soup);
    } else if (keyword == "g" || keyword == "o") {
      groups.enter(obj_group_name(r.tokens()));  // the faces' marker from here on
    }
    // Other records (vt, vn, s, usemtl, l, ...) carry nothing we need.
  }
  groups.finish(soup);
  return soup;
}

// ------------------------------------------------------------------ STL --

// Numbers STL corners: equal coordinates (as doubles) give one vertex.
class CornerMerger {
 public:
  explicit CornerMerger(Soup& soup) : soup_(soup) {}

  long long index(const Point3& p, int line) {
    const auto [it, added] = index_.try_emplace(key(p), static_cast<long long>(soup_.points.size()));
    if (added) add_point(soup_, p, line);
    return it->second;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::hash<std::uint64_t>()(k[0] ^ (k[1] * 0x9e3779b97f4a7c15ULL) ^
                                        (k[2] * 0xc2b2ae3d27d4eb4fULL));
    }
  };
  static Key key(const Point3& p) {
    Key k;
    for (int i = 0; i < 3; ++i) {
      const double c = p[i] == 0 ? 0.0 : p[i];  // -0 and +0 are one value
      std::memcpy(&k[i], &c, sizeof c);
    }
    return k;
  }
  Soup& soup_;
  std::unordered_map<Key, long long, KeyHash> index_;
};

void read_stl_facet(TokenStream& ts, CornerMerger& merger, Soup& soup) {
  SoupFace face;
  face.line = ts.line();
  ts.expect("normal");
  for (int k = 0; k < 3; ++k) parse_coordinate(ts.require("normal"), ts.where());
  ts.expect("outer");
  ts.expect("loop");
  for (;;) {
    const std::string_view token = ts.require("endloop");
    if (iequals(token, "endloop")) break;
    if (!iequals(token, "vertex"))
      fail(ts.where(), "expected 'vertex' or 'endloop', got " + quoted(token));
    const int line = ts.line();
    Point3 p;
    for (int k = 0; k < 3; ++k) p[k] = parse_coordinate(ts.require("vertex"), ts.where());
    face.vertices.push_back(merger.index(p, line));
  }
  ts.expect("endfacet");
  soup.faces.push_back(std::move(face));
}

Soup read_ascii_stl(std::string_view text, const std::string& name) {
  LineReader r(text, name, "STL", false);
  TokenStream ts(r);
  Soup soup;
  CornerMerger merger(soup);
  ts.expect("solid");
  ts.skip_line();  // the solid's name
  int solid = 1;   // the facets' marker: their solid, 1, 2, ... (kept when 2 or more)
  for (;;) {
    const std::string_view token = ts.require("endsolid");
    if (iequals(token, "facet")) {
      read_stl_facet(ts, merger, soup);
      soup.face_markers.resize(soup.faces.size(), solid);
      continue;
    }
    if (!iequals(token, "endsolid"))
      fail(ts.where(), "expected 'facet' or 'endsolid', got " + quoted(token));
    ts.skip_line();
    std::string_view more;
    if (!ts.next(more)) break;
    if (!iequals(more, "solid"))
      fail(ts.where(), "expected 'solid' after 'endsolid', got " + quoted(more));
    ts.skip_line();
    ++solid;
  }
  if (solid == 1) soup.face_markers.clear();
  return soup;
}

std::uint32_t u32_le(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

double f32_le(const char* p) {
  const std::uint32_t bits = u32_le(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return static_cast<double>(f);  // exact
}

Soup read_binary_stl(std::string_view bytes, std::uint32_t count) {
  Soup soup;
  CornerMerger merger(soup);
  soup.faces.reserve(count);  // the file size matched this count
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
    SoupFace face;
    for (int c = 0; c < 3; ++c) {
      const char* corner = record + 12 + 12 * c;  // after the normal
      face.vertices.push_back(merger.index({f32_le(corner), f32_le(corner + 4), f32_le(corner + 8)}, 0));
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

bool starts_with_solid(std::string_view bytes) {
  const std::size_t i = bytes.find_first_not_of(" \t\r\n");
  if (i == std::string_view::npos || bytes.size() - i < 5 || !iequals(bytes.substr(i, 5), "solid"))
    return false;
  return bytes.size() - i == 5 || std::isspace(static_cast<unsigned char>(bytes[i + 5]));
}

// A byte that no text format has: a control character but white space.
bool has_binary_byte(std::string_view bytes) {
  return std::any_of(bytes.begin(), bytes.end(), [](char ch) {
    const unsigned char c = static_cast<unsigned char>(ch);
    return (c < 0x20 && !std::isspace(c)) || c == 0x7f;
  });
}

// Binary when the size is exactly what the triangle count says, even if
// the 80-byte header starts with "solid" (many exporters write that); else
// ASCII, after any byte order mark, unless it has bytes no text has: then it
// is a binary STL of the wrong size, whatever its header's first word.
Soup read_stl(std::string_view bytes, const std::string& name) {
  const std::string_view text = without_utf8_bom(bytes);
  if (bytes.size() >= 84) {
    const std::uint32_t count = u32_le(bytes.data() + 80);
    const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(count);
    if (expected == bytes.size()) return read_binary_stl(bytes, count);
    if (!starts_with_solid(text) || has_binary_byte(text)) {
      const std::string what = "binary STL header declares " + str(count) + " triangles (" +
                               std::to_string(expected) + " bytes) but the file has " +
                               str(bytes.size()) + " bytes";
      fail({name, 0}, (expected > bytes.size() ? "unexpected end of file (truncated): "
                                                : "header count mismatch: ") + what);
    }
  }
  if (!starts_with_solid(text))
    fail({name, 0}, "not an STL file: no 'solid' keyword, and " + str(bytes.size()) +
                        " bytes is too short for a binary STL");
  return read_ascii_stl(text, name);
}

// ------------------------------------------------------------------ PLY --

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool parse_ply_type(std::string_view s, PlyType& type) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},   {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},   {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& [n, t] : names)
    if (s == n) { type = t; return true; }
  return false;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::int8: case PlyType::uint8: return 1;
    case PlyType::int16: case PlyType::uint16: return 2;
    case PlyType::int32: case PlyType::uint32: case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 8;
}

bool is_float(PlyType t) { return t == PlyType::float32 || t == PlyType::float64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, little_endian, big_endian };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // byte offset of the data
  int body_line = 0;     // line number of the data (ASCII)
};

bool is_index_list(const PlyProperty& p) {
  return p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

void read_ply_format(const LineReader& r, PlyHeader& h) {
  const auto& t = r.tokens();
  if (t.size() != 3 || t[2] != "1.0") fail(r.where(), "bad PLY format line");
  if (t[1] == "ascii") h.format = PlyFormat::ascii;
  else if (t[1] == "binary_little_endian") h.format = PlyFormat::little_endian;
  else if (t[1] == "binary_big_endian") h.format = PlyFormat::big_endian;
  else fail(r.where(), "unknown PLY format " + quoted(t[1]));
}

void read_ply_element(const LineReader& r, PlyHeader& h) {
  const auto& t = r.tokens();
  PlyElement e;
  if (t.size() != 3 || !parse_integer(t[2], e.count) || e.count < 0)
    fail(r.where(), "bad PLY element line");
  e.name = std::string(t[1]);
  if ((e.name == "vertex" || e.name == "face") && e.count > INT_MAX)
    fail(r.where(), "header count too large (more than 2^31-1)");
  h.elements.push_back(std::move(e));
}

void read_ply_property(const LineReader& r, PlyHeader& h) {
  const auto& t = r.tokens();
  if (h.elements.empty()) fail(r.where(), "PLY property before any element");
  PlyProperty p;
  const bool ok = t.size() >= 3 && t[1] == "list"
                      ? t.size() == 5 && parse_ply_type(t[2], p.count_type) && parse_ply_type(t[3], p.type)
                      : t.size() == 3 && parse_ply_type(t[1], p.type);
  if (!ok) fail(r.where(), "bad PLY property line");
  p.is_list = t[1] == "list";
  p.name = std::string(t.back());
  if (p.is_list && (is_float(p.count_type) || (is_index_list(p) && is_float(p.type))))
    fail(r.where(), "PLY list with a non-integer length or index type");
  h.elements.back().properties.push_back(std::move(p));
}

const PlyProperty* find_property(const PlyElement& e, const char* name) {
  for (const PlyProperty& p : e.properties)
    if (p.name == name) return &p;
  return nullptr;
}

void check_ply_layout(const PlyHeader& h, const Where& where) {
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex")
      for (const char* axis : {"x", "y", "z"}) {
        const PlyProperty* p = find_property(e, axis);
        if (!p || p->is_list)
          fail(where, std::string("PLY vertex element has no scalar property '") + axis + "'");
      }
    if (e.name == "face" && std::none_of(e.properties.begin(), e.properties.end(), is_index_list))
      fail(where, "PLY face element has no 'vertex_indices' list");
  }
}

PlyHeader read_ply_header(std::string_view bytes, const std::string& name) {
  LineReader r(bytes, name, "PLY", false);
  if (!r.next() || r.tokens().size() != 1 || r.tokens()[0] != "ply")
    fail(r.where(), "not a PLY file: missing 'ply' magic line");
  PlyHeader h;
  bool has_format = false;
  for (;;) {
    if (!r.next()) fail(r.where(), "unexpected end of file (truncated): PLY header has no end_header");
    const std::string_view keyword = r.tokens()[0];
    if (keyword == "end_header") break;
    if (keyword == "format") { read_ply_format(r, h); has_format = true; }
    else if (keyword == "element") read_ply_element(r, h);
    else if (keyword == "property") read_ply_property(r, h);
    else if (keyword != "comment" && keyword != "obj_info")
      fail(r.where(), "unknown PLY header line " + quoted(keyword));
  }
  if (!has_format) fail(r.where(), "PLY header has no format line");
  check_ply_layout(h, r.where());
  h.body = r.offset();
  h.body_line = r.line() + 1;
  return h;
}

// ASCII PLY data: one record per line.
class PlyAsciiSource {
 public:
  PlyAsciiSource(std::string_view text, const PlyHeader& h, const std::string& name)
      : reader_(text, name, "PLY", false, h.body, h.body_line) {}

  void begin_record(const PlyElement& e, long long i) {
    if (!reader_.next())
      fail(reader_.where(), "unexpected end of file (truncated): element '" + e.name +
                                "' declares " + str(e.count) + " records but the file has " + str(i));
    index_ = 0;
  }
  double scalar(PlyType) { return parse_coordinate(token(), reader_.where()); }
  long long integer(PlyType) {
    const std::string_view t = token();
    long long value = 0;
    if (!parse_integer(t, value)) fail(reader_.where(), "expected an integer, got " + quoted(t));
    return value;
  }
  void end_record(const PlyElement& e) {
    if (index_ < reader_.tokens().size())
      fail(reader_.where(), "element '" + e.name + "': more values than its properties");
  }
  void finish() {
    if (reader_.next())
      fail(reader_.where(), "header count mismatch: data after the last element");
  }
  int line() const { return reader_.line(); }
  Where where() const { return reader_.where(); }

 private:
  std::string_view token() {
    if (index_ >= reader_.tokens().size())
      fail(reader_.where(), reader_.cut_short() ? "unexpected end of file (truncated)"
                                                : "too few values for the element's properties");
    return reader_.tokens()[index_++];
  }
  LineReader reader_;
  std::size_t index_ = 0;
};

// Binary PLY data; every read is bounds-checked.
class PlyBinarySource {
 public:
  PlyBinarySource(std::string_view bytes, const PlyHeader& h, const std::string& name)
      : bytes_(bytes), pos_(h.body), big_endian_(h.format == PlyFormat::big_endian), name_(name) {}

  void begin_record(const PlyElement& e, long long i) { element_ = &e; record_ = i; }
  double scalar(PlyType t) {
    const std::uint64_t raw = take(ply_size(t));
    switch (t) {
      case PlyType::float32: { float f; const auto b = static_cast<std::uint32_t>(raw); std::memcpy(&f, &b, 4); return f; }
      case PlyType::float64: { double d; std::memcpy(&d, &raw, 8); return d; }
      default: return static_cast<double>(as_integer(t, raw));
    }
  }
  long long integer(PlyType t) { return as_integer(t, take(ply_size(t))); }
  void end_record(const PlyElement&) {}
  void finish() {
    if (pos_ != bytes_.size())
      fail(where(), "header count mismatch: " + str(bytes_.size() - pos_) +
                        " bytes after the last element");
  }
  int line() const { return 0; }
  Where where() const { return {name_, 0}; }

 private:
  static long long as_integer(PlyType t, std::uint64_t raw) {
    switch (t) {
      case PlyType::int8: return static_cast<std::int8_t>(raw);
      case PlyType::int16: return static_cast<std::int16_t>(raw);
      case PlyType::int32: return static_cast<std::int32_t>(raw);
      default: return static_cast<long long>(raw);  // unsigned types
    }
  }
  std::uint64_t take(std::size_t n) {
    if (bytes_.size() - pos_ < n)
      fail(where(), "unexpected end of file (truncated) in element '" + element_->name +
                        "' record " + str(record_));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto byte = static_cast<unsigned char>(bytes_[pos_ + (big_endian_ ? i : n - 1 - i)]);
      v = (v << 8) | byte;
    }
    pos_ += n;
    return v;
  }
  std::string_view bytes_;
  std::size_t pos_;
  bool big_endian_;
  const std::string& name_;
  const PlyElement* element_ = nullptr;
  long long record_ = 0;
};

template <class Source>
void skip_ply_property(Source& src, const PlyProperty& p) {
  if (!p.is_list) { src.scalar(p.type); return; }
  const long long n = src.integer(p.count_type);
  if (n < 0) fail(src.where(), "negative PLY list length");
  for (long long k = 0; k < n; ++k) src.scalar(p.type);
}

template <class Source>
void read_ply_vertex(Source& src, const PlyElement& e, Soup& soup) {
  Point3 p{0, 0, 0};
  for (const PlyProperty& prop : e.properties) {
    const int axis = prop.name == "x" ? 0 : prop.name == "y" ? 1 : prop.name == "z" ? 2 : -1;
    if (axis < 0) skip_ply_property(src, prop);
    else p[axis] = src.scalar(prop.type);
  }
  add_point(soup, p, src.line());
}

template <class Source>
void read_ply_face(Source& src, const PlyElement& e, Soup& soup) {
  SoupFace face;
  face.line = src.line();
  bool have_indices = false;
  for (const PlyProperty& prop : e.properties) {
    if (!is_index_list(prop) || have_indices) { skip_ply_property(src, prop); continue; }
    const long long n = src.integer(prop.count_type);
    if (n < 0) fail(src.where(), "face " + str(soup.faces.size()) + ": negative vertex count");
    for (long long k = 0; k < n; ++k) face.vertices.push_back(src.integer(prop.type));
    have_indices = true;
  }
  soup.faces.push_back(std::move(face));
}

template <class Source>
void read_ply_body(Source& src, const PlyHeader& h, std::size_t size, Soup& soup) {
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") {
      soup.points.reserve(capped(e.count, size, 3));
      soup.point_lines.reserve(soup.points.capacity());
    }
    if (e.name == "face") soup.faces.reserve(capped(e.count, size, 4));
    // Records without properties are empty (no bytes, blank lines): there is
    // nothing to read, and looping over a huge count would hang.
    if (e.properties.empty()) continue;
    for (long long i = 0; i < e.count; ++i) {
      src.begin_record(e, i);
      if (e.name == "vertex") read_ply_vertex(src, e, soup);
      else if (e.name == "face") read_ply_face(src, e, soup);
      else for (const PlyProperty& p : e.properties) skip_ply_property(src, p);
      src.end_record(e);
    }
  }
  src.finish();
}

Soup read_ply(std::string_view bytes, const std::string& name) {
  const PlyHeader h = read_ply_header(bytes, name);
  Soup soup;
  if (h.format == PlyFormat::ascii) {
    PlyAsciiSource src(bytes, h, name);
    read_ply_body(src, h, bytes.size(), soup);
  } else {
    PlyBinarySource src(bytes, h, name);
    read_ply_body(src, h, bytes.size(), soup);
  }
  return soup;
}

// ---------------------------------------------------- TetGen .poly/.smesh --

// A count line: its first token, an integer in [0, INT_MAX]; the line's other
// tokens are the caller's.
long long plc_count(const LineReader& r, const char* what) {
  long long n = 0;
  if (!parse_integer(r.tokens()[0], n) || n < 0 || n > INT_MAX)
    fail(r.where(), std::string("expected ") + what + ", got " + quoted(r.tokens()[0]));
  return n;
}

// An optional small integer field (a flag or a count) of the current line.
long long plc_field(const LineReader& r, std::size_t i, const char* what, long long lo,
                    long long hi, long long otherwise = 0) {
  const auto& t = r.tokens();
  if (i >= t.size()) return otherwise;
  long long v = 0;
  if (!parse_integer(t[i], v) || v < lo || v > hi)
    fail(r.where(), std::string("expected ") + what + " (" + str(lo) + " to " + str(hi) + "), got " +
                        quoted(t[i]));
  return v;
}

void plc_next(LineReader& r, const std::string& what) {
  if (!r.next()) fail(r.where(), "unexpected end of file (truncated): expected " + what);
}

// TetGen's node list after its "count 3 [attributes [markers]]" line:
// "number x y z [attributes] [marker]" per node, numbered from 0 or 1 on.
// Returns the first number, the base of the facets' node numbers.
long long read_plc_nodes(LineReader& r, long long count, Soup& soup) {
  if (plc_field(r, 1, "the dimension", 0, INT_MAX, 3) != 3) fail(r.where(), "only dimension 3 is supported");
  const long long extra = plc_field(r, 2, "an attribute count", 0, 1000) +
                          plc_field(r, 3, "a boundary marker flag", 0, 1);
  long long base = 0;
  for (long long i = 0; i < count; ++i) {
    plc_next(r, "node " + str(i) + " of " + str(count));
    const auto& t = r.tokens();
    if (t.size() < 4 || static_cast<long long>(t.size()) > 4 + extra)
      fail(r.where(), "node line needs a number, x, y, z and " + str(extra) +
                          " attributes and markers, has " + str(t.size()) + " values");
    long long number = 0;
    if (!parse_integer(t[0], number)) fail(r.where(), "bad node number " + quoted(t[0]));
    if (i == 0 && number != 0 && number != 1)
      fail(r.where(), "the first node is numbered " + str(number) + " (TetGen numbers from 0 or 1)");
    if (i == 0) base = number;
    if (number != base + i) fail(r.where(), "node number " + str(number) + ", expected " + str(base + i));
    add_point(soup, {parse_coordinate(t[1], r.where()), parse_coordinate(t[2], r.where()),
                     parse_coordinate(t[3], r.where())}, r.line());
  }
  return base;
}

// A polygon "n c1 ... cn" from t[first] on, as a face; only triangles make
// a surface, so fewer corners (TetGen's embedded segments and points) are refused.
void add_plc_polygon(const LineReader& r, std::size_t first, long long base, long long facet,
                     Soup& soup) {
  const auto& t = r.tokens();
  long long n = 0;
  if (!parse_integer(t[first], n) || n < 0)
    fail(r.where(), "facet " + str(facet) + ": expected its corner count, got " + quoted(t[first]));
  if (n < 3)
    fail(r.where(), "facet " + str(facet) + " has a polygon of " + str(n) +
                        " corners: embedded segments and points are not supported");
  if (static_cast<long long>(t.size() - first - 1) < n)
    fail(r.where(), "facet " + str(facet) + " declares " + str(n) + " corners but lists " +
                        str(t.size() - first - 1));
  SoupFace face;
  face.line = r.line();
  for (long long k = 0; k < n; ++k) {
    long long v = 0;
    if (!parse_integer(t[first + 1 + k], v))
      fail(r.where(), "facet " + str(facet) + ": bad node number " + quoted(t[first + 1 + k]));
    face.vertices.push_back(v - base);
  }
  soup.faces.push_back(std::move(face));
}

// Part 2: .smesh "n c1 ... cn [marker]" per facet; .poly "polygons [holes
// [marker]]" then its polygons, one per line (facet holes are refused: a
// facet of triangles has none).
void read_plc_facets(LineReader& r, bool poly, long long base, Soup& soup) {
  plc_next(r, "the facet count");
  const long long count = plc_count(r, "the facet count");
  const bool markers = plc_field(r, 1, "a boundary marker flag", 0, 1) == 1;
  for (long long f = 0; f < count; ++f) {
    plc_next(r, "facet " + str(f) + " of " + str(count));
    const auto& t = r.tokens();
    if (!poly) {
      add_plc_polygon(r, 0, base, f, soup);
      const std::size_t listed = soup.faces.back().vertices.size() + 1;
      if (t.size() > listed + (markers ? 1 : 0))
        fail(r.where(), "facet " + str(f) + " has " + str(t.size() - listed) + " values after its corners");
      if (markers) soup.face_markers.push_back(int(plc_field(r, listed, "a facet marker", INT_MIN, INT_MAX)));
      continue;
    }
    const long long polygons = plc_field(r, 0, "a polygon count", 1, INT_MAX);
    const long long holes = plc_field(r, 1, "a facet hole count", 0, INT_MAX);
    const long long marker = markers ? plc_field(r, 2, "a facet marker", INT_MIN, INT_MAX) : 0;
    if (holes > 0)
      fail(r.where(), "facet " + str(f) + " has " + str(holes) +
                          " facet holes: only facets of triangles are supported");
    for (long long k = 0; k < polygons; ++k) {
      plc_next(r, "polygon " + str(k) + " of facet " + str(f));
      add_plc_polygon(r, 0, base, f, soup);
      if (markers) soup.face_markers.push_back(static_cast<int>(marker));
    }
  }
}

// A region line "number x y z attribute [max volume]": the attribute an
// integer (written as one, or as a real of integral value, e.g. "7.0"); the
// volume bound, TetGen's `-a`, is not used (tetfront's size is -s or the
// surface's).
void read_plc_region(LineReader& r, Soup& soup) {
  const auto& t = r.tokens();
  long long number = 0;
  if ((t.size() != 5 && t.size() != 6) || !parse_integer(t[0], number) || number < INT_MIN ||
      number > INT_MAX)
    fail(r.where(), "a region line is 'number x y z attribute [max volume]'");
  const double attribute = parse_coordinate(t[4], r.where());
  if (!(attribute == std::floor(attribute) && std::fabs(attribute) <= INT_MAX))
    fail(r.where(), "region " + str(number) + " has the attribute " + quoted(t[4]) +
                        ": tetfront's region labels are integers");
  if (t.size() == 6) parse_coordinate(t[5], r.where());
  soup.regions.push_back({{parse_coordinate(t[1], r.where()), parse_coordinate(t[2], r.where()),
                           parse_coordinate(t[3], r.where())},
                          static_cast<int>(number), static_cast<int>(attribute), r.line()});
}

// Parts 3 and 4: the volume holes ("number x y z") and the regions, kept to
// be checked against the volume. Both may be missing.
void read_plc_holes_and_regions(LineReader& r, Soup& soup) {
  if (!r.next()) return;
  const long long holes = plc_count(r, "the hole count");
  for (long long i = 0; i < holes; ++i) {
    plc_next(r, "hole " + str(i) + " of " + str(holes));
    const auto& t = r.tokens();
    long long number = 0;
    if (t.size() != 4 || !parse_integer(t[0], number) || number < INT_MIN || number > INT_MAX)
      fail(r.where(), "a hole line is 'number x y z'");
    soup.holes.push_back({{parse_coordinate(t[1], r.where()), parse_coordinate(t[2], r.where()),
                           parse_coordinate(t[3], r.where())},
                          static_cast<int>(number), r.line()});
  }
  if (!r.next()) return;
  const long long regions = plc_count(r, "the region count");
  for (long long i = 0; i < regions; ++i) {
    plc_next(r, "region " + str(i) + " of " + str(regions));
    read_plc_region(r, soup);
  }
  if (r.next()) fail(r.where(), "data after the region list");
}

Soup read_tetgen_plc(std::string_view text, const std::string& name, bool poly,
                     const std::function<SideFile()>& open_nodes) {
  LineReader r(text, name, poly ? "POLY" : "SMESH", true);
  if (!r.next()) fail(r.where(), "empty file (no data)");
  Soup soup;
  long long count = plc_count(r, "the node count");
  long long base = 0;
  if (count > 0) {
    base = read_plc_nodes(r, count, soup);
  } else {
    if (!open_nodes) fail(r.where(), "the nodes are in a .node file: read the file itself");
    const SideFile nodes = open_nodes();
    if (!nodes.error.empty()) fail(r.where(), "the nodes are in a .node file: " + nodes.error);
    LineReader n(without_utf8_bom(nodes.bytes), nodes.name, "NODE", true);
    if (!n.next()) fail(n.where(), "empty file (no data)");
    count = plc_count(n, "the node count");
    base = read_plc_nodes(n, count, soup);
    if (n.next()) fail(n.where(), "data after the " + str(count) + " nodes");
    soup.point_file = nodes.name;
  }
  read_plc_facets(r, poly, base, soup);
  read_plc_holes_and_regions(r, soup);
  return soup;
}

// ------------------------------------------------------------- the file --

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The mesh formats, read for their triangles: Gmsh's `-2` output, Medit's,
// Abaqus / CalculiX triangle elements (S3, CPS3, ...).
bool is_mesh_format(const std::string& format) {
  return format == "mesh" || format == "msh" || format == "vtu" || format == "vtk" ||
         format == "inp";
}

bool is_supported(const std::string& format) {
  return format == "off" || format == "obj" || format == "stl" || format == "ply" ||
         format == "poly" || format == "smesh" || is_mesh_format(format);
}

const char* const kSupportedFormats =
    ".off, .obj, .stl, .ply, .poly, .smesh, or the triangles of a .mesh, .msh, .vtu, .vtk or .inp";

// A surface given as a mesh file: its triangles and its vertices. A volume
// mesh is refused, not reduced to some of its triangles. An .inp's
// *INCLUDEs are fetched by `open_include` (none: refused).
Soup soup_of_mesh(std::string_view bytes, const std::string& format, const std::string& name,
                  const AbaqusIncludeOpener& open_include) {
  const TetMesh mesh = format == "mesh"  ? parse_medit(bytes, name)
                       : format == "msh" ? parse_gmsh(bytes, name)
                       : format == "vtu" ? parse_vtu(bytes, name)
                       : format == "inp" ? parse_abaqus(bytes, name, open_include)
                                         : parse_vtk_legacy(bytes, name);
  if (!mesh.tets.empty())
    fail({name, 0}, "a volume mesh (" + str(mesh.tets.size()) +
                        " tets): give a surface, triangles only (tetfront check reads "
                        "volume meshes)");
  Soup soup;
  soup.points = mesh.points;
  soup.point_lines.assign(mesh.points.size(), 0);
  for (const Triangle& t : mesh.boundary) soup.faces.push_back({{t[0], t[1], t[2]}, 0});
  soup.face_markers = mesh.boundary_markers;
  return soup;
}

// The .node beside a .poly or .smesh: the same stem, its extension in the
// same case.
SideFile node_file_beside(const std::string& path) {
  std::filesystem::path node(path);
  const std::string ext = node.extension().string();
  const bool upper = !ext.empty() && std::isupper(static_cast<unsigned char>(ext.back()));
  return read_side_file(node.replace_extension(upper ? ".NODE" : ".node").string());
}

// `from_file`: `name` is the file's path, so the files it names (an .inp's
// *INCLUDEs, a .poly's .node) are read beside it.
Soup parse_soup_with(std::string_view bytes, const std::string& format, const std::string& name,
                     bool from_file) {
  if (!is_supported(format))
    fail({name, 0}, "unsupported file format '." + format + "' (use " + kSupportedFormats + ")");
  if (bytes.empty()) fail({name, 0}, "empty file");
  if (is_mesh_format(format))
    return soup_of_mesh(bytes, format, name,
                        from_file ? AbaqusIncludeOpener(open_abaqus_include) : AbaqusIncludeOpener());
  if (format == "poly" || format == "smesh") {
    std::function<SideFile()> open_nodes;
    if (from_file) open_nodes = [&name] { return node_file_beside(name); };
    return read_tetgen_plc(without_utf8_bom(bytes), name, format == "poly", open_nodes);
  }
  if (format == "off") return read_off(without_utf8_bom(bytes), name);
  if (format == "obj") return read_obj(without_utf8_bom(bytes), name);
  if (format == "stl") return read_stl(bytes, name);
  return read_ply(without_utf8_bom(bytes), name);
}

}  // namespace

Soup parse_soup(std::string_view bytes, const std::string& format, const std::string& name) {
  return parse_soup_with(bytes, format, name, false);
}

Soup read_soup(const std::string& path) {
  const std::string format = lowercase_extension(path);
  if (!is_supported(format))
    fail({path, 0}, "unsupported file format '." + format + "' (use " + kSupportedFormats + ")");
  return parse_soup_with(read_whole_file(path), format, path, true);
}

}  // namespace tetfront::io
