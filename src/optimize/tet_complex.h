// The mesh as the optimiser edits it: tets with their cached objective, the
// tets around each vertex, and which vertices may move. Operations replace a
// set of tets by another (flips) or move a vertex (smoothing); callers decide
// validity exactly before they commit a change.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "kernel.h"
#include "optimize/objective.h"
#include "tetfront/mesh.h"

namespace tetfront::optimize {

// A move found but not made yet: the tets it kills, those it adds, and
// where a vertex then goes (a collapse's merged vertex; -1: none).
struct Replacement {
  std::vector<int> old;
  std::vector<Tet> fresh;
  int moved_vertex = -1;
  Point moved_to;
};

class TetComplex {
 public:
  // The first `fixed_vertices` points (the input surface) never move.
  TetComplex(const TetMesh& mesh, int fixed_vertices);

  int vertex_count() const { return int(points_.size()); }
  int tet_slots() const { return int(tets_.size()); }  // alive or not
  const Point& point(int v) const { return points_[v]; }
  bool is_fixed(int v) const { return v < fixed_vertices_; }
  // Whether tets carry one region label (always without TetMesh::tet_regions).
  // A move is made only on tets of one region, so that an internal interface
  // between regions (its vertices fixed, boundary_first.h) is kept.
  bool one_region(const std::vector<int>& tets) const {
    for (int t : tets)
      if (region_[t] != region_[tets.front()]) return false;
    return true;
  }
  const Tet& tet(int t) const { return tets_[t]; }
  bool alive(int t) const { return alive_[t]; }
  double objective(int t) const { return shape_[t].objective; }
  double eta(int t) const { return shape_[t].eta; }
  const std::vector<int>& tets_around(int v) const { return tets_of_vertex_[v]; }
  // The worst η of the mesh as given, and the sine ratio of its smallest
  // dihedral angle θ_min. No move makes a tet below either, so the optimised
  // mesh's minimum η is never worse than the generated one's, nor its minimum
  // dihedral (every angle of a new tet lies in [θ_min, π - θ_min]).
  const ShapeFloor& floor() const { return floor_; }
  // While set, a move made for the worst tet may not take the mean η below
  // it: optimize_mesh sets the generated mesh's mean once a sweep has ended
  // below it (move_score.h, keeps_mean_floor).
  void set_mean_floor(double mean) { mean_floor_ = mean; }
  const std::optional<double>& mean_floor() const { return mean_floor_; }

  // The alive tets containing both a and b.
  std::vector<int> tets_around_edge(int a, int b) const;

  // Adds a free vertex (with no tets yet); returns its index.
  int add_vertex(const Point& p);

  // Moves vertex v (not fixed); refreshes the objective of its tets. A move
  // that is not `noticed` (a smoothing move of small gain) advances no
  // change stamp: it makes no move be retried.
  void move_vertex(int v, const Point& p, bool noticed = true);
  // As move_vertex, but a noticed move's change stamps are left to the
  // caller: the vertices of v's tets go to `touched` (four per tet), for
  // stamp_vertex later. Two threads may so move vertices whose stars share
  // no tet and neither's moving vertices, at once.
  void move_vertex_deferred(int v, const Point& p, bool noticed, std::vector<int>& touched);
  // The deferred half of a move: v's star changed now.
  void stamp_vertex(int v) { changed_at_[v] = ++changes_; }

  // Kills the tets `old` and adds `fresh` (positively oriented) with `stage`.
  void replace(const std::vector<int>& old, const std::vector<Tet>& fresh, std::uint8_t stage);
  // Makes the move: replace(r.old, r.fresh, stage), then the vertex move.
  void apply(const Replacement& r, std::uint8_t stage);

  // Change stamps: a count of the star changes so far, and per vertex the
  // count at its star's last change. A move that failed on some vertices'
  // stars fails again while none of them changed after it; the sweeps retry
  // only what changed.
  long changes() const { return changes_; }
  long changed_at(int v) const { return changed_at_[v]; }

  // Stage tag of tet t (1, 2, or kOptimizedStage for tets made by a move).
  std::uint8_t stage(int t) const { return stage_[t]; }

  // The alive tets in slot order; the points (input ones bit-exact) but
  // those of collapsed vertices, renumbered in order.
  TetMesh to_tet_mesh(const std::vector<Triangle>& boundary) const;

 private:
  void add_tet(const Tet& t, std::uint8_t stage, int region);
  void touch(const Tet& t) {
    ++changes_;
    for (int v : t) changed_at_[v] = changes_;
  }

  std::vector<Point> points_;
  std::vector<Tet> tets_;
  std::vector<bool> alive_;
  std::vector<TetShape> shape_;
  std::vector<std::uint8_t> stage_;
  // Per tet, its TetMesh::tet_regions label (1 without). A move's new tets
  // take its first old tet's: the tets a move replaces share interior faces,
  // so they are of one region.
  std::vector<int> region_;
  bool has_regions_ = false;  // the mesh given had tet_regions, so to_tet_mesh's has
  std::vector<std::vector<int>> tets_of_vertex_;
  std::vector<long> changed_at_;  // per vertex, changes_ at its star's last change
  long changes_ = 1;
  int fixed_vertices_;
  ShapeFloor floor_;
  std::optional<double> mean_floor_;
};

// The link of edge (a, b) whose tets are `ring`, ordered so that each
// (a, b, r_i, r_{i+1}) is a tet of the ring (positively oriented); empty when
// the tets do not close around the edge (an edge on the boundary).
std::vector<int> closed_edge_link(const TetComplex& mesh, int a, int b,
                                  const std::vector<int>& ring);

// TetMesh::tet_stage value of a tet made by the optimiser's moves.
constexpr std::uint8_t kOptimizedStage = 3;

}  // namespace tetfront::optimize
