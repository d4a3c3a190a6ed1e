#include "io/read_tet_formats.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/read_whole_file.h"
#include "io/tet_mesh_io.h"
#include "io/text_encoding.h"
#include "io/vtk_cells.h"

namespace tetfront::io {
namespace {

std::string printable(std::string_view token) {
  std::string out;
  for (const char c : token.substr(0, 32)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (token.size() > 32) out += "...";
  return out;
}

// Text and binary reading with line numbers: tokens separated by blanks,
// '#' comments (TetGen) when enabled, and raw big-endian values (VTK).
class ByteCursor {
 public:
  ByteCursor(std::string_view bytes, const std::string& name, bool hash_comments)
      : bytes_(bytes), name_(name), comments_(hash_comments) {}

  [[noreturn]] void fail(const std::string& what) const { fail_at(line_, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": error: " + what);
  }

  bool at_end() {
    skip_blanks(true);
    return pos_ == bytes_.size();
  }
  int line_number() const { return line_; }
  // The next token (across lines), left unread; empty at the end.
  std::string_view peek() {
    const std::size_t pos = pos_;
    const int line = line_;
    const std::string_view t = at_end() ? std::string_view() : token("a token");
    pos_ = pos, line_ = line;
    return t;
  }
  // Nothing but blanks before the end of the line.
  bool at_end_of_line() {
    skip_blanks(false);
    return pos_ == bytes_.size() || bytes_[pos_] == '\n';
  }
  // At the end, without skipping anything.
  bool at_end_of_text() const { return pos_ == bytes_.size(); }

  // The next token; within the current line only when `same_line`.
  std::string_view token(const char* expected, bool same_line = false) {
    skip_blanks(!same_line);
    if (pos_ == bytes_.size() || bytes_[pos_] == '\n')
      fail(std::string(pos_ == bytes_.size() ? "unexpected end of file" : "unexpected end of line") +
           ", expected " + expected);
    const std::size_t begin = pos_;
    while (pos_ < bytes_.size() && !is_blank(bytes_[pos_]) &&
           !(comments_ && bytes_[pos_] == '#'))
      ++pos_;
    return bytes_.substr(begin, pos_ - begin);
  }

  // The rest of the current line (the newline consumed), for VTK headers.
  std::string_view line(const char* expected) {
    if (pos_ == bytes_.size()) fail(std::string("unexpected end of file, expected ") + expected);
    const std::size_t end = std::min(bytes_.find('\n', pos_), bytes_.size());
    std::string_view text = bytes_.substr(pos_, end - pos_);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    pos_ = std::min(end + 1, bytes_.size());
    ++line_;
    return text;
  }

  double real(const char* what, bool same_line = false) {
    const std::string_view t = token(what, same_line);
    const std::string_view digits = !t.empty() && t[0] == '+' ? t.substr(1) : t;
    double value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size())
      fail(std::string("expected ") + what + " (a number), found '" + printable(t) + "'");
    return value;
  }

  long long integer(const char* what, long long lo, long long hi, bool same_line = false) {
    const std::string_view t = token(what, same_line);
    const std::string_view digits = !t.empty() && t[0] == '+' ? t.substr(1) : t;
    long long value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size())
      fail(std::string("expected ") + what + " (an integer), found '" + printable(t) + "'");
    if (value < lo || value > hi)
      fail(std::string(what) + " " + std::to_string(value) + " is out of range [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]");
    return value;
  }

  void skip_rest_of_line() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
  }

  // `count` big-endian values of `size` bytes, as unsigned integers.
  template <class Visit>
  void big_endian(std::size_t count, int size, const char* what, Visit visit) {
    if (count > (bytes_.size() - pos_) / size)
      fail(std::string("binary ") + what + " truncated (" + std::to_string(count) + " values of " +
           std::to_string(size) + " bytes declared)");
    for (std::size_t i = 0; i < count; ++i) {
      std::uint64_t v = 0;
      for (int k = 0; k < size; ++k) v = v << 8 | static_cast<unsigned char>(bytes_[pos_++]);
      visit(v);
    }
  }

