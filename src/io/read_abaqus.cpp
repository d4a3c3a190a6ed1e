// Abaqus / CalculiX input (.inp) as a tet mesh: *NODE and the *ELEMENT
// blocks of tets (C3D4 or C3D10, any variant: H, M, T, ...) and triangles
// (S3, CPS3, M3D3, ..., 3 or 6 nodes: the boundary). The boundary's markers
// come from element sets (*ELEMENT's ELSET=, *ELSET) and element-face
// surfaces (*SURFACE, TYPE=ELEMENT) that hold boundary triangles. Other
// element types and keywords are skipped with their data. *INCLUDE inserts
// its file's lines.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "elements/second_order.h"
#include "io/abaqus_faces.h"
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

// Where a line is: which file (0 the one read, then each *INCLUDE'd file in
// the order met) and its line there.
struct InpPlace {
  int source = 0;
  int line = 0;
};

// Included files nest at most this deep (a file that includes itself through
// links it cannot be told apart from stops here).
constexpr int kMaxIncludeDepth = 32;

// The lines of the file with their numbers; a data line may continue on the
// next when it ends with a comma. An *INCLUDE line is replaced by the lines
// of its file, as Abaqus does, so a block's data may come from one.
class InpLines {
 public:
  InpLines(std::string_view text, const std::string& name, const AbaqusIncludeOpener& open)
      : open_(open) {
    sources_.push_back({name, ""});
    frames_.push_back({text, 0, 0, 0});
  }

  [[noreturn]] void fail(const std::string& what) const { fail_at(place(), what); }
  [[noreturn]] void fail_at(InpPlace at, const std::string& what) const {
    const Source& s = sources_[std::size_t(at.source)];
    throw InputError(s.name + ":" + std::to_string(at.line) + ": error: " + what + s.included_at);
  }
  InpPlace place() const { return {frames_.back().source, frames_.back().line}; }
  // The next line that is not a comment ("**") nor blank; false at the end.
  bool next(std::string_view& line) {
    for (;;) {
      Frame& f = frames_.back();
      if (f.pos >= f.text.size()) {
        if (frames_.size() == 1) return false;
        frames_.pop_back();  // back in the including file, after its *INCLUDE line
        continue;
      }
      const std::size_t end = std::min(f.text.find('\n', f.pos), f.text.size());
      line = trimmed(f.text.substr(f.pos, end - f.pos));
      f.pos = end + 1;
      ++f.line;
      if (line.empty() || line.rfind("**", 0) == 0) continue;
      if (!is_include(line)) return true;
      include(line);
    }
  }
  // Leaves `line` (the last next() gave) to be read again by next().
  void put_back(std::string_view line) {
    Frame& f = frames_.back();
    f.pos = std::size_t(line.data() - f.text.data());
    --f.line;
  }
  // A data line's fields, without continuation (set lines may end in a
  // comma: Gmsh's do), empty ones dropped.
  static std::vector<std::string_view> own_fields(std::string_view line) {
    std::vector<std::string_view> out;
    for (std::size_t start = 0; start <= line.size();) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      const std::string_view field = trimmed(line.substr(start, comma - start));
      if (!field.empty()) out.push_back(field);
      start = comma + 1;
    }
    return out;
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
  struct Source {
    std::string name;
    std::string included_at;  // " (included at a.inp:3)", or empty for the file read
  };
  struct Frame {
    std::string_view text;
    std::size_t pos;
    int line;
    int source;
  };

  static bool is_include(std::string_view line);
  void include(std::string_view line);

  const AbaqusIncludeOpener& open_;
  std::vector<Source> sources_;
  std::vector<Frame> frames_;  // the file read, then the includes under way
  std::vector<std::unique_ptr<std::string>> texts_;  // included files' bytes (frames view them)
};

