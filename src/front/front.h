// The front F_Ω (paper Def. 1): the oriented triangles that bound the
// unmeshed region. Each face is stored so that the unmeshed region lies on
// its positive side: a tet (v0, v1, v2, p) on it is positive for p there.
// Faces are never reused: ids grow, so heap order ties break
// deterministically.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/chunked_store.h"
#include "kernel.h"
#include "search/tree_or_grid.h"

namespace tetfront::front {

// A face's bounding box in floats, as offsets from the front's origin,
// rounded outwards: it holds the double box (every use is a filter before an
// exact test), in 24 bytes instead of 48. Relative to an origin inside the
// surface, a part far from (0, 0, 0) keeps boxes as tight as near it.
struct CompactBox {
  float low[3], high[3];
};

struct FrontFace {
  std::array<int, 3> v;
  bool alive;  // here, not last: 48 bytes, not 56
  double area;
  CompactBox offsets;  // read through Front::box
};
static_assert(sizeof(FrontFace) == 48, "every face ever made is kept: keep it small");

// The test that failed a candidate: validity V1-V2, or one of Q2-Q7.
enum class FailedTest : std::uint8_t {
  validity,         // V1-V2: fails at every level
  face_point,       // Q2, measure: d_fp
  edge_point,       // Q3, measure: d_lp
  edge_edge,        // Q4, measure: d_ll
  point_face,       // Q5, measure: d_pf
  face_edge_angle,  // Q6, measure: sin θ_fl
  face_face_angle,  // Q7, measure: θ_ff
};

// What a failed candidate's verdict rests on (see stages::Failure): a front
// face, a front node or a front edge. While it stays on the front, so does
// the failure: the value measured on it does not change.
struct Blocker {
  enum class Kind : std::uint8_t { none, face, node, edge };
  Kind kind = Kind::none;
  int a = -1, b = -1;  // the face; the node; the edge's ends, a < b

  static Blocker face(int f) { return {Kind::face, f, -1}; }
  static Blocker node(int v) { return {Kind::node, v, -1}; }
  static Blocker edge(int u, int w) { return {Kind::edge, u < w ? u : w, u < w ? w : u}; }
  bool some() const { return kind != Kind::none; }
};

class Front {
 public:
  explicit Front(const std::vector<Point>& points) : points_(points) {}

  // Where the faces' compact boxes are measured from; set before the first
  // face is added (the centre of the surface's box, say).
  void set_origin(const Point& origin) { origin_ = origin; }
  // Index the nodes and faces in grids over `domain`, of cells `node_cell`
  // and `face_cell` wide, instead of R-trees (search/grid_index.h: for a
  // uniform size). Call before the first face is added. The answers are the
  // same.
  void use_grid(const CGAL::Bbox_3& domain, double node_cell, double face_cell);

  // Adds face (a, b, c), or, when its reverse is on the front, removes that
  // reverse instead (the two close on each other). Returns the new face's id,
  // or -1 if it closed an existing face.
  int add_or_close(int a, int b, int c);

  void remove(int face);

  // The alive face with vertex set {a, b, c}, or -1.
  int find(int a, int b, int c) const;

  // A key of the undirected edge {a, b}.
  static std::uint64_t edge_key(int a, int b);

  // Number of alive faces using edge {a, b}.
  int edge_count(int a, int b) const;

  bool alive(int face) const { return faces_[face].alive; }
  // Whether the blocker's face, node or edge is on the front.
  bool on_front(const Blocker& b) const;
  // The alive faces that have vertex v.
  const std::vector<int>& faces_around(int v) const {
    return v < int(stars_.size()) ? stars_[v].faces : no_faces_;
  }
  const FrontFace& face(int id) const { return faces_[id]; }
  // A box that contains face `id` (its double box, or slightly more).
  CGAL::Bbox_3 box(int id) const {
    const CompactBox& b = faces_[id].offsets;
    return {origin_.x() + b.low[0],  origin_.y() + b.low[1],  origin_.z() + b.low[2],
            origin_.x() + b.high[0], origin_.y() + b.high[1], origin_.z() + b.high[2]};
  }
  std::size_t size() const { return alive_count_; }
  std::vector<int> alive_faces() const;

  // Appends the alive faces whose boxes meet `box`.
  void faces_near(const CGAL::Bbox_3& box, std::vector<int>& out) const { index_.query(box, out); }
  // Appends the front nodes (vertices of alive faces) inside `box`.
  void nodes_near(const CGAL::Bbox_3& box, std::vector<int>& out) const {
    node_index_.query(box, out);
  }

  // The faces added and removed since the last clear_changes(), in order;
  // the retry filter reads them to learn what a new tet changed. Also the
  // nodes and edges that lost their last face meanwhile (they may be back).
  const std::vector<int>& added_since_clear() const { return added_log_; }
  const std::vector<int>& removed_since_clear() const { return removed_log_; }
  const std::vector<int>& nodes_left_since_clear() const { return nodes_left_log_; }
  const std::vector<std::pair<int, int>>& edges_left_since_clear() const {
    return edges_left_log_;
  }
  void clear_changes() {
    added_log_.clear();
    removed_log_.clear();
    nodes_left_log_.clear();
    edges_left_log_.clear();
  }

 private:
  // Per vertex, its alive faces, and per lower end of an edge of them the
  // other end with the edge's face count: a front vertex has a dozen or so,
  // so a scan beats a hash lookup.
  struct Star {
    std::vector<int> faces;
    std::vector<std::pair<int, int>> edges;  // (higher end, faces), higher ends only
  };
  Star& star(int v);
  void count_edges(const std::array<int, 3>& v, int delta);
  void link_faces(int face, int delta);

  CompactBox compact(const CGAL::Bbox_3& box) const;

  const std::vector<Point>& points_;
  Point origin_ = CGAL::ORIGIN;
  ChunkedStore<FrontFace, 14> faces_;  // by id
  std::vector<Star> stars_;
  const std::vector<int> no_faces_;
  search::FaceIndex index_;
  search::NodeIndex node_index_;  // the vertices with alive faces
  std::size_t alive_count_ = 0;
  std::vector<int> added_log_, removed_log_, nodes_left_log_;
  std::vector<std::pair<int, int>> edges_left_log_;
};

}  // namespace tetfront::front