  // After binary data: the rest of its line (usually just the newline).
  void end_binary_block() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
    if (pos_ < bytes_.size()) ++pos_;
    ++line_;
  }

  // A claimed count bounded by what the remaining bytes can hold.
  std::size_t capped(std::size_t claimed, std::size_t bytes_per_item) const {
    return std::min(claimed, (bytes_.size() - pos_) / bytes_per_item + 1);
  }

 private:
  // The C locale's isspace, without a library call per byte.
  static bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  void skip_blanks(bool across_lines) {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '\n') {
        if (!across_lines) return;
        ++line_;
        ++pos_;
      } else if (is_blank(c)) {
        ++pos_;
      } else if (comments_ && c == '#') {
        skip_rest_of_line();
      } else {
        return;
      }
    }
  }

  std::string_view bytes_;
  const std::string& name_;
  bool comments_;
  std::size_t pos_ = 0;
  int line_ = 1;
};


// ----- VTK legacy

struct VtkHeader {
  bool binary = false;
  int major_version = 0;  // 5 and on: CELLS as OFFSETS and CONNECTIVITY arrays
};

// The major version of "# vtk DataFile Version X.Y" (0 when it is not there).
int vtk_major_version(std::string_view magic) {
  const std::string_view key = "Version ";
  const std::size_t at = magic.find(key);
  if (at == std::string_view::npos) return 0;
  int major = 0;
  const char* begin = magic.data() + at + key.size();
  std::from_chars(begin, magic.data() + magic.size(), major);
  return major;
}

VtkHeader read_vtk_header(ByteCursor& in) {
  const std::string_view magic = in.line("the '# vtk DataFile' line");
  if (magic.substr(0, 15) != "# vtk DataFile ") in.fail_at(1, "not a VTK legacy file (no '# vtk DataFile' line)");
  in.line("a title line");
  const std::string_view format = in.token("ASCII or BINARY");
  VtkHeader header;
  header.major_version = vtk_major_version(magic);
  if (format == "BINARY") header.binary = true;
  else if (format != "ASCII") in.fail("expected ASCII or BINARY, found '" + printable(format) + "'");
  in.skip_rest_of_line();
  if (in.token("DATASET") != "DATASET") in.fail("expected DATASET");
  const std::string_view type = in.token("a dataset type", true);
  if (type != "UNSTRUCTURED_GRID") in.fail("dataset " + printable(type) + " is not supported (UNSTRUCTURED_GRID is)");
  return header;
}

double bits_to_real(std::uint64_t bits, int size) {
  if (size == 8) {
    double d;
    std::memcpy(&d, &bits, 8);
    return d;
  }
  const std::uint32_t b32 = static_cast<std::uint32_t>(bits);
  float f;
  std::memcpy(&f, &b32, 4);
  return f;
}

void read_vtk_points(ByteCursor& in, const VtkHeader& h, TetMesh& mesh) {
  const auto count = static_cast<std::size_t>(in.integer("a point count", 0, INT_MAX, true));
  const std::string_view type = in.token("a point type", true);
  int size = 0;
  if (type == "float") size = 4;
  else if (type == "double") size = 8;
  else in.fail("point type " + printable(type) + " is not supported (float, double are)");
  in.skip_rest_of_line();
  mesh.points.reserve(in.capped(count, h.binary ? 3 * size : 6));
  if (h.binary) {
    in.end_binary_block();
    std::vector<double> values;
    values.reserve(in.capped(3 * count, size));
    in.big_endian(3 * count, size, "points", [&](std::uint64_t v) { values.push_back(bits_to_real(v, size)); });
    for (std::size_t i = 0; i < count; ++i) mesh.points.push_back({values[3 * i], values[3 * i + 1], values[3 * i + 2]});
    in.end_binary_block();
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double x = in.real("a coordinate"), y = in.real("a coordinate"), z = in.real("a coordinate");
    mesh.points.push_back({x, y, z});
  }
}

std::vector<std::vector<long long>> split_vtk_cells(ByteCursor& in, std::vector<long long> list,
                                                    std::size_t count, std::size_t total,
                                                    std::size_t points);