// The file an *INCLUDE names: its INPUT= value, case kept, quotes taken off
// (a quoted name may hold commas); empty without one.
std::string include_input(std::string_view line) {
  for (std::size_t at = line.find(','); at < line.size();) {
    std::size_t end = at + 1;
    for (bool quoted = false; end < line.size() && (quoted || line[end] != ','); ++end)
      if (line[end] == '"') quoted = !quoted;
    const std::string_view param = trimmed(line.substr(at + 1, end - at - 1));
    const std::size_t eq = param.find('=');
    if (eq != std::string_view::npos && upper(trimmed(param.substr(0, eq))) == "INPUT") {
      std::string_view value = trimmed(param.substr(eq + 1));
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
        value = value.substr(1, value.size() - 2);
      return std::string(value);
    }
    at = end;
  }
  return "";
}

bool InpLines::is_include(std::string_view line) {
  if (line.front() != '*' || line.rfind("**", 0) == 0) return false;
  const std::string_view name = line.substr(1, std::min(line.find(','), line.size()) - 1);
  return upper(trimmed(name)) == "INCLUDE";
}

void InpLines::include(std::string_view line) {
  const std::string input = include_input(line);
  if (input.empty()) fail("*INCLUDE without INPUT=");
  if (!open_) fail("*INCLUDE is not read from text in memory: read the .inp from its file");
  if (int(frames_.size()) > kMaxIncludeDepth)
    fail("*INCLUDE files nest deeper than " + std::to_string(kMaxIncludeDepth));
  const InpPlace at = place();
  const std::string including = sources_[std::size_t(at.source)].name;
  SideFile file = open_(input, including);
  if (!file.error.empty()) fail("*INCLUDE, INPUT=" + input + ": " + file.error);
  for (const Frame& f : frames_)
    if (sources_[std::size_t(f.source)].name == file.name)
      fail("*INCLUDE of " + file.name + " inside itself");
  sources_.push_back({file.name, " (included at " + including + ":" + std::to_string(at.line) + ")"});
  texts_.push_back(std::make_unique<std::string>(std::move(file.bytes)));
  frames_.push_back({without_utf8_bom(*texts_.back()), 0, 0, int(sources_.size()) - 1});
}

// A keyword line's name ("*ELEMENT" -> "ELEMENT") and the parameters read:
// TYPE=, ELSET=, NAME= and GENERATE, upper-cased (Abaqus ignores case).
struct Keyword {
  std::string name, type, elset, set_name;
  bool generate = false;
};

