#include "optimize/optimize_mesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "optimize/collapse_edges.h"
#include "optimize/flip_faces.h"
#include "optimize/remove_edges.h"
#include "optimize/smooth_vertices.h"
#include "optimize/split_edges.h"
#include "optimize/tet_complex.h"

namespace tetfront::optimize {
namespace {

constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Tet t's edges, shortest first.
std::vector<std::array<int, 2>> edges_by_length(const TetComplex& m, int t) {
  std::vector<std::pair<double, std::array<int, 2>>> edges;
  for (const auto& e : kTetEdges) {
    const int a = m.tet(t)[e[0]], b = m.tet(t)[e[1]];
    edges.push_back({(m.point(a) - m.point(b)).squared_length(), {a, b}});
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int, 2>> result;
  for (const auto& e : edges) result.push_back(e.second);
  return result;
}

// The edge removals and collapses that failed in this flip sweep, with
// mesh.changes() then. Poor tets come in clusters that share edges; a move
// reads only the stars of its edge's ends (every change in them touches
// both), so it fails again while neither end changed: the sweep skips it,
// with the same result. Cleared each sweep, as the mean η and the smoothing
// moves in between are not tracked.
class FailedMoves {
 public:
  bool removal_fails(const TetComplex& m, int a, int b) const {
    return fails(m, removals_, edge_key(std::min(a, b), std::max(a, b)), a, b);
  }
  void removal_failed(const TetComplex& m, int a, int b) {
    removals_[edge_key(std::min(a, b), std::max(a, b))] = m.changes();
  }
  bool collapse_fails(const TetComplex& m, int u, int v, bool any_length) const {
    return fails(m, collapses_[any_length], edge_key(u, v), u, v);
  }
  void collapse_failed(const TetComplex& m, int u, int v, bool any_length) {
    collapses_[any_length][edge_key(u, v)] = m.changes();
  }
  void clear() {
    removals_.clear();
    collapses_[0].clear();
    collapses_[1].clear();
  }

 private:
  using FailedAt = std::unordered_map<std::uint64_t, long>;
  static std::uint64_t edge_key(int a, int b) {
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  }
  static bool fails(const TetComplex& m, const FailedAt& failed, std::uint64_t key, int a,
                    int b) {
    const auto it = failed.find(key);
    return it != failed.end() && m.changed_at(a) <= it->second && m.changed_at(b) <= it->second;
  }
  FailedAt removals_;
  FailedAt collapses_[2];  // by any_length
};

bool try_removal(TetComplex& m, int a, int b, double mean_eta, FailedMoves& failed) {
  if (failed.removal_fails(m, a, b)) return false;
  if (remove_edge(m, a, b, mean_eta)) return true;
  failed.removal_failed(m, a, b);
  return false;
}

bool try_collapse(TetComplex& m, int u, int v, double mean_eta, bool any_length,
                  FailedMoves& failed) {
  if (failed.collapse_fails(m, u, v, any_length)) return false;
  if (collapse_edge(m, u, v, mean_eta, any_length)) return true;
  failed.collapse_failed(m, u, v, any_length);
  return false;
}

// Tries the flips, then the collapses, on tet t; true when one was made (t is then dead).
bool improve_tet(TetComplex& m, int t, double mean_eta, FailedMoves& failed,
                 OptimizeCounts& counts) {
  for (const auto& e : kTetEdges) {
    if (try_removal(m, m.tet(t)[e[0]], m.tet(t)[e[1]], mean_eta, failed)) {
      ++counts.edges_removed;
      return true;
    }
  }
  for (int corner = 0; corner < 4; ++corner) {
    if (flip_face_2_3(m, t, corner, mean_eta)) {
      ++counts.faces_flipped;
      return true;
    }
  }
  // An uncomfortable tet may lose any of its edges, not only a short one.
  const bool any_length = m.objective(t) < kComfortableObjective;
  for (const auto& e : edges_by_length(m, t)) {
    if (try_collapse(m, e[0], e[1], mean_eta, any_length, failed) ||
        try_collapse(m, e[1], e[0], mean_eta, any_length, failed)) {
      ++counts.edges_collapsed;
      return true;
    }
  }
  if (!any_length) return false;
  // Last resort: a new vertex on an edge, longest first.
  const std::vector<std::array<int, 2>> edges = edges_by_length(m, t);
  for (auto e = edges.rbegin(); e != edges.rend(); ++e) {
    if (split_edge(m, (*e)[0], (*e)[1])) {
      ++counts.edges_split;
      return true;
    }
  }
  return false;
}

// Per tet slot, mesh.changes() when improve_tet last failed on it (-1:
// never). Every move it tries reads only tets around t's vertices, so it
// fails again until one of their stars changes (but for unnoticed smoothing
// moves and the small drift of the mean η between sweeps).
using FailedAt = std::vector<long>;

bool worth_trying(const TetComplex& m, int t, const FailedAt& failed_at) {
  if (t >= int(failed_at.size()) || failed_at[t] < 0) return true;
  for (int v : m.tet(t))
    if (m.changed_at(v) > failed_at[t]) return true;
  return false;
}

// The mean η of the alive tets and how many are below kComfortableObjective.
struct MeanAndPoor {
  double mean_eta = 0;
  int poor = 0;
};

MeanAndPoor mean_and_poor(const TetComplex& m) {
  MeanAndPoor r;
  int alive = 0;
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    ++alive;
    r.mean_eta += m.eta(t);
    r.poor += m.objective(t) < kComfortableObjective;
  }
  if (alive > 0) r.mean_eta /= alive;
  return r;
}

// One sweep of flips over the tets below kFlipObjective, worst first.
int flip_sweep(TetComplex& m, FailedAt& failed_at, FailedMoves& failed_moves,
               OptimizeCounts& counts) {
  failed_moves.clear();
  std::vector<std::pair<double, int>> worst;
  const double mean_eta = mean_and_poor(m).mean_eta;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t) && m.objective(t) < kFlipObjective && worth_trying(m, t, failed_at))
      worst.push_back({m.objective(t), t});
  std::sort(worst.begin(), worst.end());
  int flips = 0;
  for (const auto& [objective, t] : worst) {
    if (!m.alive(t)) continue;
    const long now = m.changes();
    if (improve_tet(m, t, mean_eta, failed_moves, counts)) {
      ++flips;
    } else {
      failed_at.resize(m.tet_slots(), -1);
      failed_at[t] = now;
    }
  }
  return flips;
}

}  // namespace

TetMesh optimize_mesh(const TetMesh& mesh, int fixed_vertices, int max_passes, double min_gain,
                      const std::function<bool()>& should_stop, OptimizeCounts& counts,
                      int threads) {
  TetComplex m(mesh, fixed_vertices);
  Smoother smoother(m, threads);
  FailedAt failed_at;
  FailedMoves failed_moves;  // scratch of each flip sweep
  MeanAndPoor before = mean_and_poor(m);
  for (int pass = 0; pass < max_passes && !should_stop(); ++pass) {
    ++counts.passes;
    const int moved = smoother.sweep(m);
    counts.vertices_moved += moved;
    if (moved + flip_sweep(m, failed_at, failed_moves, counts) == 0) break;
    const MeanAndPoor after = mean_and_poor(m);
    if (after.poor >= before.poor && after.mean_eta - before.mean_eta < min_gain) break;
    before = after;
  }
  return m.to_tet_mesh(mesh.boundary);
}

}  // namespace tetfront::optimize