// VTK 5: after "CELLS offsets connectivity", the array `name` ("OFFSETS" or
// "CONNECTIVITY") of `count` vtktypeint64 or vtktypeint32 values.
std::vector<long long> read_vtk5_array(ByteCursor& in, const VtkHeader& h, const char* name,
                                       std::size_t count) {
  const std::string_view keyword = in.token(name);
  if (keyword != name) in.fail(std::string("expected ") + name + ", found '" + printable(keyword) + "'");
  const std::string_view type = in.token("an array type", true);
  int size = 0;
  if (type == "vtktypeint64") size = 8;
  else if (type == "vtktypeint32") size = 4;
  else in.fail(std::string(name) + " type " + printable(type) + " is not supported (vtktypeint64, vtktypeint32 are)");
  in.skip_rest_of_line();
  std::vector<long long> values;
  values.reserve(in.capped(count, h.binary ? size : 2));
  if (h.binary) {
    in.end_binary_block();
    in.big_endian(count, size, name, [&](std::uint64_t v) {
      values.push_back(size == 8 ? static_cast<long long>(v) : static_cast<std::int32_t>(v));
    });
    in.end_binary_block();
  } else {
    for (std::size_t i = 0; i < count; ++i) values.push_back(in.integer("an array entry", 0, LLONG_MAX));
  }
  return values;
}

// VTK 5: the cells between consecutive offsets, which must start at 0,
// not decrease, and end at the connectivity's size.
std::vector<long long> vtk5_as_counted_list(ByteCursor& in, int offsets_line,
                                            const std::vector<long long>& offsets,
                                            const std::vector<long long>& connectivity) {
  const auto size = static_cast<long long>(connectivity.size());
  if (offsets.empty() || offsets.front() != 0 || offsets.back() != size)
    in.fail_at(offsets_line, "OFFSETS must run from 0 to the CONNECTIVITY's size " + std::to_string(size));
  std::vector<long long> list;
  list.reserve(offsets.size() + connectivity.size());
  for (std::size_t c = 0; c + 1 < offsets.size(); ++c) {
    if (offsets[c + 1] < offsets[c] || offsets[c + 1] > size)
      in.fail_at(offsets_line, "OFFSETS decrease, or pass the CONNECTIVITY's size, at cell " + std::to_string(c));
    list.push_back(offsets[c + 1] - offsets[c]);
    list.insert(list.end(), connectivity.begin() + offsets[c], connectivity.begin() + offsets[c + 1]);
  }
  return list;
}

// CELLS n size: n cells, each "k i1 .. ik", size integers in all. VTK 5:
// CELLS n+1 size, then OFFSETS (n+1 values) and CONNECTIVITY (size values).
std::vector<std::vector<long long>> read_vtk_cells(ByteCursor& in, const VtkHeader& h, std::size_t points) {
  auto count = static_cast<std::size_t>(in.integer("a cell count", 0, INT_MAX, true));
  auto total = static_cast<std::size_t>(in.integer("a cell list size", 0, INT_MAX, true));
  in.skip_rest_of_line();
  if (h.major_version >= 5) {
    const std::vector<long long> offsets = read_vtk5_array(in, h, "OFFSETS", count);
    const int offsets_line = in.line_number() - (h.binary ? 1 : 0);  // where their values are
    const std::vector<long long> connectivity = read_vtk5_array(in, h, "CONNECTIVITY", total);
    std::vector<long long> list = vtk5_as_counted_list(in, offsets_line, offsets, connectivity);
    count = count > 0 ? count - 1 : 0;
    total = list.size();
    return split_vtk_cells(in, std::move(list), count, total, points);
  }
  std::vector<long long> list;
  list.reserve(in.capped(total, h.binary ? 4 : 2));
  if (h.binary) {
    in.end_binary_block();
    in.big_endian(total, 4, "cells", [&](std::uint64_t v) { list.push_back(static_cast<std::int32_t>(v)); });
    in.end_binary_block();
  } else {
    for (std::size_t i = 0; i < total; ++i) list.push_back(in.integer("a cell entry", 0, INT_MAX));
  }
  return split_vtk_cells(in, std::move(list), count, total, points);
}