Keyword parse_keyword(std::string_view line) {
  Keyword k;
  const std::string text = upper(line.substr(1));
  const std::size_t comma = text.find(',');
  k.name = std::string(trimmed(text.substr(0, comma)));
  for (std::size_t at = comma; at != std::string::npos;) {
    const std::size_t next = text.find(',', at + 1);
    const std::string_view param = trimmed(std::string_view(text).substr(at + 1, next - at - 1));
    const std::size_t eq = param.find('=');
    const std::string_view key = trimmed(param.substr(0, eq));
    const std::string value = eq == std::string_view::npos ? "" : std::string(trimmed(param.substr(eq + 1)));
    if (key == "TYPE") k.type = value;
    else if (key == "ELSET") k.elset = value;
    else if (key == "NAME") k.set_name = value;
    else if (key == "GENERATE") k.generate = true;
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

// A set's marker: the number its name ends in ("PhysicalSurface7", Gmsh's
// physical group; "Surface3", its entity; "boundary_7", tetfront's own;
// "boundary_minus_2" is -2), or none (0 digits).
std::optional<int> marker_in_name(const std::string& name) {
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  if (digits == name.size() || name.size() - digits > 9) return std::nullopt;
  const int n = std::stoi(name.substr(digits));
  const bool minus = name.size() >= 7 && name.compare(digits - std::min<std::size_t>(digits, 7),
                                                      std::min<std::size_t>(digits, 7), "_MINUS_") == 0;
  return minus ? -n : n;
}

// An element set or surface as read, resolved once every element is known:
// the ids element, element + step, ..., last, or a set's name; for a
// surface, with a face.
struct SetEntry {
  long long element = 0, last = 0, step = 1;
  std::string set;
  int face = 0;  // surfaces: the face number 1-4 (S1-S4)
  InpPlace line;
  std::optional<int> index;  // known already: a member of its *ELEMENT block's ELSET=

  static SetEntry ids(long long first, long long last, long long step, InpPlace line) {
    SetEntry e;
    e.element = first, e.last = last, e.step = step, e.line = line;
    return e;
  }
  static SetEntry named(std::string set, InpPlace line) {
    SetEntry e;
    e.set = std::move(set), e.line = line;
    return e;
  }
  static SetEntry known(long long id, int index, InpPlace line) {
    SetEntry e = ids(id, id, 1, line);
    e.index = index;
    return e;
  }
};

// element_of's value for an id that two elements have (Abaqus forbids it;
// it matters only where a set names that id).
constexpr int kTwoElements = -1000000000 - 1;

struct Reader {
  explicit Reader(InpLines& lines) : in(lines) {}

  InpLines& in;
  TetMesh mesh;
  std::unordered_map<long long, int> index_of_node;
  // Per element id: its tet (>= 0), boundary triangle (-2 - i) or -1 for an
  // element of a type not read (a beam's, say).
  std::unordered_map<long long, int> element_of;
  // Element sets and surfaces by name, and the names in order of definition.
  std::map<std::string, std::vector<SetEntry>> elsets, surfaces;
  std::vector<std::pair<std::string, bool>> defined;  // (name, is a surface)
  // Resolved sets; a cap on their members in all (sets of sets of ... of
  // the same elements could grow quadratically).
  static constexpr std::size_t kMaxResolvedMembers = 50000000;
  mutable std::map<std::string, std::vector<int>> memo_;
  mutable std::set<std::string> resolving_;
  mutable std::size_t members_resolved_ = 0;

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

  void read_elements(int nodes, const std::string& elset) {
    std::vector<SetEntry>* set = elset.empty() ? nullptr : &define(elsets, elset, false);
    std::string_view line;
    while (in.next(line)) {
      if (line.front() == '*') return in.put_back(line);
      const std::vector<std::string_view> f = in.fields(line);
      const long long id = in.integer(f[0], "an element id");
      const bool tet = nodes == 4 || nodes == 10;
      const int index = nodes == 0 ? -1 : tet ? int(mesh.tets.size()) : -2 - int(mesh.boundary.size());
      const auto [known, added] = element_of.emplace(id, index);
      if (!added) known->second = kTwoElements;
      if (set) set->push_back(SetEntry::known(id, index, in.place()));
      if (nodes == 0) continue;  // an element type that is neither a tet nor a triangle
      if (int(f.size()) != 1 + nodes)
        in.fail("an element of " + std::to_string(nodes) + " nodes has " + std::to_string(f.size() - 1));
      std::vector<long long> ids;
      for (int k = 1; k <= nodes; ++k) ids.push_back(in.integer(f[k], "a node id"));
      add_element(ids);
    }
  }

  std::vector<SetEntry>& define(std::map<std::string, std::vector<SetEntry>>& sets,
                                const std::string& name, bool surface) {
    if (name.empty()) in.fail(surface ? "*SURFACE without NAME=" : "*ELSET without ELSET=");
    const auto [it, added] = sets.try_emplace(name);
    if (added) defined.emplace_back(name, surface);
    return it->second;
  }

  // *ELSET data: element ids or set names, or with GENERATE first, last,
  // step triples.
  void read_elset(const Keyword& k) {
    std::vector<SetEntry>& set = define(elsets, k.elset, false);
    std::string_view line;
    while (in.next(line)) {
      if (line.front() == '*') return in.put_back(line);
      const std::vector<std::string_view> f = InpLines::own_fields(line);
      if (k.generate) {
        if (f.size() < 2 || f.size() > 3) in.fail("*ELSET, GENERATE needs first, last[, step]");
        const long long first = in.integer(f[0], "an element id"), last = in.integer(f[1], "an element id");
        const long long step = f.size() == 3 ? in.integer(f[2], "a step") : 1;
        if (first < 0 || step <= 0 || last < first) in.fail("bad *ELSET, GENERATE range");
        set.push_back(SetEntry::ids(first, last, step, in.place()));  // expanded when resolved
        continue;
      }
      for (std::string_view field : f) {
        if (std::isdigit(static_cast<unsigned char>(field[0])) || field[0] == '-') {
          const long long id = in.integer(field, "an element id");
          set.push_back(SetEntry::ids(id, id, 1, in.place()));
        } else {
          set.push_back(SetEntry::named(upper(field), in.place()));
        }
      }
    }
  }

  // *SURFACE, TYPE=ELEMENT data: "element id or set name, Sn".
  void read_surface(const Keyword& k) {
    if (!k.type.empty() && k.type != "ELEMENT") return skip_data();  // TYPE=NODE and others
    std::vector<SetEntry>& surface = define(surfaces, k.set_name, true);
    std::string_view line;
    while (in.next(line)) {
      if (line.front() == '*') return in.put_back(line);
      const std::vector<std::string_view> f = InpLines::own_fields(line);
      const std::string label = f.size() == 2 ? upper(f[1]) : "";
      if (label.size() != 2 || label[0] != 'S' || label[1] < '1' || label[1] > '4')
        in.fail("a *SURFACE line needs an element (or element set) and a face S1-S4");
      SetEntry e = SetEntry::named(upper(f[0]), in.place());
      if (std::isdigit(static_cast<unsigned char>(f[0][0]))) {
        const long long id = in.integer(f[0], "an element id");
        e = SetEntry::ids(id, id, 1, in.place());
      }
      e.face = label[1] - '0';
      surface.push_back(e);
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

  // The elements (element_of's values) that set `name` holds, directly or
  // through the sets it names, each set resolved once (memo) without
  // recursion; a set met again while it is being resolved adds nothing.
  const std::vector<int>& elements_of_set(const std::string& name, InpPlace line) const {
    std::vector<std::pair<std::string, InpPlace>> pending = {{name, line}};
    while (!pending.empty()) {
      const auto [set_name, at] = pending.back();
      const auto it = elsets.find(set_name);
      if (it == elsets.end()) in.fail_at(at, "unknown element set " + set_name);
      if (memo_.count(set_name)) {
        pending.pop_back();
        continue;
      }
      // First the sets it names that are not resolved yet (nor under way).
      bool ready = true;
      if (resolving_.insert(set_name).second)
        for (const SetEntry& e : it->second)
          if (!e.set.empty() && !memo_.count(e.set) && !resolving_.count(e.set)) {
            pending.emplace_back(e.set, e.line);
            ready = false;
          }
      if (!ready) continue;
      std::vector<int> members;
      for (const SetEntry& e : it->second) add_members(e, set_name, members);
      members_resolved_ += members.size();
      if (members_resolved_ > kMaxResolvedMembers + 8 * element_of.size())
        in.fail_at(at, "element sets nest too deeply to resolve (set " + set_name + ")");
      memo_.emplace(set_name, std::move(members));
      pending.pop_back();
    }
    return memo_.at(name);
  }

  void add_members(const SetEntry& e, const std::string& set, std::vector<int>& out) const {
    if (!e.set.empty()) {
      const auto named = memo_.find(e.set);
      if (named != memo_.end()) out.insert(out.end(), named->second.begin(), named->second.end());
      return;  // else under way: a cycle adds nothing
    }
    if (e.index) return out.push_back(*e.index);
    // A GENERATE range holds only defined elements: no longer than they are many.
    if ((e.last - e.element) / e.step >= static_cast<long long>(element_of.size()))
      in.fail_at(e.line, "*ELSET, GENERATE range of set " + set + " is longer than the elements defined");
    for (long long id = e.element; id <= e.last; id += e.step) out.push_back(element_index(id, e.line, set));
  }

  int element_index(long long id, InpPlace line, const std::string& set) const {
    const auto it = element_of.find(id);
    if (it == element_of.end())
      in.fail_at(line, "unknown element " + std::to_string(id) + " in set " + set);
    if (it->second == kTwoElements)
      in.fail_at(line, "element " + std::to_string(id) + " of set " + set + " is defined twice");
    return it->second;
  }

  // The boundary triangles that surface `name` names by tet face.
  std::vector<int> triangles_of_surface(const std::string& name,
                                        const std::map<std::array<int, 3>, int>& triangle_at) const {
    std::vector<int> out;
    auto add = [&](int tet, int face, InpPlace line) {
      if (tet < 0) in.fail_at(line, "a face of *SURFACE " + name + " is not on a tet");
      const int opposite = kAbaqusCornerOpposite[face - 1];
      std::array<int, 3> corners{};
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != opposite) corners[j++] = mesh.tets[tet][i];
      std::sort(corners.begin(), corners.end());
      const auto it = triangle_at.find(corners);
      if (it != triangle_at.end()) out.push_back(it->second);  // else an inner face: no marker
    };
    for (const SetEntry& e : surfaces.at(name)) {
      if (e.set.empty()) {
        add(element_index(e.element, e.line, name), e.face, e.line);
        continue;
      }
      for (int member : elements_of_set(e.set, e.line)) add(member, e.face, e.line);
    }
    return out;
  }

  // Each boundary triangle's marker: that of the last set or surface in the
  // file that holds it (0 if none does, when some do).
  void assign_markers() {
    std::map<std::array<int, 3>, int> triangle_at;
    for (int i = 0; i < int(mesh.boundary.size()); ++i) {
      std::array<int, 3> key = mesh.boundary[i];
      std::sort(key.begin(), key.end());
      triangle_at.emplace(key, i);
    }
    std::vector<std::vector<int>> held(defined.size());
    int largest = 0;
    for (std::size_t d = 0; d < defined.size(); ++d) {
      const auto& [name, surface] = defined[d];
      if (surface) {
        held[d] = triangles_of_surface(name, triangle_at);
      } else {
        for (int member : elements_of_set(name, InpPlace{}))
          if (member <= -2) held[d].push_back(-2 - member);  // a boundary triangle
      }
      if (!held[d].empty()) largest = std::max(largest, marker_in_name(name).value_or(0));
    }
    std::vector<int> markers(mesh.boundary.size(), 0);
    bool any = false;
    int next_unnumbered = largest + 1;  // sets named without a number, in file order
    for (std::size_t d = 0; d < defined.size(); ++d) {
      if (held[d].empty()) continue;
      const std::optional<int> number = marker_in_name(defined[d].first);
      const int marker = number ? *number : next_unnumbered++;
      for (int i : held[d]) markers[i] = marker;
      any = true;
    }
    if (any) mesh.boundary_markers = std::move(markers);
  }

  // Tet regions from the element sets named REGION_L (or REGION_MINUS_L), as
  // tetfront writes them; a tet in none is in region 1. None when every tet
  // ends in region 1 (complete_boundary's rule).
  void assign_regions() {
    std::vector<int> regions(mesh.tets.size(), 1);
    for (const auto& [name, surface] : defined) {
      if (surface || name.rfind("REGION_", 0) != 0) continue;
      const std::optional<int> label = marker_in_name(name);
      if (!label || name.find_first_not_of("0123456789", name.rfind('_') + 1) != std::string::npos)
        continue;
      for (int member : elements_of_set(name, InpPlace{}))
        if (member >= 0) regions[member] = *label;
    }
    if (std::any_of(regions.begin(), regions.end(), [](int r) { return r != 1; }))
      mesh.tet_regions = std::move(regions);
  }

  void skip_data() {
    std::string_view line;
    while (in.next(line))
      if (line.front() == '*') return in.put_back(line);
  }
};

}  // namespace

TetMesh parse_abaqus(std::string_view text, const std::string& name,
                     const AbaqusIncludeOpener& open_include) {
  InpLines in(without_utf8_bom(text), name, open_include);
  Reader r(in);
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
      r.read_elements(element_nodes(k.type), k.elset);
    } else if (k.name == "ELSET") {
      r.read_elset(k);
    } else if (k.name == "SURFACE") {
      r.read_surface(k);
    } else {
      r.skip_data();
    }
  }
  if (!any_node) in.fail("no *NODE block");
  complete_boundary(r.mesh, name);
  r.assign_markers();
  r.assign_regions();
  return std::move(r.mesh);
}

}  // namespace tetfront::io
