// Abaqus / CalculiX input (.inp) as a tet mesh: *NODE and the *ELEMENT
// blocks of tets (C3D4 or C3D10, any variant: H, M, T, ...) and triangles
// (S3, CPS3, M3D3, ..., 3 or 6 nodes: the boundary). Other element types
// and keywords are skipped with their data; *INCLUDE is refused.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "elements/second_order.h"
#include "io/read_tet_formats.h"
#include "io/tet_mesh_io.h"
#include "io/text_encoding.h"

namespace tetfront::io {
namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// The lines of the file with their numbers; a data line may continue on the
// next when it ends with a comma.
class InpLines {
 public:
  InpLines(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line_) + ": error: " + what);
  }
  // The next line that is not a comment ("**") nor blank; false at the end.
  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      line = trimmed(text_.substr(pos_, end - pos_));
      pos_ = end + 1;
      ++line_;
      if (!line.empty() && line.rfind("**", 0) != 0) return true;
    }
    return false;
  }
  // Leaves `line` to be read again by next().
  void put_back(std::string_view line) {
    pos_ = std::size_t(line.data() - text_.data());
    --line_;
  }
  // A data line's fields, with its continuation lines.
  std::vector<std::string_view> fields(std::string_view line) {
    std::vector<std::string_view> out;
    for (;;) {
      std::size_t start = 0;
      for (std::size_t comma; (comma = line.find(',', start)) != std::string_view::npos; start = comma + 1)
        out.push_back(trimmed(line.substr(start, comma - start)));
      const std::string_view last = trimmed(line.substr(start));
      if (!last.empty()) {
        out.push_back(last);
        return out;
      }
      if (!next(line) || line.front() == '*') fail("a data line ends with a comma and nothing follows");
    }
  }
  long long integer(std::string_view s, const char* what) const {
    long long v = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (error != std::errc() || end != s.data() + s.size())
      fail(std::string("expected ") + what + " (an integer), found '" + std::string(s.substr(0, 32)) + "'");
    return v;
  }
  double real(std::string_view s) const {
    const std::string_view digits = !s.empty() && s[0] == '+' ? s.substr(1) : s;
    double v = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (error != std::errc() || end != digits.data() + digits.size())
      fail("expected a coordinate (a number), found '" + std::string(s.substr(0, 32)) + "'");
    return v;
  }

 private:
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

// A keyword line's name ("*ELEMENT" -> "ELEMENT") and its TYPE= value.
struct Keyword {
  std::string name, type;
};

Keyword parse_keyword(std::string_view line) {
  Keyword k;
  const std::string text = upper(line.substr(1));
  const std::size_t comma = text.find(',');
  k.name = std::string(trimmed(text.substr(0, comma)));
  for (std::size_t at = comma; at != std::string::npos;) {
    const std::size_t next = text.find(',', at + 1);
    const std::string_view param = trimmed(std::string_view(text).substr(at + 1, next - at - 1));
    if (param.rfind("TYPE", 0) == 0) {
      const std::size_t eq = param.find('=');
      if (eq != std::string_view::npos) k.type = std::string(trimmed(param.substr(eq + 1)));
    }
    at = next;
  }
  return k;
}

// Nodes of a tet (4 or 10) or triangle (3 or 6) element type; 0 for others.
int element_nodes(const std::string& type) {
  if (type.rfind("C3D4", 0) == 0) return 4;
  if (type.rfind("C3D10", 0) == 0) return 10;
  for (const char* t3 : {"S3", "CPS3", "CPE3", "M3D3", "SFM3D3", "STRI3", "R3D3", "DS3", "SFM3D3"})
    if (type == t3) return 3;
  for (const char* t6 : {"STRI65", "CPS6", "CPE6", "M3D6", "SFM3D6", "DS6", "S6"})
    if (type == t6) return 6;
  return 0;
}

struct Reader {
  InpLines& in;
  TetMesh mesh;
  std::unordered_map<long long, int> index_of_node;
  std::vector<std::pair<std::vector<long long>, int>> elements;  // node ids, line; resolved at the end

  void read_nodes() {
    std::string_view line;
    while (in.next(line)) {
      if (line.front() == '*') return in.put_back(line);
      const std::vector<std::string_view> f = in.fields(line);
      if (f.size() < 4) in.fail("a node needs an id and 3 coordinates");
      const long long id = in.integer(f[0], "a node id");
      if (!index_of_node.emplace(id, int(mesh.points.size())).second)
        in.fail("node " + std::to_string(id) + " is defined twice");
      mesh.points.push_back({in.real(f[1]), in.real(f[2]), in.real(f[3])});
    }
  }

  void read_elements(int nodes) {
    std::string_view line;
    while (in.next(line)) {
      if (line.front() == '*') return in.put_back(line);
      const std::vector<std::string_view> f = in.fields(line);
      if (nodes == 0) continue;  // an element type that is neither a tet nor a triangle
      if (int(f.size()) != 1 + nodes)
        in.fail("an element of " + std::to_string(nodes) + " nodes has " + std::to_string(f.size() - 1));
      std::vector<long long> ids;
      for (int k = 1; k <= nodes; ++k) ids.push_back(in.integer(f[k], "a node id"));
      add_element(ids);
    }
  }

  int node(long long id) {
    const auto it = index_of_node.find(id);
    if (it == index_of_node.end()) in.fail("unknown node " + std::to_string(id));
    return it->second;
  }

  // Elements name nodes defined so far (Abaqus allows later ones; writers put
  // *NODE first).
  void add_element(const std::vector<long long>& ids) {
    std::vector<int> v;
    for (long long id : ids) v.push_back(node(id));
    const bool tet = v.size() == 4 || v.size() == 10, second = v.size() == 10 || v.size() == 6;
    const char* mixed = tet ? elements::mixed_tet_order(mesh, second)
                            : elements::mixed_triangle_order(mesh, second);
    if (mixed) in.fail(mixed);
    if (tet) {
      mesh.tets.push_back({v[0], v[1], v[2], v[3]});
      if (second) {
        std::array<int, 6> edges{};
        for (int k = 0; k < 6; ++k) edges[elements::kVtkTetEdges[k]] = v[4 + k];  // C3D10's
        mesh.tet_edge_nodes.push_back(edges);
      }
    } else {
      mesh.boundary.push_back({v[0], v[1], v[2]});
      if (second) mesh.boundary_edge_nodes.push_back({v[3], v[4], v[5]});
    }
  }

  void skip_data() {
    std::string_view line;
    while (in.next(line))
      if (line.front() == '*') return in.put_back(line);
  }
};

}  // namespace

TetMesh parse_abaqus(std::string_view text, const std::string& name) {
  InpLines in(without_utf8_bom(text), name);
  Reader r{in, {}, {}, {}};
  std::string_view line;
  bool any_node = false;
  while (in.next(line)) {
    if (line.front() != '*') in.fail("data outside a keyword block");
    const Keyword k = parse_keyword(line);
    if (k.name == "NODE") {
      r.read_nodes();
      any_node = true;
    } else if (k.name == "ELEMENT") {
      if (k.type.empty()) in.fail("*ELEMENT without TYPE=");
      r.read_elements(element_nodes(k.type));
    } else if (k.name == "INCLUDE") {
      in.fail("*INCLUDE is not read: give the included file's contents in one file");
    } else {
      r.skip_data();
    }
  }
  if (!any_node) in.fail("no *NODE block");
  complete_boundary(r.mesh, name);
  return std::move(r.mesh);
}

}  // namespace tetfront::io