// The `count` cells of a counted list ("k i1 .. ik" each, `total` integers).
std::vector<std::vector<long long>> split_vtk_cells(ByteCursor& in, std::vector<long long> list,
                                                    std::size_t count, std::size_t total,
                                                    std::size_t points) {
  std::vector<std::vector<long long>> cells;
  cells.reserve(std::min(count, list.size()));
  std::size_t at = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (at >= list.size()) in.fail("CELLS list ends before cell " + std::to_string(c));
    const long long k = list[at++];
    if (k < 0 || static_cast<std::size_t>(k) > list.size() - at)
      in.fail("cell " + std::to_string(c) + " has a bad vertex count " + std::to_string(k));
    std::vector<long long> cell(list.begin() + at, list.begin() + at + k);
    for (const long long v : cell)
      if (v < 0 || static_cast<std::size_t>(v) >= points)
        in.fail("cell " + std::to_string(c) + " has vertex index " + std::to_string(v) + " out of range (" +
                std::to_string(points) + " points)");
    at += k;
    cells.push_back(std::move(cell));
  }
  if (at != list.size()) in.fail("CELLS declares " + std::to_string(total) + " integers but its cells use " + std::to_string(at));
  return cells;
}

std::vector<long long> read_vtk_types(ByteCursor& in, const VtkHeader& h, std::size_t cells) {
  const auto count = static_cast<std::size_t>(in.integer("a cell type count", 0, INT_MAX, true));
  if (count != cells) in.fail("CELL_TYPES has " + std::to_string(count) + " entries for " + std::to_string(cells) + " cells");
  in.skip_rest_of_line();
  std::vector<long long> types;
  types.reserve(in.capped(count, h.binary ? 4 : 2));
  if (h.binary) {
    in.end_binary_block();
    in.big_endian(count, 4, "cell types", [&](std::uint64_t v) { types.push_back(static_cast<std::int32_t>(v)); });
    in.end_binary_block();
  } else {
    for (std::size_t i = 0; i < count; ++i) types.push_back(in.integer("a cell type", 0, 255));
  }
  return types;
}

// After a METADATA keyword: VTK 5's array information, up to a blank line.
void skip_vtk_metadata(ByteCursor& in) {
  in.skip_rest_of_line();
  in.line("the end of METADATA's line");
  while (!in.at_end_of_text() && !in.line("a METADATA line").empty()) {
  }
}

// The size in bytes of a VTK legacy data type, 0 for one not read here.
int vtk_type_size(std::string_view type) {
  if (type == "unsigned_char" || type == "char" || type == "vtktypeint8" || type == "vtktypeuint8") return 1;
  if (type == "unsigned_short" || type == "short" || type == "vtktypeint16" || type == "vtktypeuint16") return 2;
  if (type == "unsigned_int" || type == "int" || type == "float" || type == "vtktypeint32" ||
      type == "vtktypeuint32")
    return 4;
  if (type == "unsigned_long" || type == "long" || type == "double" || type == "vtktypeint64" ||
      type == "vtktypeuint64")
    return 8;
  return 0;
}

// One big-endian binary value of `type` (vtk_type_size `size`) as a double.
double vtk_binary_value(std::uint64_t bits, std::string_view type, int size) {
  if (type == "float" || type == "double") return bits_to_real(bits, size);
  const bool is_unsigned = type.find("unsigned") == 0 || type.find("uint") != std::string_view::npos;
  if (is_unsigned) return double(bits);
  const int shift = 64 - 8 * size;  // sign-extend
  return double(static_cast<std::int64_t>(bits << shift) >> shift);
}

// `count` values of `type`: as text, or big-endian binary.
std::vector<double> read_vtk_values(ByteCursor& in, const VtkHeader& h, std::string_view type,
                                    std::size_t count, const char* what) {
  const int size = vtk_type_size(type);
  std::vector<double> values;
  values.reserve(in.capped(count, h.binary ? std::max(size, 1) : 2));
  if (h.binary) {
    in.end_binary_block();
    in.big_endian(count, size, what, [&](std::uint64_t v) { values.push_back(vtk_binary_value(v, type, size)); });
    in.end_binary_block();
  } else {
    for (std::size_t i = 0; i < count; ++i) values.push_back(in.real(what));
  }
  return values;
}

// Cell data after CELL_TYPES: the per-cell marker of the array named
// boundary_marker (tetfront's) or gmsh:physical (meshio's for Gmsh's
// physical groups), and the region of the array named region (tetfront's),
// else of gmsh:physical, from SCALARS or FIELD arrays. Reading stops, the
// rest ignored, at POINT_DATA, at other attributes (VECTORS, ...), or at a
// data type not read here. Empty where there is no such array.
struct VtkCellLabels {
  std::vector<int> markers, regions;
};

VtkCellLabels read_vtk_cell_labels(ByteCursor& in, const VtkHeader& h, std::size_t cells) {
  VtkCellLabels best;
  int best_rank = 0, best_region_rank = 0;  // 2: boundary_marker or region, 1: gmsh:physical
  const auto keep = [&](std::string_view name, const std::vector<double>& values, int line) {
    const int rank = name == "boundary_marker" ? 2 : name == "gmsh:physical" ? 1 : 0;
    const int region_rank = name == "region" ? 2 : name == "gmsh:physical" ? 1 : 0;
    if (rank <= best_rank && region_rank <= best_region_rank) return;
    std::vector<int> labels;
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (!(values[c] == std::floor(values[c]) && std::abs(values[c]) <= INT_MAX))
        in.fail_at(line, std::string(name) + " of cell " + std::to_string(c) + " is not an integer marker");
      labels.push_back(int(values[c]));
    }
    if (region_rank > best_region_rank) best.regions = labels, best_region_rank = region_rank;
    if (rank > best_rank) best.markers = std::move(labels), best_rank = rank;
  };
  bool in_cell_data = false;
  while (!in.at_end()) {
    const std::string_view keyword = in.peek();
    if (keyword == "CELL_DATA") {
      in.token("CELL_DATA");
      if (in.integer("a cell data count", 0, INT_MAX, true) != static_cast<long long>(cells))
        in.fail("CELL_DATA's count is not the number of cells, " + std::to_string(cells));
      in_cell_data = true;
    } else if (in_cell_data && keyword == "SCALARS") {
      in.token("SCALARS");
      const std::string_view name = in.token("an array name", true);
      const std::string_view type = in.token("a data type", true);
      if (vtk_type_size(type) == 0) break;
      const long long components =
          in.at_end_of_line() ? 1 : in.integer("a component count", 1, 4, true);  // 1 by default
      in.skip_rest_of_line();
      if (in.peek() == "LOOKUP_TABLE") {
        in.token("LOOKUP_TABLE");
        in.skip_rest_of_line();
      }
      const int line = in.line_number() + 1;
      const std::vector<double> values =
          read_vtk_values(in, h, type, cells * std::size_t(components), "a cell value");
      if (components == 1) keep(name, values, line);
    } else if (in_cell_data && keyword == "FIELD") {
      in.token("FIELD");
      in.token("a field name", true);
      const long long arrays = in.integer("an array count", 0, INT_MAX, true);
      in.skip_rest_of_line();
      for (long long a = 0; a < arrays; ++a) {
        const std::string_view name = in.token("an array name");
        const long long components = in.integer("a component count", 1, INT_MAX, true);
        const long long tuples = in.integer("a tuple count", 0, INT_MAX, true);
        const std::string_view type = in.token("a data type", true);
        if (vtk_type_size(type) == 0) return best;
        in.skip_rest_of_line();
        const int line = in.line_number() + 1;
        const std::vector<double> values =
            read_vtk_values(in, h, type, std::size_t(components * tuples), "a field value");
        if (components == 1 && tuples == static_cast<long long>(cells)) keep(name, values, line);
      }
    } else if (keyword == "METADATA") {
      in.token("METADATA");
      skip_vtk_metadata(in);
    } else {
      break;  // POINT_DATA, VECTORS, ...: nothing a marker needs
    }
  }
  return best;
}

// TetGen .face: "count markers", then "number a b c [d e f] [marker]" per
// face, d e f the edge nodes of a second-order mesh's faces (-o2), which
// TetGen writes in the .face too. The .face's triangles and, when it has
// them, their boundary markers and edge nodes.
std::vector<Triangle> read_tetgen_faces(std::string_view text, const std::string& name, long long base,
                                        std::size_t points, bool second_order,
                                        std::vector<int>& marker_values,
                                        std::vector<std::array<int, 3>>& edge_nodes) {
  ByteCursor faces(without_utf8_bom(text), name, true);
  const auto count = static_cast<std::size_t>(faces.integer("a face count", 0, INT_MAX));
  const long long markers = faces.integer("a boundary marker flag", 0, 1, true);
  const long long last = base + static_cast<long long>(points) - 1;
  std::vector<Triangle> triangles;
  triangles.reserve(faces.capped(count, 8));
  for (std::size_t i = 0; i < count; ++i) {
    faces.integer("a face number", LLONG_MIN, LLONG_MAX);
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = static_cast<int>(faces.integer("a node number", base, last, true) - base);
    if (second_order) {
      std::array<int, 3> e{};
      for (int& v : e) v = static_cast<int>(faces.integer("an edge node number", base, last, true) - base);
      edge_nodes.push_back(e);
    }
    if (markers) marker_values.push_back(int(faces.integer("a boundary marker", INT_MIN, INT_MAX, true)));
    triangles.push_back(t);
  }
  return triangles;
}

}  // namespace

TetMesh parse_vtk_legacy(std::string_view bytes, const std::string& name) {
  ByteCursor in(without_utf8_bom(bytes), name, false);
  const VtkHeader header = read_vtk_header(in);
  TetMesh mesh;
  bool have_points = false;
  std::vector<std::vector<long long>> cells;
  bool have_cells = false, have_types = false;
  std::vector<std::size_t> triangle_cells;  // the cells that are triangles, in order
  std::vector<std::size_t> tet_cells;       // and those that are tets
  while (!in.at_end() && !have_types) {
    const std::string_view keyword = in.token("a section keyword");
    if (keyword == "POINTS") {
      if (have_points) in.fail("a second POINTS section");
      read_vtk_points(in, header, mesh);
      have_points = true;
    } else if (keyword == "CELLS") {
      if (!have_points) in.fail("CELLS before POINTS");
      if (have_cells) in.fail("a second CELLS section");
      cells = read_vtk_cells(in, header, mesh.points.size());
      have_cells = true;
    } else if (keyword == "CELL_TYPES") {
      if (!have_cells) in.fail("CELL_TYPES before CELLS");
      const std::vector<long long> types = read_vtk_types(in, header, cells.size());
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const auto& v = cells[c];
        const char* mixed = nullptr;
        const VtkCellKind kind = add_vtk_cell(mesh, types[c], v.data(), std::int64_t(v.size()), mixed);
        if (mixed) in.fail("cell " + std::to_string(c) + ": " + mixed);
        if (kind == VtkCellKind::triangle) triangle_cells.push_back(c);
        if (kind == VtkCellKind::tet) tet_cells.push_back(c);
        if (kind == VtkCellKind::other && !is_vtk_point_or_line(types[c]))
          in.fail("cell " + std::to_string(c) + " of type " + std::to_string(types[c]) + " with " +
                  std::to_string(v.size()) +
                  " vertices is not supported (tets and triangles, linear or quadratic, points, lines are)");
      }
      have_types = true;
    } else if (keyword == "METADATA") {
      skip_vtk_metadata(in);
    } else if (keyword == "FIELD") {
      in.fail(printable(keyword) + " before CELL_TYPES is not supported");
    } else {
      in.fail("unexpected keyword '" + printable(keyword) + "'");
    }
  }
  if (!have_points) in.fail("no POINTS section");
  if (!have_types) in.fail(have_cells ? "no CELL_TYPES section" : "no CELLS section");
  const VtkCellLabels labels = read_vtk_cell_labels(in, header, cells.size());
  if (!labels.markers.empty() && triangle_cells.size() == mesh.boundary.size())
    for (const std::size_t c : triangle_cells) mesh.boundary_markers.push_back(labels.markers[c]);
  if (!labels.regions.empty())
    for (const std::size_t c : tet_cells) mesh.tet_regions.push_back(labels.regions[c]);
  complete_boundary(mesh, name);
  return mesh;
}

TetMesh parse_tetgen(std::string_view node, const std::string& node_name, std::string_view ele,
                     const std::string& ele_name, std::string_view face, const std::string& face_name) {
  TetMesh mesh;
  ByteCursor nodes(without_utf8_bom(node), node_name, true);
  const auto count = static_cast<std::size_t>(nodes.integer("a node count", 0, INT_MAX));
  if (nodes.integer("a dimension", 0, INT_MAX, true) != 3) nodes.fail("only dimension 3 is supported");
  const long long attributes = nodes.integer("an attribute count", 0, 1000, true);
  const long long markers = nodes.integer("a boundary marker flag", 0, 1, true);
  mesh.points.reserve(nodes.capped(count, 8));
  long long base = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const long long index = nodes.integer("a node number", 0, LLONG_MAX - INT_MAX);
    if (i == 0) base = index;
    if (index != base + static_cast<long long>(i))
      nodes.fail("node number " + std::to_string(index) + ", expected " + std::to_string(base + i));
    const double x = nodes.real("a coordinate", true), y = nodes.real("a coordinate", true), z = nodes.real("a coordinate", true);
    for (long long k = 0; k < attributes + markers; ++k) nodes.real("an attribute or marker", true);
    mesh.points.push_back({x, y, z});
  }
  ByteCursor tets(without_utf8_bom(ele), ele_name, true);
  const auto tet_count = static_cast<std::size_t>(tets.integer("a tet count", 0, INT_MAX));
  const long long corners = tets.integer("nodes per tet", 4, 10, true);
  if (corners != 4 && corners != 10) tets.fail("nodes per tet must be 4 or 10");
  const long long tet_attributes = tets.integer("an attribute count", 0, 1000, true);
  mesh.tets.reserve(tets.capped(tet_count, 10));
  bool integral_regions = true;
  const long long last = base + static_cast<long long>(mesh.points.size()) - 1;
  for (std::size_t i = 0; i < tet_count; ++i) {
    tets.integer("a tet number", LLONG_MIN, LLONG_MAX);
    Tet t;
    for (int k = 0; k < 4; ++k) t[k] = static_cast<int>(tets.integer("a node number", base, last, true) - base);
    if (corners == 10) {
      std::array<int, 6> edges{};
      for (int k = 0; k < 6; ++k)
        edges[elements::kTetgenTetEdges[k]] =
            static_cast<int>(tets.integer("a node number", base, last, true) - base);
      mesh.tet_edge_nodes.push_back(edges);
    }
    for (long long k = 0; k < tet_attributes; ++k) {
      const double attribute = tets.real("an attribute", true);
      // The first attribute is the region (TetGen -A), when it is an integer.
      if (k == 0) integral_regions &= attribute == std::floor(attribute) && std::abs(attribute) <= INT_MAX;
      if (k == 0 && integral_regions) mesh.tet_regions.push_back(int(attribute));
    }
    mesh.tets.push_back(t);
  }
  if (!integral_regions) mesh.tet_regions.clear();
  if (!face_name.empty())
    mesh.boundary = read_tetgen_faces(face, face_name, base, mesh.points.size(), corners == 10,
                                      mesh.boundary_markers, mesh.boundary_edge_nodes);
  complete_boundary(mesh, face_name.empty() ? ele_name : face_name);
  return mesh;
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

SideFile open_abaqus_include(const std::string& input, const std::string& including) {
  namespace fs = std::filesystem;
  const fs::path given(input);
  fs::path path = given;
  if (given.is_relative()) {
    const fs::path beside = fs::path(including).parent_path() / given;
    std::error_code ignored;  // an unreadable folder is told by the open below
    if (fs::exists(beside, ignored) || !fs::exists(given, ignored)) path = beside;
  }
  return read_side_file(path.lexically_normal().string());
}

SideFile read_side_file(const std::string& path) {
  SideFile file;
  file.name = path;
  std::string why;
  if (!read_whole_file(file.name, file.bytes, why)) file.error = file.name + ": " + why;
  return file;
}

// Every format the writers write is read back, and no other.
bool is_checkable_mesh(const std::string& path) { return is_written_mesh_extension(path); }

TetMesh read_checkable_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".vtk") return parse_vtk_legacy(read_whole_file(path), path);
  if (ext == ".inp") return parse_abaqus(read_whole_file(path), path, open_abaqus_include);
  if (ext == ".node" || ext == ".ele") {
    const std::string node = sibling_path(path, ".node", ".NODE");
    const std::string ele = sibling_path(path, ".ele", ".ELE");
    const std::string face = sibling_path(path, ".face", ".FACE");
    if (!std::filesystem::exists(face))
      return parse_tetgen(read_whole_file(node), node, read_whole_file(ele), ele);
    return parse_tetgen(read_whole_file(node), node, read_whole_file(ele), ele,
                        read_whole_file(face), face);
  }
  return read_tet_mesh(path);
}

}  // namespace tetfront::io
